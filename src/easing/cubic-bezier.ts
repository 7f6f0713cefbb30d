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

/** Largest number of safeguarded steps (Halley needs 1–5; geometric bisection ≤ ~70). */
const MAX_STEPS = 100;

/**
 * A start for x(t) = c·t + b·t² + a·t³ = x when no table guess is usable: the smallest root
 * of the one-term balances c·t = x, b·t² = x, a·t³ = x (each term is the dominant one somewhere
 * near 0), so that tiny x (down to subnormals) starts on the right scale instead of halving
 * its way down from 1.
 */
function smallRootGuess(a: number, b: number, c: number, x: number): number {
  let t = 1;
  if (c > 0) t = Math.min(t, x / c);
  if (b > 0) t = Math.min(t, Math.sqrt(x) / Math.sqrt(b));
  if (a > 0) t = Math.min(t, Math.cbrt(x) / Math.cbrt(a));
  // 0 only when the root is below the smallest subnormal: start (and stay) there.
  return t > 0 ? Math.min(t, 0.5) : Number.MIN_VALUE;
}

/**
 * The t in [0, 1] with ((a·t + b)·t + c)·t = x, for a non-decreasing cubic: safeguarded
 * Halley iteration (a step that leaves the bracket is replaced by bisection), stopping when the
 * step in t is below one unit in the last place. It never evaluates outside the bracket, so it
 * cannot converge to a root outside [0, 1].
 */
