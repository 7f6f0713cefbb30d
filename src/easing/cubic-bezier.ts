/**
 * CSS `cubic-bezier(x1, y1, x2, y2)` (CSS Easing Functions 1 §2.2): the curve through
 * P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1), read as y as a function of x.
 */
import { assertFinite, assertInRange, rangeError, typeError } from '../internal/assert';
import { chromiumCubicBezier, gradient, toFinite } from './cubic-bezier-chromium';
import { CubicBezierDescription, registerEasing } from './registry';
import type { CompatOptions, EasingFunction } from './types';

const MAX = Number.MAX_VALUE;

// ------------------------------------------------------------------ the per-curve table
//
// The easing keeps one unboxed double array T per curve, built on the first call inside (0, 1):
//   T[0..14]: a, b, c, y1, y2 (the curve: x(t) = ((a·t + b)·t + c)·t, y's control values);
//             ma, mb, mc (the mirrored curve x̃(s) = 1 − x(1 − s)); t0, x0, x0lo, p, q, ai, w
//             (the flat inflection, see `inflection`; NaN when there is none);
//   then CELLS cells of STRIDE numbers, cell k for x in [k/CELLS, (k + 1)/CELLS):
//     X, g1..g5, p1, p2, Xlo, t: a node t ≈ t(k/CELLS) with X + Xlo = x(t) (the low part from
//     the mirrored curve when t > 1/2, so that it is accurate to ~1e-17 · (1 − X)), the Taylor
//     coefficients p1 = x'(t), p2 = x''(t)/2 (and a = x'''/6), and the quintic Hermite
//     interpolant of the inverse on [X, X_next]: t(x) ≈ t + w·(g1 + w·(g2 + … + w·g5)),
//     w = x − X, matching t, dt/dx = 1/x' and d²t/dx² = −x''/x'³ at both nodes (error ~1e-9 on
//     ordinary curves).
// A cell where x' nearly vanishes (a flat end or a flat inflection) has g1 = NaN, which sends
// its inputs to the safeguarded solves.

/** Number of x-uniform cells. */
const CELLS = 32;
/** Numbers per cell. */
const STRIDE = 10;
/** Offset of the first cell. */
const HEAD = 15;
/**
 * A Halley step h from t is accepted when |h| ≤ 2^-20·t(1 − t) (≤ 2^-22). Its error is about
 * |C|·|h|³, C = (x''/2x')² − x'''/6x', i.e. ≤ |C|·2^-66 in the middle: below an ulp of t for
 * |C| ≤ 2^13, which holds wherever x' ≥ 2^-9 (smaller slopes are marked in the table); towards
 * the ends the factor t(1 − t) keeps the bound relative to the distance to a flat end, where C
 * grows like 1/t². NaN (a marked cell) fails.
 */
const ACCEPT = 2 ** -20;
/** Within 2^-20 of an end the safeguarded solve (dominant-term start, mirrored near 1) is used. */
const TINY = 2 ** -20;

/** The placeholder table of a curve not evaluated inside (0, 1) yet: NaN everywhere. */
const PENDING: number[] = /*#__PURE__*/ Array.from(
  { length: HEAD + CELLS * STRIDE },
  () => Number.NaN,
);

/** Bernstein form y(t) = 3t(1−t)((1−t)·y1 + t·y2) + t³: exact at the ends, never overflows
 * before the final addition (3t(1−t) ≤ 3/4). */
function bernstein(y1: number, y2: number, t: number): number {
  const s = 1 - t;
  return 3 * t * s * (s * y1 + t * y2) + t * t * t;
}

/**
 * A fresh table (NaN cells) with T[0..14] filled in (layout above): the curve, the mirrored
 * curve and the flat inflection.
 */
function head(x1: number, y1: number, x2: number, y2: number): number[] {
  const T = PENDING.slice();
  const c = 3 * x1;
  const b = 3 * x2 - 6 * x1;
  const a = 1 + 3 * x1 - 3 * x2;
  T[0] = a;
  T[1] = b;
  T[2] = c;
  T[3] = y1;
  T[4] = y2;
  T[5] = 1 + 3 * (1 - x2) - 3 * (1 - x1);
  T[6] = 3 * (1 - x1) - 6 * (1 - x2);
  T[7] = 3 * (1 - x2);
  DD = inflection(T, x1, x2);
  return T;
}

/** The exact coefficients of the last curve `head` saw, when it has a flat inflection. */
let DD: number[][] | undefined;

