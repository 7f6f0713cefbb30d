/**
 * The slope dy/dx of an easing, for velocity (a tween interrupted mid-flight keeps its speed).
 */
import { typeError } from '../internal/assert';
import { registeredDerivative } from './registry';
import type { EasingFunction } from './types';

/** cbrt(2^-52): the step that balances truncation (∝ h²) and rounding (∝ ε/h) error. */
const STEP = 2 ** -17.33;

/**
 * dy/dx of `easing` as a function of x.
 *
 * Every easing built by casteljau carries its exact derivative (registered with
 * `registerEasing`/`withDerivative`) and that is returned as is: for `cubicBezier` it is
 * y'(t)/x'(t) at the solved t, with the one-sided limit at 0 and 1, a vertical tangent returned
 * as ±Number.MAX_VALUE and the extension slopes outside [0, 1]; Chromium mode returns Chromium's
 * `Slope` (x clamped to [0, 1]).
 *
 * Any other function gets a central difference (f(x + h) − f(x − h)) / (2h), with
 * h = 2^-17.33·max(1, |x|) ≈ 6.1e-6·max(1, |x|) rounded so that x ± h are exact: the error is
 * about h²·|f'''|/6 + 2^-52·|f|/h, i.e. ≈ 6e-12·|f'''| + 4e-11·|f| for |x| ≤ 1. It is wrong
 * across a jump or a kink within h of x (step easings), which is why they register their own.
 *
 * @throws TypeError when `easing` is not a function
 */
export function easingDerivative(easing: EasingFunction): EasingFunction {
  if (typeof easing !== 'function') typeError('easingDerivative', 'easing', 'a function', easing);
  const exact = registeredDerivative(easing);
  if (exact !== undefined) return exact;
  return (x: number): number => {
    const scale = Math.max(1, Math.abs(x));
    const h = x + STEP * scale - x;
    return (easing(x + h) - easing(x - h)) / (2 * h);
  };
}
