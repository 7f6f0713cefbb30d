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

/** `CubicBezier::ToFinite`: ±Infinity → ±DBL_MAX, everything else unchanged. */
function toFinite(value: number): number {
  if (value === Number.POSITIVE_INFINITY) return Number.MAX_VALUE;
  if (value === Number.NEGATIVE_INFINITY) return -Number.MAX_VALUE;
  return value;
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

/** Chromium's solver state for one curve: the fields of `gfx::CubicBezier`. */
export interface ChromiumBezier {
  /** y = Solve(x): Chromium's easing value, with its end-gradient lines outside [0, 1]. */
  readonly solve: EasingFunction;
  /** Slope(x): dy/dx at clamp(x, 0, 1), 0 when both derivatives vanish, ToFinite'd. */
  readonly slope: EasingFunction;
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
  const ax = 1.0 - cx - bx;
  const cy = toFinite(3.0 * p1y);
  const by = toFinite(3.0 * (p2y - p1y) - cy);
  const ay = toFinite(1.0 - cy - by);

  // InitGradients.
  const startGradient = gradient(p1x, p1y, p2x, p2y);
  const endGradient = gradient(1 - p2x, 1 - p2y, 1 - p1x, 1 - p1y);

  const sampleCurveX = (t: number): number => ((ax * t + bx) * t + cx) * t;
  const sampleCurveY = (t: number): number => ((ay * t + by) * t + cy) * t;
  const sampleCurveDerivativeX = (t: number): number => (3.0 * ax * t + 2.0 * bx) * t + cx;
  const sampleCurveDerivativeY = (t: number): number => (3.0 * ay * t + 2.0 * by) * t + cy;

  // InitSpline.
  const deltaT = 1.0 / (SPLINE_SAMPLES - 1);
  const samples: number[] = [];
  for (let i = 0; i < SPLINE_SAMPLES; i++) samples.push(sampleCurveX(i * deltaT));

  // SolveCurveX(x, epsilon) with epsilon = kBezierEpsilon (so newton_epsilon = 1e-7 too).
  const solveCurveX = (x: number): number => {
    // C++ leaves t0/t1 uninitialised when x exceeds every sample (x in (x(1), 1], only when
    // x(1) rounds below 1); Newton from t = x then returns at once, so 0/1 are never read there.
    let t0 = 0;
    let t1 = 1;
    let t2 = x;
    let x2 = 0;
    let d2: number;
    let i: number;
    for (i = 1; i < SPLINE_SAMPLES; i++) {
      const s = samples[i] as number;
      if (x <= s) {
        t1 = deltaT * i;
        t0 = t1 - deltaT;
        const s0 = samples[i - 1] as number;
        t2 = t0 + ((t1 - t0) * (x - s0)) / (s - s0);
        break;
      }
    }
    for (i = 0; i < MAX_NEWTON_ITERATIONS; i++) {
      x2 = sampleCurveX(t2) - x;
      if (Math.abs(x2) < BEZIER_EPSILON) return t2;
      d2 = sampleCurveDerivativeX(t2);
      if (Math.abs(d2) < BEZIER_EPSILON) break;
      t2 = t2 - x2 / d2;
    }
    if (Math.abs(x2) < BEZIER_EPSILON) return t2;
    while (t0 < t1) {
      x2 = sampleCurveX(t2);
      if (Math.abs(x2 - x) < BEZIER_EPSILON) return t2;
      if (x > x2) t0 = t2;
      else t1 = t2;
      t2 = (t1 + t0) * 0.5;
    }
    return t2;
  };

  // SolveWithEpsilon. NaN fails both comparisons and every Newton test, so NaN comes back out.
  const solve = (x: number): number => {
    if (x < 0.0) return 0.0 + startGradient * x;
    if (x > 1.0) return 1.0 + endGradient * (x - 1.0);
    if (Number.isNaN(x)) return x;
    return sampleCurveY(solveCurveX(x));
  };

  // SlopeWithEpsilon: std::clamp(x, 0, 1) (NaN passes through the clamp and stays NaN).
  const slope = (x: number): number => {
    if (Number.isNaN(x)) return x;
    const xc = Math.min(1.0, Math.max(0.0, x));
    const t = solveCurveX(xc);
    const dx = sampleCurveDerivativeX(t);
    const dy = sampleCurveDerivativeY(t);
    if (!dx && !dy) return 0;
    return toFinite(dy / dx);
  };

  return { solve, slope };
}