/** The table T of cubic-bezier(x1, y1, x2, y2), from its control values k (layout above). */
function table(k: CubicBezierDescription): number[] {
  const y1 = k.y1;
  const y2 = k.y2;
  const T = head(k.x1, y1, k.x2, y2);
  // Huge y values: every input takes the safeguarded solve, which clamps to the finite range.
  if (!(Math.abs(y1) <= 2 ** 1000 && Math.abs(y2) <= 2 ** 1000)) return T;
  const a = T[0] as number;
  const b = T[1] as number;
  const c = T[2] as number;
  const ma = T[5] as number;
  const mb = T[6] as number;
  const mc = T[7] as number;
  const abc = DD;
  // Node k: t_k ≈ t(k/CELLS) (any t near it will do: the node's data are computed from t_k).
  // Near a flat inflection (|x − x0| ≤ 2w) the node comes from the exact coefficients.
  let t = 0;
  let X = 0;
  let Xlo = 0;
  let p1 = c;
  let p2 = b;
  let m = 1 / c;
  for (let k = 1, o = HEAD; k <= CELLS; k++, o += STRIDE) {
    // The inverse series t + m·Δ − p2·m³·Δ² (Δ = k/CELLS − X): within ~1e-4 of a cell on
    // ordinary curves, and a safeguarded solve where it leaves (t, 1).
    const v = k / CELLS - X;
    let tn = k === CELLS ? 1 : t + v * m - p2 * m * m * m * v * v;
    if (!(tn > t && tn < 1)) tn = solvePoly(a, b, c, k / CELLS, Number.NaN);
    const s = 1 - tn;
    const xs = ((ma * s + mb) * s + mc) * s;
    let Xn = tn > 0.5 ? 1 - xs : ((a * tn + b) * tn + c) * tn;
    let Xnlo = tn > 0.5 ? 1 - Xn - xs : 0;
    let p1n = (3 * a * tn + 2 * b) * tn + c;
    let p2n = 3 * a * tn + b;
    if (abc && Math.abs(Xn - (T[9] as number)) <= 2 * (T[14] as number)) {
      [Xn, Xnlo, p1n, p2n] = ddNode(abc, tn) as [number, number, number, number];
    }
    // Quintic Hermite of t(x) on [X, Xn]: t, t' = 1/x' and t'' = −x''/x'³ at both ends.
    const mn = 1 / p1n;
    const h = Xn - X;
    const ih = 1 / h;
    const g2 = -p2 * m * m * m;
    const A = (tn - t - (m + g2 * h) * h) * ih * ih * ih;
    const B = (mn - m - 2 * g2 * h) * ih * ih;
    const C = (-2 * p2n * mn * mn * mn - 2 * g2) * ih;
    T[o] = X;
    // A cell where x' drops below 2^-9 (a flat end, or around a flat inflection t0 = T[8]) is
    // left to the safeguarded solves: Halley's error constant ~x'''/x' is too large there.
    const t0 = T[8] as number;
    T[o + 1] =
      Math.min(p1, p1n, t0 > t && t0 < tn ? (T[11] as number) : 1) < 2 ** -9 ? Number.NaN : m;
    T[o + 2] = g2;
    T[o + 3] = 10 * A - 4 * B + C / 2;
    T[o + 4] = (7 * B - 15 * A - C) * ih;
    T[o + 5] = (C / 2 + 6 * A - 3 * B) * ih * ih;
    T[o + 6] = p1;
    T[o + 7] = p2;
    T[o + 8] = Xlo;
    T[o + 9] = t;
    t = tn;
    X = Xn;
    Xlo = Xnlo;
    p1 = p1n;
    p2 = p2n;
    m = mn;
  }
  return T;
}

/**
 * y near a flat end, x1 = 0 or x2 = 1 (ease-out, ease-in), within FLAT_END of it: there t(x)
 * behaves like √x, which the cells' polynomials in x follow poorly (their steps are rejected,
 * and the first cell has none). In the end's own frame, x̃(s) = (a·s + b)·s² = v with v = x or
 * 1 − x (exact there) and b = 3·x2 (or 3·(1 − x1)) > 0: two Halley steps from the series start,
 * the second accepted by the test of ACCEPT. Every term of the residual is O(v), so it keeps its
 * relative accuracy however small the slope (a cell's Taylor form about a distant node would
 * lose ~1e-17 absolute to rounding: 1e-14 in t at a slope of 1e-3). NaN elsewhere, or when the
 * step is not accepted (then the cells and the safeguarded solve take over).
 */
