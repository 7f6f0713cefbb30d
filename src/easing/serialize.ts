/**
 * Writing an easing back as CSS text: the string Chromium's `effect.getTiming().easing` returns.
 */
import { typeError } from '../internal/assert';
import { linearPercentPoints } from './linear';
import { describeEasing } from './registry';
import type { EasingFunction } from './types';

/**
 * The canonical CSS text of an easing built by this module, exactly as Chromium serializes the
 * same easing for `getTiming().easing`:
 * - keywords stay keywords (`ease`), except `step-start` → `steps(1, start)` and
 *   `step-end` → `steps(1)`;
 * - `cubic-bezier(x1, y1, x2, y2)` with every number as JavaScript prints it (Blink's
 *   `NumberToStringECMAScript` is `String(x)`: the shortest round-trip form, `1e-7`,
 *   `1.7976931348623157e+308`, `0` for −0), which is what a template literal writes;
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
      return `cubic-bezier(${d.x1}, ${d.y1}, ${d.x2}, ${d.y2})`;
    case 'steps':
      return d.position === 'end' || d.position === 'jump-end'
        ? `steps(${d.count})`
        : `steps(${d.count}, ${d.position})`;
    case 'linear-function': {
      const points =
        linearPercentPoints(easing) ??
        d.points.map((p) => ({ input: p.input * 100, output: p.output }));
      return `linear(${points.map((p) => `${p.output} ${p.input}%`).join(', ')})`;
    }
  }
}
