/**
 * Chromium's `gfx::CubicBezier` (ui/gfx/geometry/cubic_bezier.{h,cc}), reproduced operation by
 * operation in the same order so that every result is bit-identical to what Chrome computes for
 * a CSS / Web Animations `cubic-bezier()` easing (Blink's `CubicBezierTimingFunction::Evaluate`
 * calls `Solve`, which always uses epsilon 1e-7).
 *
 * Accuracy is Chromium's, not ours: the solve stops when |x(t) − x| < 1e-7, which costs up to
 * |dy/dx|·1e-7 in y (1.4e-2 on `cubic-bezier(0, 1, 0, 1)` near x = 1e-7).
 */
import type { EasingFunction } from './types';

/** `kBezierEpsilon`: the tolerance on |x(t) − x| of every Chromium solve. */
const BEZIER_EPSILON = 1e-7;
/** `kMaxNewtonIterations`. */
const MAX_NEWTON_ITERATIONS = 4;
/** `CUBIC_BEZIER_SPLINE_SAMPLES`: x(t) is tabulated at t = i/10, i = 0..10. */
const SPLINE_SAMPLES = 11;

/** `CubicBezier::ToFinite`: ±Infinity → ±DBL_MAX, everything else (NaN, −0) unchanged. */
export function toFinite(value: number): number {
  return Math.min(Number.MAX_VALUE, Math.max(-Number.MAX_VALUE, value));
}

/**
 * Chromium's `InitGradients` start gradient, the slope of the extension below 0: p1y/p1x if
 * p1x > 0, else p2y/p2x if p1y = 0 and p2x > 0 (the far control point only when the near one
 * coincides with the end point), else 1 if p1y = p2y = 0, else 0. The end gradient is the same
 * rule on the mirrored curve, gradient(1 − p2x, 1 − p2y, 1 − p1x, 1 − p1y), bit for bit
 * ((1 − a)/(1 − b) = (a − 1)/(b − 1) exactly).
 */
export function gradient(p1x: number, p1y: number, p2x: number, p2y: number): number {
  return p1x > 0 ? p1y / p1x : !p1y && p2x > 0 ? p2y / p2x : !p1y && !p2y ? 1 : 0;
}

/** Chromium's solver for one curve: Solve and Slope. */
export interface ChromiumBezier {
  /** y = Solve(x): Chromium's easing value, with its end-gradient lines outside [0, 1]. */
  readonly solve: EasingFunction;
  /** Slope(x): dy/dx at clamp(x, 0, 1), 0 when both derivatives vanish, ToFinite'd. */
  readonly slope: EasingFunction;
}

// The fields of `gfx::CubicBezier`, kept in one unboxed double array C per curve:
//   C[0..5] = ax, bx, cx, ay, by, cy (InitCoefficients); C[6], C[7] = start and end gradient
//   (InitGradients); C[8..18] = x(i/10), i = 0..10 (InitSpline).

/** `SampleCurveX`, `SampleCurveY` (o = 3) and their derivatives, by Horner as in C++. */
const sample = (C: readonly number[], o: number, t: number): number =>
  (((C[o] as number) * t + (C[o + 1] as number)) * t + (C[o + 2] as number)) * t;
const derivative = (C: readonly number[], o: number, t: number): number =>
  (3.0 * (C[o] as number) * t + 2.0 * (C[o + 1] as number)) * t + (C[o + 2] as number);

/** Chromium's `SolveCurveX(x, epsilon)` with epsilon = kBezierEpsilon (newton_epsilon too). */
function solveCurveX(C: readonly number[], x: number): number {
  const deltaT = 1.0 / (SPLINE_SAMPLES - 1);
  // C++ leaves t0/t1 uninitialised when x exceeds every sample (x in (x(1), 1], only when
  // x(1) rounds below 1); Newton from t = x then returns at once, so 0/1 are never read there.
  let t0 = 0;
  let t1 = 1;
  let t2 = x;
  let x2 = 0;
  let d2: number;
  let i: number;
  for (i = 1; i < SPLINE_SAMPLES; i++) {
    const s = C[8 + i] as number;
    if (x <= s) {
      t1 = deltaT * i;
      t0 = t1 - deltaT;
      const s0 = C[7 + i] as number;
      t2 = t0 + ((t1 - t0) * (x - s0)) / (s - s0);
      break;
    }
  }
  for (i = 0; i < MAX_NEWTON_ITERATIONS; i++) {
    x2 = sample(C, 0, t2) - x;
    if (Math.abs(x2) < BEZIER_EPSILON) return t2;
    d2 = derivative(C, 0, t2);
    if (Math.abs(d2) < BEZIER_EPSILON) break;
    t2 = t2 - x2 / d2;
  }
  if (Math.abs(x2) < BEZIER_EPSILON) return t2;
  while (t0 < t1) {
    x2 = sample(C, 0, t2);
    if (Math.abs(x2 - x) < BEZIER_EPSILON) return t2;
    if (x > x2) t0 = t2;
    else t1 = t2;
    t2 = (t1 + t0) * 0.5;
  }
  return t2;
}

/** `SolveWithEpsilon`. NaN fails both comparisons and every Newton test, so NaN comes back out. */
function solve(C: readonly number[], x: number): number {
  if (x < 0.0) return 0.0 + (C[6] as number) * x;
  if (x > 1.0) return 1.0 + (C[7] as number) * (x - 1.0);
  if (Number.isNaN(x)) return x;
  return sample(C, 3, solveCurveX(C, x));
}

/** `SlopeWithEpsilon`: std::clamp(x, 0, 1) (NaN passes through the clamp and stays NaN). */
function slope(C: readonly number[], x: number): number {
  if (Number.isNaN(x)) return x;
  const t = solveCurveX(C, Math.min(1.0, Math.max(0.0, x)));
  const dx = derivative(C, 0, t);
  const dy = derivative(C, 3, t);
  if (!dx && !dy) return 0;
  return toFinite(dy / dx);
}

/**
 * Builds Chromium's solver for cubic-bezier(x1, y1, x2, y2); the caller has validated the
 * control values (finite, x1 and x2 in [0, 1]).
 */
export function chromiumCubicBezier(
  p1x: number,
  p1y: number,
  p2x: number,
  p2y: number,
): ChromiumBezier {
  // InitCoefficients.
  const cx = 3.0 * p1x;
  const bx = 3.0 * (p2x - p1x) - cx;
  const cy = toFinite(3.0 * p1y);
  const by = toFinite(3.0 * (p2y - p1y) - cy);
  const C = [
    1.0 - cx - bx,
    bx,
    cx,
    toFinite(1.0 - cy - by),
    by,
    cy,
    // InitGradients.
    gradient(p1x, p1y, p2x, p2y),
    gradient(1 - p2x, 1 - p2y, 1 - p1x, 1 - p1y),
  ];
  // InitSpline.
  for (let i = 0; i < SPLINE_SAMPLES; i++) C.push(sample(C, 0, i * (1.0 / (SPLINE_SAMPLES - 1))));
  return { solve: (x) => solve(C, x), slope: (x) => slope(C, x) };
}