function flatEndValue(y1: number, y2: number, T: readonly number[], x: number): number {
  const start = x < FLAT_END && T[2] === 0;
  if (!start && !(x > 1 - FLAT_END && T[7] === 0)) return Number.NaN;
  const v = start ? x : 1 - x;
  const a = T[start ? 0 : 5] as number;
  const b = T[start ? 1 : 6] as number;
  // The start: three terms of the inverse series t = z·(1 − ρz/2 + 5(ρz)²/8 − …), z = √(v/b),
  // ρ = a/b (Lagrange inversion of z = t·√(1 + ρt)); its error, O((ρz)³), is left to the steps.
  const z = Math.sqrt(v / b);
  const r = (a / b) * z;
  let s = z * (1 + r * ((5 / 8) * r - 0.5));
  let step = 0;
  for (let i = 0; i < 2; i++) {
    const f = (a * s + b) * s * s - v;
    const d = (3 * a * s + 2 * b) * s;
    step = (f * d) / (d * d - f * (3 * a * s + b));
    s -= step;
  }
  if (!accepted(step, s)) return Number.NaN;
  return toFinite(start ? bernstein(y1, y2, s) : 1 - bernstein(1 - y2, 1 - y1, s));
}

/** The flat-end solve's reach from an end (`flatEndValue`): the three cells next to it. */
const FLAT_END = 3 / 32;

/**
 * Cell o's quintic guess of u = t − t_k at w = x − X: w·(g1 + w·g2 + w²·(g3 + w·g4 + w²·g5)),
 * in Estrin's order (a shorter dependency chain than Horner's: ≈ 8 % off a call).
 */
function guess(T: readonly number[], o: number, w: number): number {
  const w2 = w * w;
  return (
    w *
    ((T[o + 1] as number) +
      w * (T[o + 2] as number) +
      w2 * ((T[o + 3] as number) + w * (T[o + 4] as number) + w2 * (T[o + 5] as number)))
  );
}

/**
 * The Halley step from t_k + u on x(t_k + u) = x in cell o's Taylor form, w = x − X:
 * r = (X + Xlo − x) + u·p1 + u²·(p2 + u·a), d = r', q = r''/2, step = r·d/(d² − r·q).
 */
function halleyStep(T: readonly number[], o: number, w: number, u: number): number {
  const a = T[0] as number;
  const p1 = T[o + 6] as number;
  const p2 = T[o + 7] as number;
  const q = p2 + 3 * a * u;
  const r = (T[o + 8] as number) - w + u * p1 + u * u * (p2 + u * a);
  const d = p1 + u * (p2 + q);
  return (r * d) / (d * d - r * q);
}

/** A step is accepted when |step| ≤ ACCEPT·t·(1 − t) at the new t (see ACCEPT; NaN fails). */
function accepted(step: number, t: number): boolean {
  return Math.abs(step) <= ACCEPT * t * (1 - t);
}

/**
 * One Halley step (`halleyStep`): the new u when the step is accepted, else REJECT + u
 * clamped (NaN stays NaN).
 */
function halley(T: readonly number[], o: number, w: number, u: number): number {
  const step = halleyStep(T, o, w, u);
  return accepted(step, (T[o + 9] as number) + (u - step))
    ? u - step
    : REJECT + Math.max(-1, Math.min(1, u - step));
}

/**
 * `halley` returns REJECT + (the new u clamped to [−1, 1]) for a step it does not accept
 * (|u| < 1 for every accepted one, since t_k + u is then in (0, 1)).
 */
const REJECT = 4;

/**
 * y for every input that the one-step path of `exactEasing` does not answer (x in IO[0], and y
 * written there: see IO), from the curve's control values k and its table T:
 * - at the ends and outside [0, 1], the end-tangent lines (NaN for NaN);
 * - inside, near a flat end, two Halley steps in the end's own frame (`flatEndValue`);
 * - inside, a second Halley step when the first was not accepted;
 * - else the flat-inflection solve, or the safeguarded solve from the nearer end.
 *
 * One function on purpose, and it must stay above V8's inlining limit of 460 bytes of bytecode
 * (it is 716): inlined into the easing closure it would take most of V8's cumulative budget
 * (920 bytes) after a burst of such inputs (a tween sampling 0 and 1), and the closure's own
 * helpers (`bernstein`) would then be left as real calls everywhere, ≈ 2× slower per call.
 * `test/easing/inline-budget.test.ts` checks both.
 */
