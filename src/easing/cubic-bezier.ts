/**
 * CSS `cubic-bezier(x1, y1, x2, y2)` (CSS Easing Functions 1 §2.2): the curve through
 * P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1), read as y as a function of x.
 */
import { assertFinite, assertInRange, rangeError, typeError } from '../internal/assert';
import { chromiumCubicBezier } from './cubic-bezier-chromium';
import { registerEasing } from './registry';
import type { CompatOptions, EasingFunction } from './types';

const FN = 'cubicBezier';
const MAX = Number.MAX_VALUE;

/** Clamps to the finite doubles (Chromium's `ToFinite`); NaN passes through. */
function finite(v: number): number {
  return Math.min(MAX, Math.max(-MAX, v));
}

// ------------------------------------------------------------------ double-double helpers
// Error-free transforms (Dekker/Knuth; JS has no FMA). Used only at construction, for the
// curves whose x'(t) nearly vanishes at an interior inflection point.
const SPLIT = 134217729; // 2^27 + 1

/** hi + lo = a · b exactly (for |a·b| well inside the double range). */
function twoProd(a: number, b: number): [number, number] {
  const p = a * b;
  let c = SPLIT * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLIT * b;
  const bh = c - (c - b);
  const bl = b - bh;
  return [p, ah * bh - p + ah * bl + al * bh + al * bl];
}

/** Double-double sum. */
function ddAdd(a: readonly number[], b: readonly number[]): [number, number] {
  const a0 = a[0] as number;
  const b0 = b[0] as number;
  const s = a0 + b0;
  const bb = s - a0;
  const e = a0 - (s - bb) + (b0 - bb) + (a[1] as number) + (b[1] as number);
  const s2 = s + e;
  return [s2, e - (s2 - s)];
}

/** Double-double times double. */
function ddMulD(a: readonly number[], b: number): [number, number] {
  const p = twoProd(a[0] as number, b);
  const e = p[1] + (a[1] as number) * b;
  const s = p[0] + e;
  return [s, e - (s - p[0])];
}

// ------------------------------------------------------------------ the exact solver

/** Largest number of solver steps; Halley from the guess needs 1–3, bisection the rest. */
const MAX_STEPS = 80;

/**
 * The t in [lo, hi] with ((a·t + b)·t + c)·t = x, for a non-decreasing cubic: safeguarded
 * Halley iteration (a step that leaves the bracket is replaced by bisection), stopping when the
 * step in t is below one unit in the last place. It never evaluates outside the bracket, so it
 * cannot converge to a root outside [0, 1].
 */
function solvePoly(a: number, b: number, c: number, x: number, guess: number): number {
  let lo = 0;
  let hi = 1;
  let t = guess;
  for (let i = 0; i < MAX_STEPS; i++) {
    const f = ((a * t + b) * t + c) * t - x;
    if (f < 0) lo = t;
    else if (f > 0) hi = t;
    else return t;
    const d = (3 * a * t + 2 * b) * t + c;
    let next = t - (f * d) / (d * d - f * (3 * a * t + b));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = next - t;
    t = next;
    if (Math.abs(step) <= 2.3e-16 * t || hi - lo <= 2.3e-16 * hi) return t;
  }
  return t;
}

/**
 * The same solve around an inflection point t₀ of x(t), in u = t − t₀:
 * x(t₀ + u) − x = (X0 − x) + X0lo + u·(P + u·(Q + a·u)), where X0 + X0lo = x(t₀) and P = x'(t₀)
 * are computed in double-double from the exact coefficients. The residual is then accurate to
 * a few ulps of its own terms, so a vanishing slope at t₀ (cubic-bezier(1, 0, 0, 1)) costs no
 * precision.
 */
