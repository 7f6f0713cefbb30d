/**
 * Penner's "back" easing: a cubic that first pulls back below 0, then shoots to 1.
 *
 * in(x) = x²·((s + 1)x − s), s = overshoot; derivative x·(3(s + 1)x − 2s). With the default
 * s = 1.70158 the dip reaches −0.100004 (10 %) at x = 2s/(3(s + 1)) ≈ 0.4195, and backOut peaks at
 * 1.1000. Exact ends for every s: evaluated as x³ − s·x²(1 − x).
 */
import type { EasingFunction } from '../src/easing/index';
import { assertFinite } from '../src/internal/assert';
import type { Variant } from './shape';
import { shape, shapeIn, shapeInOut, shapeOut, shapeOutIn } from './shape';

/** Penner's overshoot constant: the s for which the dip is 10 % of the distance. */
const OVERSHOOT = 1.70158;

/** x³ − s·x²(1 − x): the cubic x²((s + 1)x − s), written so that x = 0 gives +0 and x = 1 gives exactly 1. */
const backCurve = (s: number) => (x: number) => x * x * x - s * x * x * (1 - x);
const dBackCurve = (s: number) => (x: number) => x * (3 * (s + 1) * x - 2 * s);

/**
 * The back easing with a chosen overshoot s (default 1.70158), as `'in'` (default), `'out'`,
 * `'in-out'` or `'out-in'`. s = 0 is `cubicIn`; negative s does not overshoot at all.
 * @throws {RangeError} if `overshoot` is not a finite number. {TypeError} for a bad variant.
 */
export function back(overshoot = OVERSHOOT, variant: Variant = 'in'): EasingFunction {
  assertFinite('back', 'overshoot', overshoot);
  return shape('back', backCurve(overshoot), dBackCurve(overshoot), variant);
}

const f = /*#__PURE__*/ backCurve(OVERSHOOT);
const df = /*#__PURE__*/ dBackCurve(OVERSHOOT);

/** x²·(2.70158x − 1.70158): dips to −0.1000. */
export const backIn = /*#__PURE__*/ shapeIn(f, df);
/** 1 − backIn(1 − x): peaks at 1.1000. */
export const backOut = /*#__PURE__*/ shapeOut(f, df);
/** backIn on the first half, its reflection on the second (dips to −0.05, peaks at 1.05). */
export const backInOut = /*#__PURE__*/ shapeInOut(f, df);
/** backOut on the first half, backIn on the second. */
export const backOutIn = /*#__PURE__*/ shapeOutIn(f, df);