function rest(k: CubicBezierDescription, T: readonly number[]): void {
  const x = IO[0] as number;
  const { x1, y1, x2, y2 } = k;
  let y = Number.NaN;
  if (!(x > 0 && x < 1)) {
    if (x <= 0) {
      const g = toFinite(gradient(x1, y1, x2, y2));
      y = x === 0 || g === 0 ? 0 : toFinite(0 + g * x);
    } else if (x >= 1) {
      const g = toFinite(gradient(1 - x2, 1 - y2, 1 - x1, 1 - y1));
      y = x === 1 || g === 0 ? 1 : toFinite(1 + g * (x - 1));
    } else {
      y = x;
    }
    IO[0] = y;
    return;
  }
  let t = -1;
  if (x > TINY && x < 1 - TINY) {
    // Near a flat end the cells' guesses are poor or missing: the end's own series first.
    y = flatEndValue(y1, y2, T, x);
    if (Number.isNaN(y)) {
      const o = HEAD + STRIDE * ((x * CELLS) | 0);
      const w = x - (T[o] as number);
      let u = halley(T, o, w, guess(T, o, w));
      if (u > 2) u = halley(T, o, w, u - REJECT);
      t = (T[o + 9] as number) + u;
      if (u < 2) y = bernstein(y1, y2, t);
      else t -= REJECT;
    }
  }
  // No step was accepted (t is the last one's result, or −1).
  if (Number.isNaN(y)) {
    y = toFinite(
      Math.abs(x - (T[9] as number)) <= (T[14] as number)
        ? bernstein(y1, y2, (T[8] as number) + solveInflection(T, x))
        : x <= 0.5
          ? bernstein(y1, y2, solvePoly(T[0] as number, T[1] as number, T[2] as number, x, t))
          : 1 -
            bernstein(
              1 - y2,
              1 - y1,
              solvePoly(T[5] as number, T[6] as number, T[7] as number, 1 - x, 1 - t),
            ),
    );
  }
  IO[0] = y;
}

/**
 * `rest`'s argument x and its result y, passed through memory: V8 never inlines `rest`, and a
 * double passed to or returned from a call it does not inline travels boxed, in a fresh 16-byte
 * heap number each way (a tween's first frames on ease-out allocated 32 B a call that way).
 */
const IO = /*#__PURE__*/ new Float64Array(1);

/**
 * The default easing of a curve that is not the identity. The closure holds only the common
 * case, so that an engine can inline it into the caller's loop: inside (2^-20, 1 − 2^-20), the
 * cell's guess and one Halley step (the arithmetic of `halley`), when that step is accepted.
 * Everything else goes to `rest`. Nothing is computed before the first call inside (0, 1),
 * which builds the table (until then T is PENDING, whose NaN fails the acceptance test).
 */
function exactEasing(k: CubicBezierDescription): EasingFunction {
  let table_ = PENDING;
  const y1 = k.y1;
  const y2 = k.y2;
  // This closure must stay small enough for an engine to inline it into the caller's loop
  // (V8: 460 bytes of bytecode), so it spells out HEAD = 15, STRIDE = 10, CELLS = 32 and
  // TINY = 2^-20 (a module constant costs a context load and a TDZ check each), and takes
  // the guess and the step from `guess`, `halleyStep` and `accepted`, which inline in turn.
  return (x: number): number => {
    // A local copy: each read of the captured `let` would be a context load and a TDZ check.
    const T = table_;
    if (x > 2 ** -20 && x < 1 - 2 ** -20) {
      const o = 15 + 10 * ((x * 32) | 0);
      const w = x - (T[o] as number);
      const u = guess(T, o, w);
      const step = halleyStep(T, o, w, u);
      const t = (T[o + 9] as number) + (u - step);
      if (accepted(step, t)) return bernstein(y1, y2, t);
    }
    if (T === PENDING && x > 0 && x < 1) table_ = table(k);
    IO[0] = x;
    rest(k, table_);
    return IO[0] as number;
  };
}

// ------------------------------------------------------------------ the flat inflection
// Error-free transforms (Dekker/Knuth; JS has no FMA), used only when the table is built, for
// the curves whose x'(t) nearly vanishes at an interior inflection point.
const SPLIT = 134217729; // 2^27 + 1