function solveInflection(
  x0: number,
  x0lo: number,
  p: number,
  q: number,
  a: number,
  ulo: number,
  uhi: number,
  x: number,
): number {
  let lo = ulo;
  let hi = uhi;
  const dx = x0 - x + x0lo;
  let u = Math.cbrt(-dx / a);
  if (!(u > lo && u < hi)) u = 0;
  for (let i = 0; i < MAX_STEPS; i++) {
    const f = x0 - x + (x0lo + u * (p + u * (q + a * u)));
    if (f < 0) lo = u;
    else if (f > 0) hi = u;
    else return u;
    const d = p + u * (2 * q + 3 * a * u);
    let next = u - (f * d) / (d * d - f * (q + 3 * a * u));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = next - u;
    u = next;
    if (Math.abs(step) <= 2.3e-16 * Math.abs(u) || hi - lo <= 2.3e-16 * Math.max(-lo, hi)) break;
  }
  return u;
}

/** Bernstein form y(t) = 3t(1−t)((1−t)·y1 + t·y2) + t³: exact at the ends, never overflows
 * before the final addition (3t(1−t) ≤ 3/4). */
function bernstein(y1: number, y2: number, t: number): number {
  const s = 1 - t;
  return 3 * t * s * (s * y1 + t * y2) + t * t * t;
}

/** Extension slope below 0 (Chromium's `InitGradients`, the engines' coincidence rule). */
function startGradient(x1: number, y1: number, x2: number, y2: number): number {
  if (x1 > 0) return finite(y1 / x1);
  if (y1 === 0 && x2 > 0) return finite(y2 / x2);
  if (y1 === 0 && y2 === 0) return 1;
  return 0;
}

/** Extension slope above 1 (Chromium's `InitGradients`). */
function endGradient(x1: number, y1: number, x2: number, y2: number): number {
  if (x2 < 1) return finite((y2 - 1) / (x2 - 1));
  if (y2 === 1 && x1 < 1) return finite((y1 - 1) / (x1 - 1));
  if (y2 === 1 && y1 === 1) return 1;
  return 0;
}

/** Inflection data of x(t) when its slope nearly vanishes inside (0, 1), else undefined. */
interface Inflection {
  readonly t0: number;
  readonly x0: number;
  readonly x0lo: number;
  readonly p: number;
  readonly q: number;
  readonly a: number;
  /** The inflection solve is used for |x − x0| ≤ window. */
  readonly window: number;
}

/** Slope threshold below which the interior inflection gets its own solve. */
const FLAT_SLOPE = 0.25;

function inflection(x1: number, x2: number): Inflection | undefined {
  // Exact power-basis coefficients in double-double: c = 3x1, b = 3x2 − 6x1, a = 1 + 3x1 − 3x2.
  const c = twoProd(3, x1);
  const b = ddAdd(twoProd(3, x2), twoProd(-6, x1));
  const a = ddAdd(ddAdd([1, 0], c), twoProd(-3, x2));
  const ah = a[0] + a[1];
  if (!(ah > 0)) return undefined;
  const t0 = -(b[0] + b[1]) / (3 * ah);
  if (!(t0 > 0 && t0 < 1)) return undefined;
  // P = x'(t0) = (3a·t0 + 2b)·t0 + c and Q = 3a·t0 + b, in double-double.
  const a3t = ddMulD(ddMulD(a, 3), t0);
  const q = ddAdd(a3t, b);
  const p = ddAdd(ddMulD(ddAdd(a3t, ddAdd(b, b)), t0), c);
  const ph = p[0] + p[1];
  if (!(ph < FLAT_SLOPE)) return undefined;
  const xx = ddMulD(ddAdd(ddMulD(ddAdd(ddMulD(a, t0), b), t0), c), t0);
  return {
    t0,
    x0: xx[0],
    x0lo: xx[1],
    p: ph,
    q: q[0] + q[1],
    a: ah,
    window: 0.5 * Math.min(xx[0], 1 - xx[0]),
  };
}

