/**
 * What casteljau knows about the easings it built: their CSS description (for serializeEasing)
 * and their exact derivative (for velocity). An easing stays a plain function; the factories
 * store both under private symbols on the closures they create, and derivatives attached to
 * other functions live in a WeakMap, so nothing is ever written onto user data.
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

/**
 * The description of a `cubicBezier` easing, made by its factory, which is also where the easing
 * reads its control values. A class, not an object or array literal: V8 counts how many of the
 * objects one literal makes outlive a scavenge and, once most do (a tween runtime keeps its
 * easings), makes all later ones directly in the old generation, where the curves that do die
 * young then cost full collections. In `bench/easing.bench.ts` the `[x1, y1, x2, y2]` literal
 * this replaces was moved there after a few thousand curves, and construction went from about 20
 * to 120–290 ns a curve. Instances of a class carry no such allocation site.
 */
export class CubicBezierDescription {
  readonly type = 'cubic-bezier';
  // `declare`: no class-field definitions, which would store `undefined` in each field before
  // the constructor's numbers and so widen the field's representation.
  declare readonly x1: number;
  declare readonly y1: number;
  declare readonly x2: number;
  declare readonly y2: number;
  constructor(x1: number, y1: number, x2: number, y2: number) {
    this.x1 = x1;
    this.y1 = y1;
    this.x2 = x2;
    this.y2 = y2;
  }
}

/**
 * Where an easing built here keeps what it is, set once by its own factory on its own closure:
 * its description, and its exact derivative when the factory knows one.
 */
const DESCRIPTION = Symbol('casteljau.description');
const DERIVATIVE = Symbol('casteljau.derivative');

interface Registered {
  [DESCRIPTION]?: EasingDescription;
  [DERIVATIVE]?: EasingFunction;
}

// Derivatives attached to functions casteljau did not build (`withDerivative` on a user's
// function): kept beside the function, never written onto it.
// biome-ignore lint/complexity/noBannedTypes: keys are any easing-like function
const foreignDerivatives = new WeakMap<Function, EasingFunction>();

/**
 * Records the description (or a cubic-bezier's control values) and, when known, the exact
 * derivative of an easing this module just built; returns it. Only for the factories' own
 * closures: each is one symbol-keyed property store on the closure (a WeakMap entry costs
 * ~1 µs of GC work per easing, and a tween runtime builds easings often). Never call it on a
 * user's function.
 */
export function registerEasing<F extends EasingFunction>(
  easing: F,
  description: EasingDescription | undefined,
  derivative?: EasingFunction,
): F {
  const entry = easing as F & Registered;
  if (description) entry[DESCRIPTION] = description;
  if (derivative) entry[DERIVATIVE] = derivative;
  return easing;
}

/**
 * The CSS description of an easing built by this module (`cubicBezier`, `steps`,
 * `piecewiseLinear`, the keywords, `parseEasing`), or `undefined` for any other function.
 */
export function describeEasing(easing: EasingFunction): EasingDescription | undefined {
  const d = (easing as EasingFunction & Registered)[DESCRIPTION];
  if (!(d instanceof CubicBezierDescription)) return d;
  // A copy: the easing itself reads its control values from d.
  return { type: 'cubic-bezier', x1: d.x1, y1: d.y1, x2: d.x2, y2: d.y2 };
}

/**
 * Attaches an exact derivative dy/dx to an easing, so `easingDerivative` (and the tween
 * runtime's velocity-preserving retarget) use it instead of a finite difference. Returns the
 * same easing, unmodified (the derivative is kept in a WeakMap beside it).
 */
export function withDerivative<F extends EasingFunction>(easing: F, derivative: EasingFunction): F {
  foreignDerivatives.set(easing, derivative);
  return easing;
}

/**
 * The derivative an easing's own factory registered (`registerEasing`), if any; unlike
 * `registeredDerivative`, never one attached later with `withDerivative`. Among cubic-beziers
 * only Chromium mode registers one, so this tells the two solvers apart.
 */
export function factoryDerivative(easing: EasingFunction): EasingFunction | undefined {
  return (easing as EasingFunction & Registered)[DERIVATIVE];
}

/** The registered exact derivative of an easing, if any. */
export function registeredDerivative(easing: EasingFunction): EasingFunction | undefined {
  return foreignDerivatives.get(easing) ?? (easing as EasingFunction & Registered)[DERIVATIVE];
}
