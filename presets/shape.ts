/**
 * The four shapes of a Penner family, built from its "in" curve f (with f(0) = 0, f(1) = 1)
 * and f's exact derivative df. Internal: not re-exported.
 *
 *   out(x)   = 1 − f(1 − x)                                  (point reflection of f)
 *   inOut(x) = f(2x)/2 for x < ½,    1 − f(2 − 2x)/2 otherwise
 *   outIn(x) = (1 − f(1 − 2x))/2 for x < ½,  (1 + f(2x − 1))/2 otherwise
 *
 * Each keeps exact ends (0 ↦ 0, 1 ↦ 1, and ½ ↦ ½ for the two halves) whenever f has them, and
 * registers its exact derivative (chain rule) with `withDerivative`.
 */
import type { EasingFunction } from '../src/easing/index';
import { withDerivative } from '../src/easing/index';
import { typeError } from '../src/internal/assert';

/** Which part of a family a factory returns: CSS spelling, as in `ease-in-out`. */
export type Variant = 'in' | 'out' | 'in-out' | 'out-in';

/** f itself (no wrapper, so no extra call per frame), with its derivative registered. */
export const shapeIn = (f: EasingFunction, df: EasingFunction): EasingFunction =>
  withDerivative(f, df);

/** 1 − f(1 − x). */
export const shapeOut = (f: EasingFunction, df: EasingFunction): EasingFunction =>
  withDerivative(
    (x: number) => 1 - f(1 - x),
    (x: number) => df(1 - x),
  );

/** f on the first half, its reflection on the second. */
export const shapeInOut = (f: EasingFunction, df: EasingFunction): EasingFunction =>
  withDerivative(
    (x: number) => (x < 0.5 ? f(2 * x) / 2 : 1 - f(2 - 2 * x) / 2),
    (x: number) => (x < 0.5 ? df(2 * x) : df(2 - 2 * x)),
  );

/** The reflection on the first half, f on the second. */
export const shapeOutIn = (f: EasingFunction, df: EasingFunction): EasingFunction =>
  withDerivative(
    (x: number) => (x < 0.5 ? (1 - f(1 - 2 * x)) / 2 : (1 + f(2 * x - 1)) / 2),
    (x: number) => (x < 0.5 ? df(1 - 2 * x) : df(2 * x - 1)),
  );

/** The shape a factory's `variant` argument names; TypeError for anything else. */
export function shape(
  fn: string,
  f: EasingFunction,
  df: EasingFunction,
  variant: Variant,
): EasingFunction {
  if (variant === 'in') return shapeIn(f, df);
  if (variant === 'out') return shapeOut(f, df);
  if (variant === 'in-out') return shapeInOut(f, df);
  if (variant === 'out-in') return shapeOutIn(f, df);
  return typeError(fn, 'variant', '"in", "out", "in-out" or "out-in"', variant);
}
