/**
 * Writing an easing back as CSS text: the string Chromium's `effect.getTiming().easing` returns.
 */
import { typeError } from '../internal/assert';
import { linearPercentPoints } from './linear';
import { describeEasing } from './registry';
import type { EasingFunction } from './types';

/** Numbers as Blink's `NumberToStringECMAScript` writes them: JavaScript's `String(x)`. */
const num = (x: number): string => String(x);

/**
 * The canonical CSS text of an easing built by this module, exactly as Chromium serializes the
 * same easing for `getTiming().easing`:
 * - keywords stay keywords (`ease`), except `step-start` → `steps(1, start)` and
 *   `step-end` → `steps(1)`;
 * - `cubic-bezier(x1, y1, x2, y2)` with every number as JavaScript prints it (shortest
 *   round-trip form, `1e-7`, `1.7976931348623157e+308`);
 * - `steps(n)` for `end`/`jump-end`, `steps(n, position)` otherwise;
 * - `linear(y x%, …)` with every input position filled in, the percentages being Chromium's
 *   stored values (`linear(0, 1)` → `linear(0 0%, 1 100%)`; nine even runs give
 *   `11.11111111111111%`, not WPT's `11.111111%`).
 *
 * `parseEasing(serializeEasing(f))` describes the same easing as `f`.
 *
 * @throws TypeError naming serializeEasing for a function this module did not build
 */
export function serializeEasing(easing: EasingFunction): string {
  const d = typeof easing === 'function' ? describeEasing(easing) : undefined;
  if (d === undefined) {
    return typeError(
      'serializeEasing',
      'easing',
      'an easing built by casteljau (cubicBezier, steps, piecewiseLinear, a keyword, parseEasing)',
      easing,
    );
  }
  switch (d.type) {
    case 'keyword':
      return d.name === 'step-start'
        ? 'steps(1, start)'
        : d.name === 'step-end'
          ? 'steps(1)'
          : d.name;
    case 'cubic-bezier':
      return `cubic-bezier(${num(d.x1)}, ${num(d.y1)}, ${num(d.x2)}, ${num(d.y2)})`;
    case 'steps':
      return d.position === 'end' || d.position === 'jump-end'
        ? `steps(${num(d.count)})`
        : `steps(${num(d.count)}, ${d.position})`;
    case 'linear-function': {
      const points =
        linearPercentPoints(easing) ??
        d.points.map((p) => ({ input: p.input * 100, output: p.output }));
      return `linear(${points.map((p) => `${num(p.output)} ${num(p.input)}%`).join(', ')})`;
    }
  }
}
