/**
 * The slope dy/dx of an easing, for velocity (a tween interrupted mid-flight keeps its speed).
 */
import { typeError } from '../internal/assert';
import { cubicBezierSlope } from './cubic-bezier';
import { describeEasing, registeredDerivative, withDerivative } from './registry';
import type { EasingFunction, EasingKeyword } from './types';

/** cbrt(2^-52): the step that balances truncation (∝ h²) and rounding (∝ ε/h) error. */
const STEP = 2 ** -17.33;

/** The control values of the cubic keywords (CSS Easing 1 §2.2.1). */
const CUBIC_KEYWORDS: Partial<Record<EasingKeyword, readonly [number, number, number, number]>> = {
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};

/**
 * dy/dx of `easing` as a function of x.
 *
 * 1. A registered exact derivative (`registerEasing`/`withDerivative`) is returned as is:
 *    steps, `linear()`, Chromium-mode cubic-bezier (Chromium's `Slope`: x clamped to [0, 1],
 *    0 where both derivatives vanish, ToFinite).
 * 2. A default-mode `cubicBezier` easing or cubic keyword (recognised by its description) gets
 *    its exact slope y'(t)/x'(t) at the solved t, built on the first request and then
 *    registered: the one-sided limit at 0 and 1, the limit by l'Hôpital where x'(t) = 0, a
 *    vertical tangent as ±Number.MAX_VALUE, the extension slopes outside [0, 1]. Accuracy: a few
 *    ulps of y'/x' where x' is not tiny, relative 2^-52/x'(t) otherwise.
 * 3. Any other function gets a central difference (f(x + h) − f(x − h)) / (2h) with
 *    h = 2^-17.33·max(1, |x|) ≈ 6.1e-6·max(1, |x|), rounded so that x ± h are exact: the error
 *    is at most about h²·|f'''|/6 + 2^-52·|f|/h, i.e. ≈ 6e-12·|f'''| + 4e-11·|f| for |x| ≤ 1.
 *    It is wrong across a jump or a kink within h of x.
 *
 * @throws TypeError when `easing` is not a function
 */
export function easingDerivative(easing: EasingFunction): EasingFunction {
  if (typeof easing !== 'function') typeError('easingDerivative', 'easing', 'a function', easing);
  const exact = registeredDerivative(easing);
  if (exact !== undefined) return exact;
  const d = describeEasing(easing);
  const c =
    d?.type === 'cubic-bezier'
      ? ([d.x1, d.y1, d.x2, d.y2] as const)
      : d?.type === 'keyword'
        ? CUBIC_KEYWORDS[d.name]
        : undefined;
  if (c !== undefined) {
    const slope = cubicBezierSlope(c[0], c[1], c[2], c[3]);
    withDerivative(easing, slope);
    return slope;
  }
  return (x: number): number => {
    const scale = Math.max(1, Math.abs(x));
    const h = x + STEP * scale - x;
    return (easing(x + h) - easing(x - h)) / (2 * h);
  };
}