function solvePoly(a: number, b: number, c: number, x: number, guess: number): number {
  let lo = 0;
  let hi = 1;
  // Below 2^-20 the table's guess is on the wrong scale whenever a higher power of t dominates
  // (x1 ≈ 0), so the one-term balance is used; it is within a factor 3 of the root there.
  let t = guess > 0 && guess < 1 && x > TINY ? guess : smallRootGuess(a, b, c, x);
  for (let i = 0; i < MAX_STEPS; i++) {
    const f = ((a * t + b) * t + c) * t - x;
    if (f < 0) lo = t;
    else if (f > 0) hi = t;
    else return t;
    // Halley, written through r = f/x' so that no intermediate under- or overflows.
    const d = (3 * a * t + 2 * b) * t + c;
    const r = f / d;
    let next = t - r / (1 - (r * (3 * a * t + b)) / d);
    if (Math.abs(next - t) <= 2.3e-16 * t) return next;
    if (!(next > lo && next < hi)) {
      next = lo > 0 && hi > 64 * lo ? Math.sqrt(lo * hi) : 0.5 * (lo + hi);
    }
    t = next;
    if (hi - lo <= 2.3e-16 * hi) return t;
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
function solveInflection(inf: Inflection, x: number): number {
  const { x0, x0lo, p, q, a } = inf;
  let lo = -inf.t0;
  let hi = 1 - inf.t0;
  const dx = x0 - x + x0lo;
  let u = Math.cbrt(-dx / a);
  if (!(u > lo && u < hi)) u = 0;
  for (let i = 0; i < MAX_STEPS; i++) {
    const f = x0 - x + (x0lo + u * (p + u * (q + a * u)));
    if (f < 0) lo = u;
    else if (f > 0) hi = u;
    else return u;
    const d = p + u * (2 * q + 3 * a * u);
    const r = f / d;
    let next = u - r / (1 - (r * (q + 3 * a * u)) / d);
    if (Math.abs(next - u) <= 2.3e-16 * Math.abs(u)) return next;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    u = next;
    if (hi - lo <= 2.3e-16 * Math.max(-lo, hi)) break;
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

/**
 * The interior inflection t0 = −b/(3a) of x(t) when the slope there, P = x'(t0), is below
 * FLAT_SLOPE: x(t0), P and Q = x''(t0)/2 in double-double from the exact coefficients (the
 * power-basis coefficients in double would already carry ~1e-16 errors, which a slope of 1e-6
 * turns into 1e-10 in t). Undefined for every other curve (a cheap double screen first).
 */
function inflection(
  ax: number,
  bx: number,
  cx: number,
  x1: number,
  x2: number,
): Inflection | undefined {
  // Cheap screen in double: the minimum slope c − b²/(3a) at t0 = −b/(3a).
  if (!(ax > 0)) return undefined;
  const guess = -bx / (3 * ax);
  // (The double estimate is within ~1e-15 of the exact slope, so the margin only has to
  // cover rounding.)
  if (!(guess > 0 && guess < 1 && cx - (bx * bx) / (3 * ax) < FLAT_SLOPE + 1e-9)) return undefined;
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

/** Number of t-uniform segments of the per-curve guess table. */
const SEGMENTS = 16;
/** Number of x-uniform cells of the index that maps x to its first candidate segment. */
const CELLS = 32;
/**
 * The guess is accepted after one Householder step when that step is at most 2^-14·t: the
 * step's error is then about K·(2^-14·t)⁴ ≈ 1.4e-17·K·t⁴ (fourth-order convergence; K is a
 * ratio of x', x'', x''' that stays moderate on every curve whose slope does not nearly vanish,
 * and the curves where it does take the safeguarded solve). Otherwise the safeguarded solve
 * continues from the stepped value.
 */
const ACCEPT = 2 ** -14;
/**
 * Within 2^-20 of an end the table and the Householder step are skipped: the one-term-balance
 * start of the safeguarded solve is better there, and the step's products could underflow for
 * subnormal-scale control values.
 */
const TINY = 2 ** -20;

/**
 * The guess table of t(x): knots at t = j/16 with X_j = x(t_j), and on each segment the cubic
 * Hermite interpolant of the inverse, t ≈ t_j + w·(c1 + w·(c2 + w·c3)) with w = x − X_j,
 * matching t and dt/dx = 1/x'(t) at both knots (error ≈ 1e-5 on ordinary curves). Laid out as
 * [X_j, t_j, c1, c2, c3] per segment, then +∞. A segment whose end slope x' is 0 (x1 = 0 or
 * x2 = 1) gets non-finite coefficients, which send its inputs to the safeguarded solve.
 * `cell[k]` is the last segment starting at or below k/32.
 */
function guessTable(a: number, b: number, c: number): { seg: number[]; cell: number[] } {
  const h = 1 / SEGMENTS;
  const seg: number[] = [];
  let t = 0;
  let xPrev = 0;
  let mPrev = 1 / c;
  for (let j = 1; j <= SEGMENTS; j++) {
    const tNext = j * h;
    const xNext = ((a * tNext + b) * tNext + c) * tNext;
    const mNext = 1 / ((3 * a * tNext + 2 * b) * tNext + c);
    const id = 1 / (xNext - xPrev);
    const secant = h * id;
    seg.push(
      xPrev,
      t,
      mPrev,
      (3 * secant - 2 * mPrev - mNext) * id,
      (mPrev + mNext - 2 * secant) * id * id,
    );
    t = tNext;
    xPrev = xNext;
    mPrev = mNext;
  }
  seg.push(Number.POSITIVE_INFINITY);
  const cell: number[] = [];
  let j = 0;
  for (let k = 0; k < CELLS; k++) {
    while (j + 1 < SEGMENTS && (seg[5 * (j + 1)] as number) <= k / CELLS) j++;
    cell.push(j);
  }
  return { seg, cell };
}

/** The table's guess for t(x), x in [0, 1). */
function tableGuess(seg: readonly number[], cell: readonly number[], x: number): number {
  // One branch-free step past the cell's first segment, then (rarely) more.
  let j = cell[(x * CELLS) | 0] as number;
  j += +(x >= (seg[5 * j + 5] as number));
  while (x >= (seg[5 * j + 5] as number)) j++;
  const k = 5 * j;
  const w = x - (seg[k] as number);
  return (
    (seg[k + 1] as number) +
    w * ((seg[k + 2] as number) + w * ((seg[k + 3] as number) + w * (seg[k + 4] as number)))
  );
}

/**
 * y(t) for x(t) = ((a·t + b)·t + c)·t = x and y's control values p1, p2, from a start t0 that
 * one Householder step did not settle: one more step, then the safeguarded solve.
 */
function refine(
  a: number,
  b: number,
  c: number,
  p1: number,
  p2: number,
  x: number,
  t0: number,
): number {
  const step = householderStep(a, b, c, x, t0);
  let t = t0 - step;
  if (!(Math.abs(step) <= ACCEPT * t)) t = solvePoly(a, b, c, x, t);
  return bernstein(p1, p2, t);
}

/** Placeholder for a guess table not built yet. */
const NO_TABLE: number[] = [];

/**
 * The step of Householder's method of order 3 for f(t) = ((a·t + b)·t + c)·t − x (one
 * division, quartic convergence): f·(f'² − f·f''/2) / (f'³ − f·f'·f'' + f²·f'''/6); the new
 * iterate is t minus this step.
 */
function householderStep(a: number, b: number, c: number, x: number, t: number): number {
  const f = ((a * t + b) * t + c) * t - x;
  const d = (3 * a * t + 2 * b) * t + c;
  const q = 3 * a * t + b;
  return (f * (d * d - f * q)) / (d * (d * d - 2 * f * q) + a * f * f);
}

/**
 * The default easing for a curve that is neither the identity nor x(t) = t: y(x) inside (0, 1)
 * from the guess table, one Householder step and, when that step was not already tiny, the
 * safeguarded solve; the end-tangent lines outside.
 */
function exactEasing(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  g0: number,
  g1: number,
): EasingFunction {
  // Power basis of x(t) and of the mirrored curve x̃(s) = 1 − x(1 − s), whose control x values
  // are 1 − x2 and 1 − x1: solving x̃(s) = 1 − x for x > 1/2 keeps the root near 0 where the
  // Horner residual has relative accuracy.
  const c = 3 * x1;
  const b = 3 * x2 - 6 * x1;
  const a = 1 + 3 * x1 - 3 * x2;
  const inf = inflection(a, b, c, x1, x2);
  const huge = !(Math.abs(y1) <= 2 ** 1000 && Math.abs(y2) <= 2 ** 1000);
  // Every number the closures need lives in one unboxed double array: captured doubles would
  // each be a heap number, and allocating them was most of the construction cost.
  //   0 a, 1 b, 2 c, 3 y1, 4 y2: the curve; 5 ma, 6 mb, 7 mc, 8 my1, 9 my2: the mirrored curve;
  //   10 split: mirror above this x. Where x'(1) = 3(1 − x2) ≥ 0.6 the plain residual stays
  //      well conditioned up to the far end (measured: 4e-15 over 10^6 random pairs), so only
  //      the last 2^-20 is mirrored and the branch is always predicted;
  //   11, 12: the inflection window [k11 − k12, k11 + k12], empty when there is none;
  //   13 g0, 14 g1: the extension slopes.
  const k = [
    a,
    b,
    c,
    y1,
    y2,
    1 + 3 * (1 - x2) - 3 * (1 - x1),
    3 * (1 - x1) - 6 * (1 - x2),
    3 * (1 - x2),
    1 - y2,
    1 - y1,
    x2 <= 0.8 ? 1 - TINY : 0.5,
    inf === undefined ? 2 : inf.x0,
    inf === undefined ? -1 : inf.window,
    g0,
    g1,
  ];
  // The guess table is built on the first call inside the fast-path range, so a curve that is
  // built and never evaluated (or only at its ends) costs no table.
  let seg: number[] = NO_TABLE;
  let cell: number[] = NO_TABLE;

  /** Every input: the ends and outside, NaN, the inflection window, tiny distances to the ends. */
  const general = (x: number): number => {
    if (!(x > 0 && x < 1)) {
      const s0 = k[13] as number;
      const s1 = k[14] as number;
      if (x <= 0) return x === 0 || s0 === 0 ? 0 : finite(0 + s0 * x);
      if (x >= 1) return x === 1 || s1 === 0 ? 1 : finite(1 + s1 * (x - 1));
      return x; // NaN
    }
    const [a, b, c, y1, y2, ma, mb, mc, my1, my2, split] = k as [
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
      number,
    ];
    let y: number;
    if (inf !== undefined && Math.abs(x - inf.x0) <= inf.window) {
      y = bernstein(y1, y2, inf.t0 + solveInflection(inf, x));
    } else if (x < TINY) {
      y = bernstein(y1, y2, solvePoly(a, b, c, x, Number.NaN));
    } else if (x > 1 - TINY) {
      y = 1 - bernstein(my1, my2, solvePoly(ma, mb, mc, 1 - x, Number.NaN));
    } else {
      if (seg === NO_TABLE) ({ seg, cell } = guessTable(a, b, c));
      const guess = tableGuess(seg, cell, x);
      y =
        x <= split
          ? refine(a, b, c, y1, y2, x, guess)
          : 1 - refine(ma, mb, mc, my1, my2, 1 - x, 1 - guess);
    }
    return huge ? finite(y) : y;
  };
  if (huge) return general;

  // The hot path: table guess, one Householder step, accepted when the step was tiny. Kept
  // small so that V8 inlines it into the caller's loop; everything else goes to `general`.
  return (x: number): number => {
    if (
      x > TINY &&
      x < 1 - TINY &&
      seg !== NO_TABLE &&
      !(Math.abs(x - (k[11] as number)) <= (k[12] as number))
    ) {
      const g = tableGuess(seg, cell, x);
      // o = 0: solve x(t) = x; o = 5: the mirrored curve for 1 − x, and y = 1 − ỹ.
      const low = x <= (k[10] as number);
      const o = low ? 0 : 5;
      const xt = low ? x : 1 - x;
      const a = k[o] as number;
      const b = k[o + 1] as number;
      const c = k[o + 2] as number;
      const t0 = low ? g : 1 - g;
      const step = householderStep(a, b, c, xt, t0);
      const t = t0 - step;
      const y =
        Math.abs(step) <= ACCEPT * t
          ? bernstein(k[o + 3] as number, k[o + 4] as number, t)
          : refine(a, b, c, k[o + 3] as number, k[o + 4] as number, xt, t);
      return low ? y : 1 - y;
    }
    return general(x);
  };
}

/**
 * The default-mode easing of cubic-bezier(x1, y1, x2, y2) without validation or registration
 * (internal: for benchmarks that separate the solver's own construction cost from the
 * registry's; not exported from the package).
 */
export function unregisteredCubicBezier(
  x1: number,
  y1: number,
  x2: number,
  y2: number,
): EasingFunction {
  const g0 = startGradient(x1, y1, x2, y2) + 0;
  const g1 = endGradient(x1, y1, x2, y2) + 0;
  return exactEasing(x1, y1, x2, y2, g0, g1);
}

/**
 * A CSS `cubic-bezier(x1, y1, x2, y2)` easing: y as a function of x on the cubic Bézier curve
 * P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1).
 *
 * Default (exact) solver: x(t) = x is solved for t from a per-curve guess table (cubic Hermite
 * pieces of t(x), built on the first call) and one Householder step of order 3, accepted when
 * the step is ≤ 2^-14·t; otherwise a safeguarded Halley iteration that keeps a bracket and
 * stops on the step in t (never on a residual in x). The solve runs from the nearer end (the
 * mirrored curve above x = 1/2 when x2 > 0.8), starts from the dominant-term balance within 2^-20
 * of an end, and uses a double-double residual around a flat interior inflection. y(t) is
 * evaluated in Bernstein form. Contract, measured against a correctly rounded reference
 * (test/easing/cubic-bezier.test.ts): max |error in y| ≤ 1e-14 for uniform x (measured 2.8e-15
 * over 10^6 pairs), ≤ 1e-12 within 2^-12 of the ends (3.0e-15), ≤ 1e-11 on degenerate curves
 * (4.7e-16). Exactly 0 at x = 0 and 1 at x = 1; non-decreasing wherever the curve is (to
 * within an ulp at ulp spacing); NaN in gives NaN out; always finite for finite x.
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
    return registerEasing(chromium.solve, description, chromium.slope);
  }

  const g0 = startGradient(x1, y1, x2, y2) + 0; // + 0: a zero slope is +0, never −0
  const g1 = endGradient(x1, y1, x2, y2) + 0;
  let easing: EasingFunction;
  if (x1 === y1 && x2 === y2) {
    // The identity: y(t) = x(t) for every t, and both extension slopes are 1.
    easing = (x: number): number => x + 0; // + 0 turns −0 into 0, like every other curve
  } else if (3 * x1 === 1 && 3 * x2 === 2) {
    // x(t) = t to within one rounding of the control values (3·x1 and 3·x2 round to 1 and 2).
    easing = (x: number): number => {
      if (x > 0 && x < 1) return bernstein(y1, y2, x);
      if (x <= 0) return x === 0 || g0 === 0 ? 0 : finite(0 + g0 * x);
      if (x >= 1) return x === 1 || g1 === 0 ? 1 : finite(1 + g1 * (x - 1));
      return x;
    };
  } else {
    easing = exactEasing(x1, y1, x2, y2, g0, g1);
  }
  // The exact slope is not registered here (a WeakMap entry costs more than building the
  // whole solver): easingDerivative builds it from the description on first use.
  return registerEasing(easing, description);
}

/**
 * dy/dx = y'(t)/x'(t) at t, for x(t) with power-basis coefficients (ax, bx, ·) and y(t) with
 * control values y1, y2, where x'(t) = dx1 is passed in (the inflection frame computes it more
 * accurately). y's derivatives are taken in Bernstein form and scaled by 1/4, so control values
 * up to ±MAX_VALUE cannot overflow into NaN:
 *   y'/12 = (y1·(1−t)(1−3t) + y2·t(2−3t) + t²)/4,  y''/24 = (y1·(3t−2) + y2·(1−3t) + t)/4.
 * Where x'(t) = 0 the limit is taken by l'Hôpital on the next derivatives; an infinite limit is
 * ±MAX_VALUE.
 */
function slope(ax: number, bx: number, y1: number, y2: number, t: number, dx1: number): number {
  const q1 = y1 / 4;
  const q2 = y2 / 4;
  const dy1 = q1 * ((1 - t) * (1 - 3 * t)) + q2 * (t * (2 - 3 * t)) + (t * t) / 4;
  if (dx1 > 0) return finite((dy1 / dx1) * 12);
  if (dy1 !== 0) return dy1 > 0 ? MAX : -MAX;
  const dx2 = 3 * ax * t + bx;
  const dy2 = q1 * (3 * t - 2) + q2 * (1 - 3 * t) + t / 4;
  if (dx2 !== 0) return finite((dy2 / dx2) * 12);
  if (dy2 !== 0) return dy2 * (t < 0.5 ? 1 : -1) > 0 ? MAX : -MAX;
  return finite(((3 * q1 - 3 * q2 + 0.25) / ax) * 4);
}

/**
 * dy/dx of the default cubicBezier easing: y'(t)/x'(t) at the solved t inside [0, 1] (at 0 and
 * 1 the one-sided limit from inside), the extension slopes outside. The t solve mirrors the
 * curve for x > 1/2 and uses the inflection frame where the easing does, so the slope is
 * evaluated where x'(t) has relative accuracy. Where x'(t) = 0 the limit is taken by l'Hôpital;
 * an infinite limit (a vertical tangent) returns ±Number.MAX_VALUE. The solver state is built
 * on the first call, so an unused derivative costs nothing.
 */
export function cubicBezierSlope(x1: number, y1: number, x2: number, y2: number): EasingFunction {
  const g0 = startGradient(x1, y1, x2, y2) + 0;
  const g1 = endGradient(x1, y1, x2, y2) + 0;
  let inside: ((x: number) => number) | undefined;
  const build = (): ((x: number) => number) => {
    const c = 3 * x1;
    const b = 3 * x2 - 6 * x1;
    const a = 1 + 3 * x1 - 3 * x2;
    const mc = 3 * (1 - x2);
    const mb = 3 * (1 - x1) - 6 * (1 - x2);
    const ma = 1 + 3 * (1 - x2) - 3 * (1 - x1);
    const inf = inflection(a, b, c, x1, x2);
    return (x: number): number => {
      if (inf !== undefined && Math.abs(x - inf.x0) <= inf.window) {
        const u = solveInflection(inf, x);
        const dx1 = inf.p + u * (2 * inf.q + 3 * inf.a * u);
        return slope(a, b, y1, y2, inf.t0 + u, dx1);
      }
      if (x <= 0.5) {
        const t = x === 0 ? 0 : solvePoly(a, b, c, x, x);
        return slope(a, b, y1, y2, t, (3 * a * t + 2 * b) * t + c);
      }
      const s = x === 1 ? 0 : solvePoly(ma, mb, mc, 1 - x, 1 - x);
      return slope(ma, mb, 1 - y2, 1 - y1, s, (3 * ma * s + 2 * mb) * s + mc);
    };
  };
  return (x: number): number => {
    if (Number.isNaN(x)) return x;
    if (x < 0) return g0;
    if (x > 1) return g1;
    if (inside === undefined) inside = build();
    return inside(x);
  };
}