/** The exact solver's y(x) for x strictly inside (0, 1). */
function exactSolver(x1: number, y1: number, x2: number, y2: number): EasingFunction {
  // Power basis of x(t) and of the mirrored curve x̃(s) = 1 − x(1 − s), whose control x values
  // are 1 − x2 and 1 − x1: solving x̃(s) = 1 − x for x > 1/2 keeps the root near 0 where the
  // Horner residual has relative accuracy.
  const c = 3 * x1;
  const b = 3 * x2 - 6 * x1;
  const a = 1 + 3 * x1 - 3 * x2;
  const mx1 = 1 - x2;
  const mx2 = 1 - x1;
  const mc = 3 * mx1;
  const mb = 3 * mx2 - 6 * mx1;
  const ma = 1 + 3 * mx1 - 3 * mx2;
  const my1 = 1 - y2;
  const my2 = 1 - y1;
  const inf = inflection(x1, x2);
  const huge = !(Math.abs(y1) <= 2 ** 1000 && Math.abs(y2) <= 2 ** 1000);
  return (x: number): number => {
    let y: number;
    if (inf !== undefined && Math.abs(x - inf.x0) <= inf.window) {
      const u = solveInflection(inf.x0, inf.x0lo, inf.p, inf.q, inf.a, -inf.t0, 1 - inf.t0, x);
      y = bernstein(y1, y2, inf.t0 + u);
    } else if (x <= 0.5) {
      y = bernstein(y1, y2, solvePoly(a, b, c, x, x));
    } else {
      y = 1 - bernstein(my1, my2, solvePoly(ma, mb, mc, 1 - x, 1 - x));
    }
    return huge ? finite(y) : y;
  };
}

/**
 * A CSS `cubic-bezier(x1, y1, x2, y2)` easing: y as a function of x on the cubic Bézier curve
 * P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1).
 *
 * Default (exact) solver: x(t) = x is solved for t by safeguarded Halley iteration that stops on
 * the step in t (not on a residual in x), from the nearer end (the mirrored curve for x > 1/2),
 * with a double-double residual around a flat interior inflection; y(t) is evaluated in
 * Bernstein form. Measured against a correctly rounded reference (test/easing): max |error in y|
 * ≤ 1e-14 for uniform x, ≤ 1e-12 within 2^-12 of the ends, ≤ 1e-11 on degenerate curves.
 * Exactly 0 at x = 0 and 1 at x = 1; monotone wherever the curve is; NaN in gives NaN out; the
 * output is always finite for finite x.
 *
 * Outside [0, 1] the easing continues along the end tangents with the engines' rule (Chromium
 * `InitGradients`): below 0 the slope is y1/x1 if x1 > 0, else y2/x2 if y1 = 0 and x2 > 0,
 * else 1 if y1 = y2 = 0, else 0; above 1 symmetrically with (y2 − 1)/(x2 − 1) and
 * (y1 − 1)/(x1 − 1).
 *
 * `options.compat = 'chromium'` returns Chromium's own `gfx::CubicBezier::Solve` instead
 * (11-sample table, ≤ 4 Newton steps, bisection, |Δx| < 1e-7), bit for bit.
 *
 * @param x1 first control point x, in [0, 1]
 * @param y1 first control point y, any finite number
 * @param x2 second control point x, in [0, 1]
 * @param y2 second control point y, any finite number
 * @throws TypeError for a non-number, RangeError for NaN, ±Infinity or x1/x2 outside [0, 1]
 * @see https://drafts.csswg.org/css-easing-1/#cubic-bezier-easing-functions
 */