/** hi + lo = a · b exactly (for |a·b| well inside the double range). */
function twoProd(a: number, b: number): number[] {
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
function ddAdd(a: readonly number[], b: readonly number[]): number[] {
  const a0 = a[0] as number;
  const b0 = b[0] as number;
  const s = a0 + b0;
  const bb = s - a0;
  const e = a0 - (s - bb) + (b0 - bb) + (a[1] as number) + (b[1] as number);
  const s2 = s + e;
  return [s2, e - (s2 - s)];
}

/** Double-double times double. */
function ddMulD(a: readonly number[], b: number): number[] {
  const p = twoProd(a[0] as number, b);
  return ddAdd(p, [(a[1] as number) * b, 0]);
}

/** Slope threshold below which the interior inflection gets its own solve. */
const FLAT_SLOPE = 0.25;

/**
 * Writes T[8..14] = t0, x0, x0lo, P, Q, a, w for the interior inflection t0 = −b/(3a) of x(t)
 * when the slope there, P = x'(t0), is below FLAT_SLOPE: x0 + x0lo = x(t0), P and Q = x''(t0)/2
 * in double-double from the exact coefficients (the power-basis coefficients in double would
 * already carry ~1e-16 errors, which a slope of 1e-6 turns into 1e-10 in t); the inflection
 * solve is used for |x − x0| ≤ w = min(x0, 1 − x0)/2. For every other curve (a cheap double
 * screen first) they stay NaN, an empty window.
 */
function inflection(T: number[], x1: number, x2: number): number[][] | undefined {
  const ax = T[0] as number;
  const bx = T[1] as number;
  // Cheap screen in double: the minimum slope c − b²/(3a) at t0 = −b/(3a) (within ~1e-15 of the
  // exact slope, so the margin only has to cover rounding).
  const guess = -bx / (3 * ax);
  if (!(ax > 0 && guess > 0 && guess < 1 && (T[2] as number) + bx * guess < FLAT_SLOPE + 1e-9)) {
    return undefined;
  }
  // Exact power-basis coefficients in double-double: c = 3x1, b = 3x2 − 6x1, a = 1 + 3x1 − 3x2.
  const c = twoProd(3, x1);
  const b = ddAdd(twoProd(3, x2), twoProd(-6, x1));
  const a = ddAdd(ddAdd([1, 0], c), twoProd(-3, x2));
  const ah = (a[0] as number) + (a[1] as number);
  const t0 = -((b[0] as number) + (b[1] as number)) / (3 * ah);
  // P = x'(t0) = (3a·t0 + 2b)·t0 + c and Q = 3a·t0 + b, in double-double.
  const a3t = ddMulD(ddMulD(a, 3), t0);
  const q = ddAdd(a3t, b);
  const p = ddAdd(ddMulD(ddAdd(a3t, ddAdd(b, b)), t0), c);
  const ph = (p[0] as number) + (p[1] as number);
  const xx = ddMulD(ddAdd(ddMulD(ddAdd(ddMulD(a, t0), b), t0), c), t0);
  const x0 = xx[0] as number;
  if (ah > 0 && t0 > 0 && t0 < 1 && ph < FLAT_SLOPE) {
    T.splice(
      8,
      7,
      t0,
      x0,
      xx[1] as number,
      ph,
      (q[0] as number) + (q[1] as number),
      ah,
      0.5 * Math.min(x0, 1 - x0),
    );
    return [a, b, c];
  }
  return undefined;
}

/**
 * [x(t) high, x(t) low, x'(t), x''(t)/2] in double-double from the exact coefficients abc =
 * [a, b, c] (for the nodes near a flat inflection, where the rounding of the double
 * coefficients would cost ~1e-16/x' in t).
 */
function ddNode(abc: readonly number[][], t: number): number[] {
  const [a, b, c] = abc as [number[], number[], number[]];
  const a3t = ddMulD(ddMulD(a, 3), t);
  const q = ddAdd(a3t, b);
  const p = ddAdd(ddMulD(ddAdd(a3t, ddAdd(b, b)), t), c);
  const xx = ddMulD(ddAdd(ddMulD(ddAdd(ddMulD(a, t), b), t), c), t);
  return [
    xx[0] as number,
    xx[1] as number,
    (p[0] as number) + (p[1] as number),
    (q[0] as number) + (q[1] as number),
  ];
}

// ------------------------------------------------------------------ the safeguarded solves

/** Largest number of safeguarded steps (Halley needs 1–5; geometric bisection ≤ ~70). */
const MAX_STEPS = 100;

/**
 * A start for x(t) = c·t + b·t² + a·t³ = x when no guess is usable: the smallest root of the
 * one-term balances c·t = x, b·t² = x, a·t³ = x (each term is the dominant one somewhere near
 * 0), so that tiny x (down to subnormals) starts on the right scale instead of halving its way
 * down from 1.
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
 * The u in (lo, hi) with e0 + (e1 + u·(p + u·(q + a·u))) = 0 for a cubic that increases on the
 * bracket: safeguarded Halley iteration from u (a step that leaves the bracket is replaced by
 * bisection, geometric while the bracket spans orders of magnitude above 0), stopping when
 * the step in u is below one unit in the last place. It never evaluates outside the bracket,
 * so it cannot converge to a root outside it.
 */
function halleySolve(
  e0: number,
  e1: number,
  p: number,
  q: number,
  a: number,
  lo: number,
  hi: number,
  u: number,
): number {
  for (let i = 0; i < MAX_STEPS; i++) {
    const f = e0 + (e1 + u * (p + u * (q + a * u)));
    if (f < 0) lo = u;
    else if (f > 0) hi = u;
    else return u;
    // Halley, written through r = f/x' so that no intermediate under- or overflows.
    const d = p + u * (2 * q + 3 * a * u);
    const r = f / d;
    let next = u - r / (1 - (r * (q + 3 * a * u)) / d);
    if (Math.abs(next - u) <= 2.3e-16 * Math.abs(u)) return next;
    if (!(next > lo && next < hi)) {
      next = lo > 0 && hi > 64 * lo ? Math.sqrt(lo * hi) : 0.5 * (lo + hi);
    }
    u = next;
    if (hi - lo <= 2.3e-16 * Math.max(-lo, hi)) break;
  }
  return u;
}

/**
 * The t in [0, 1] with ((a·t + b)·t + c)·t = x for a non-decreasing cubic (`halleySolve`).
 * Within 2^-20 of 0 (or without a usable guess) it starts from the one-term balance, since a
 * guess is on the wrong scale there whenever a higher power of t dominates (x1 ≈ 0).
 */
function solvePoly(a: number, b: number, c: number, x: number, guess: number): number {
  const t = guess > 0 && guess < 1 && x > TINY ? guess : smallRootGuess(a, b, c, x);
  return halleySolve(-x, 0, c, b, a, 0, 1, t);
}

/**
 * The same solve around the inflection t0 of x(t), in u = t − t0 (T[8..13] = t0, x0, x0lo, P,
 * Q, a): x(t0 + u) − x = (x0 − x) + x0lo + u·(P + u·(Q + a·u)), from the cube-root guess. The
 * residual is accurate to a few ulps of its own terms, so a vanishing slope at t0
 * (cubic-bezier(1, 0, 0, 1)) costs no precision.
 */
function solveInflection(T: readonly number[], x: number): number {
  const [t0, x0, x0lo, p, q, a] = T.slice(8, 14) as [
    number,
    number,
    number,
    number,
    number,
    number,
  ];
  const u = Math.cbrt((x - x0 - x0lo) / a);
  return halleySolve(x0 - x, x0lo, p, q, a, -t0, 1 - t0, u > -t0 && u < 1 - t0 ? u : 0);
}

// ------------------------------------------------------------------ the factory

/**
 * A CSS `cubic-bezier(x1, y1, x2, y2)` easing: y as a function of x on the cubic Bézier curve
 * P0 = (0, 0), P1 = (x1, y1), P2 = (x2, y2), P3 = (1, 1).
 *
 * Default (exact) solver. Construction only validates and keeps [x1, y1, x2, y2]; the first
 * call inside (0, 1) builds a per-curve table of 32 x-uniform cells, each with a node
 * t ≈ t(k/32), the Taylor coefficients of x(t) there (x(t_k) to ~1e-17 absolute near both ends,
 * from the mirrored curve above t = 1/2) and the quintic Hermite interpolant of the inverse
 * t(x). A call takes its cell's guess and one Halley step on the node's Taylor form, accepted
 * when the step is ≤ 2^-20·t(1 − t) (else a second step). Within 3/32 of a flat end (x1 = 0 or
 * x2 = 1) the solve runs in the end's own frame from its √x series. Otherwise (a rejected step,
 * a flat interior inflection, the last 2^-20 at either end) a safeguarded Halley iteration that
 * keeps a bracket, stops on the step in t (never on a residual in x), runs on the mirrored curve
 * above x = 1/2, starts from the dominant-term balance near the ends, and uses a double-double
 * residual around a flat inflection. y(t) is evaluated in Bernstein form. Contract, measured
 * against a correctly rounded reference (test/easing/cubic-bezier.test.ts): max |error in y|
 * ≤ 1e-14 for uniform x (measured 4.8e-15 over 10^6 pairs), ≤ 1e-12 within 2^-12 of the ends
 * (3.1e-14), ≤ 1e-11 on degenerate curves (3.3e-16). Exactly 0 at x = 0 and 1 at x = 1;
 * non-decreasing wherever the curve is (to within an ulp at ulp spacing); NaN in gives NaN
 * out; always finite for finite x; the value does not depend on earlier calls.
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
  const FN = 'cubicBezier';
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
  // The description is also what the easing reads its control values from.
  const k = new CubicBezierDescription(x1, y1, x2, y2);
  if (compat) {
    const chromium = chromiumCubicBezier(x1, y1, x2, y2);
    return registerEasing(chromium.solve, k, chromium.slope);
  }
  // The identity (y(t) = x(t)) returns x exactly; + 0 turns −0 into 0, like every other curve.
  return registerEasing(x1 === y1 && x2 === y2 ? (x: number) => x + 0 : exactEasing(k), k);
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
  return exactEasing(new CubicBezierDescription(x1, y1, x2, y2));
}

// ------------------------------------------------------------------ the derivative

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
  if (dx1 > 0) return toFinite((dy1 / dx1) * 12);
  if (dy1 !== 0) return dy1 > 0 ? MAX : -MAX;
  const dx2 = 3 * ax * t + bx;
  const dy2 = q1 * (3 * t - 2) + q2 * (1 - 3 * t) + t / 4;
  if (dx2 !== 0) return toFinite((dy2 / dx2) * 12);
  if (dy2 !== 0) return dy2 * (t < 0.5 ? 1 : -1) > 0 ? MAX : -MAX;
  return toFinite(((3 * q1 - 3 * q2 + 0.25) / ax) * 4);
}

/**
 * dy/dx of the default cubicBezier easing: y'(t)/x'(t) at the solved t inside [0, 1] (at 0 and
 * 1 the one-sided limit from inside), the extension slopes outside. The t solve mirrors the
 * curve for x > 1/2 and uses the inflection frame where the easing does, so the slope is
 * evaluated where x'(t) has relative accuracy. Where x'(t) = 0 the limit is taken by l'Hôpital;
 * an infinite limit (a vertical tangent) returns ±Number.MAX_VALUE. The solver state is built
 * on the first call inside [0, 1], so an unused derivative costs nothing.
 */
export function cubicBezierSlope(x1: number, y1: number, x2: number, y2: number): EasingFunction {
  let T: number[] | undefined;
  return (x: number): number => {
    if (!(x >= 0 && x <= 1)) {
      return x < 0
        ? toFinite(gradient(x1, y1, x2, y2)) + 0
        : x > 1
          ? toFinite(gradient(1 - x2, 1 - y2, 1 - x1, 1 - y1)) + 0
          : x;
    }
    T ??= head(x1, y1, x2, y2);
    const a = T[0] as number;
    const b = T[1] as number;
    const c = T[2] as number;
    const ma = T[5] as number;
    const mb = T[6] as number;
    if (Math.abs(x - (T[9] as number)) <= (T[14] as number)) {
      const u = solveInflection(T, x);
      return slope(
        a,
        b,
        y1,
        y2,
        (T[8] as number) + u,
        (T[11] as number) + u * (2 * (T[12] as number) + 3 * (T[13] as number) * u),
      );
    }
    if (x <= 0.5) {
      const t = x === 0 ? 0 : solvePoly(a, b, c, x, x);
      return slope(a, b, y1, y2, t, (3 * a * t + 2 * b) * t + c);
    }
    const s = x === 1 ? 0 : solvePoly(ma, mb, T[7] as number, 1 - x, 1 - x);
    return slope(ma, mb, 1 - y2, 1 - y1, s, (3 * ma * s + 2 * mb) * s + (T[7] as number));
  };
}
