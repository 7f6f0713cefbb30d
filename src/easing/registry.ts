/**
 * What casteljau knows about the easings it built: their CSS description (for serializeEasing)
 * and their exact derivative (for velocity). Kept in module-level WeakMaps keyed by the
 * function, so an easing stays a plain function, nothing is stored on user data, and an easing
 * that is dropped is collected with its entry.
 */
import type { EasingFunction, EasingKeyword, StepPosition } from './types';

/** One point of a CSS `linear()` function after the spec's fill-in: progress in, progress out. */
export interface LinearPoint {
  readonly input: number;
  readonly output: number;
}

/** The CSS meaning of an easing built by casteljau. */
export type EasingDescription =
  | { readonly type: 'keyword'; readonly name: EasingKeyword }
  | {
      readonly type: 'cubic-bezier';
      readonly x1: number;
      readonly y1: number;
      readonly x2: number;
      readonly y2: number;
    }
  | { readonly type: 'steps'; readonly count: number; readonly position: StepPosition }
  | { readonly type: 'linear-function'; readonly points: readonly LinearPoint[] };

// biome-ignore lint/complexity/noBannedTypes: keys are any easing-like function
const descriptions = new WeakMap<Function, EasingDescription>();
// biome-ignore lint/complexity/noBannedTypes: keys are any easing-like function
const derivatives = new WeakMap<Function, EasingFunction>();

/** Records the description and, when known, the exact derivative of an easing; returns it. */
export function registerEasing<F extends EasingFunction>(
  easing: F,
  description: EasingDescription | undefined,
  derivative?: EasingFunction,
): F {
  if (description) descriptions.set(easing, description);
  if (derivative) derivatives.set(easing, derivative);
  return easing;
}

/**
 * The CSS description of an easing built by this module (`cubicBezier`, `steps`,
 * `piecewiseLinear`, the keywords, `parseEasing`), or `undefined` for any other function.
 */
export function describeEasing(easing: EasingFunction): EasingDescription | undefined {
  return descriptions.get(easing);
}

/**
 * Attaches an exact derivative dy/dx to an easing, so `easingDerivative` (and the tween
 * runtime's velocity-preserving retarget) use it instead of a finite difference. Returns the
 * same easing.
 */
export function withDerivative<F extends EasingFunction>(easing: F, derivative: EasingFunction): F {
  derivatives.set(easing, derivative);
  return easing;
}

/** The registered exact derivative of an easing, if any. */
export function registeredDerivative(easing: EasingFunction): EasingFunction | undefined {
  return derivatives.get(easing);
}