export function cubicBezier(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  options?: CompatOptions,
): EasingFunction {
  assertInRange(FN, 'x1', x1, 0, 1);
  assertFinite(FN, 'y1', y1);
  assertInRange(FN, 'x2', x2, 0, 1);
  assertFinite(FN, 'y2', y2);
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    typeError(FN, 'options', 'an object or undefined', options);
  }
  const compat = options?.compat;
  if (compat !== undefined && compat !== 'chromium') {
    rangeError(FN, 'options.compat', '"chromium" or undefined', compat);
  }
  const description = { type: 'cubic-bezier', x1, y1, x2, y2 } as const;
  if (compat === 'chromium') {
    const chromium = chromiumCubicBezier(x1, y1, x2, y2);
    return registerEasing((x: number) => chromium.solve(x), description, chromium.slope);
  }

  const g0 = startGradient(x1, y1, x2, y2);
  const g1 = endGradient(x1, y1, x2, y2);
  const outside = (x: number): number =>
    x < 0 ? finite(g0 * x) : x > 1 ? finite(1 + g1 * (x - 1)) : x === 0 ? 0 : x === 1 ? 1 : x;

  let easing: EasingFunction;
  if (x1 === y1 && x2 === y2) {
    // The identity: y(t) = x(t) for every t, and both extension slopes are 1.
    easing = (x: number): number => x;
  } else if (3 * x1 === 1 && 3 * x2 === 2) {
    // x(t) = t to within one rounding of the control values: t = x.
    easing = (x: number): number => (x > 0 && x < 1 ? bernstein(y1, y2, x) : outside(x));
  } else {
    const inside = exactSolver(x1, y1, x2, y2);
    easing = (x: number): number => (x > 0 && x < 1 ? inside(x) : outside(x));
  }
  return registerEasing(easing, description, cubicBezierDerivative(x1, y1, x2, y2, g0, g1));
}

/**
 * dy/dx of the default cubicBezier easing: y'(t)/x'(t) at the solved t inside [0, 1] (at 0 and
 * 1 the one-sided limit from inside), the extension slopes outside. Where x'(t) = 0 the limit
 * is taken by l'Hôpital on the next derivatives; an infinite limit returns ±Number.MAX_VALUE.
 */
function cubicBezierDerivative(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  g0: number,
  g1: number,
): EasingFunction {
  const cx = 3 * x1;
  const bx = 3 * x2 - 6 * x1;
  const ax = 1 + 3 * x1 - 3 * x2;
  const cy = 3 * y1;
  const by = 3 * y2 - 6 * y1;
  const ay = 1 + 3 * y1 - 3 * y2;
  const solve = exactT(x1, x2);
  return (x: number): number => {
    if (Number.isNaN(x)) return x;
    if (x < 0) return g0;
    if (x > 1) return g1;
    const t = solve(x);
    // Derivatives of x and y in t, orders 1..3.
    const dx1 = (3 * ax * t + 2 * bx) * t + cx;
    const dy1 = (3 * ay * t + 2 * by) * t + cy;
    if (dx1 > 1e-300) return finite(dy1 / dx1);
    if (dy1 !== 0) return dy1 > 0 ? MAX : -MAX;
    const dx2 = 6 * ax * t + 2 * bx;
    const dy2 = 6 * ay * t + 2 * by;
    if (dx2 !== 0) return finite(dy2 / dx2);
    if (dy2 !== 0) return dy2 * (t < 0.5 ? 1 : -1) > 0 ? MAX : -MAX;
    return finite(ay / ax);
  };
}

/** t(x) for x in [0, 1] with the exact solver's choices (mirror, inflection). */
function exactT(x1: number, x2: number): (x: number) => number {
  const c = 3 * x1;
  const b = 3 * x2 - 6 * x1;
  const a = 1 + 3 * x1 - 3 * x2;
  const mc = 3 * (1 - x2);
  const mb = 3 * (1 - x1) - 6 * (1 - x2);
  const ma = 1 + 3 * (1 - x2) - 3 * (1 - x1);
  const inf = inflection(x1, x2);
  return (x: number): number => {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    if (inf !== undefined && Math.abs(x - inf.x0) <= inf.window) {
      return (
        inf.t0 + solveInflection(inf.x0, inf.x0lo, inf.p, inf.q, inf.a, -inf.t0, 1 - inf.t0, x)
      );
    }
    if (x <= 0.5) return solvePoly(a, b, c, x, x);
    return 1 - solvePoly(ma, mb, mc, 1 - x, 1 - x);
  };
}
