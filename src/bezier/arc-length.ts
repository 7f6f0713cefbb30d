/**
 * A reusable constant-speed (arc-length) parameterization of a curve or a path.
 */
import { rangeError } from '../internal/assert';
import { GL4 } from '../internal/quadrature';
import { unitTangentFlat } from './derivative';
import { type Flat, toFlat } from './flat';
import { evalFlat, zeros } from './kernel';
import { speedAt, speedBreaks } from './speed';
import type { AccuracyOptions, BezierPath, Curve, Mutable, Point } from './types';
import { makePoint, readAccuracy, writePoint } from './validate';

/** Default relative accuracy of {@link arcLength}: along-path error ≤ 1e-8 × length. */
export const DEFAULT_ARC_ACCURACY = 1e-8;

/** Deepest halving of a table interval (2⁻³⁰ of a segment's parameter range). */
const MAX_DEPTH = 30;
/** An end speed below this fraction of the interval's mean speed counts as zero (cusp). */
const ZERO_SPEED = 1e-6;
/**
 * A failed check within this many tolerances accepts both halves unchecked: their inverse and
 * length errors are O(h¹²), so halving divides the error by about 4096.
 */
const LOOSE = 64;

/**
 * A constant-speed parameterization: distance s ∈ [0, length] ↔ curve parameter.
 *
 * The parameter of a path is global: segment index + local t, in [0, segments] (a single curve
 * has [0, 1]). For an open curve or path, s outside [0, length] is clamped; for a closed path it
 * wraps modulo the length (s = length is the end point, which is the start point). A non-finite
 * s or t throws RangeError. `pointAt`/`tangentAt` write into `out` and return it when given
 * (allocation-free), else return a new point.
 */
export interface ArcLength<P extends Point> {
  /** Total length (curve units), to the table's accuracy. */
  readonly length: number;
  /** Number of segments (1 for a curve). */
  readonly segments: number;
  /** Whether distances wrap (closed path). */
  readonly closed: boolean;
  /** Dimension of the points. */
  readonly dimension: 2 | 3;
  /** Number of table intervals (for diagnostics and benchmarks). */
  readonly intervals: number;
  /** The parameter (segment index + local t) at distance s from the start. */
  tAt(s: number): number;
  /** The distance from the start at parameter t ∈ [0, segments]. */
  sAt(t: number): number;
  /** The point at distance s. */
  pointAt(s: number, out?: Mutable<P>): P;
  /** The unit tangent at distance s (never NaN; see `bezierTangent` for cusps). */
  tangentAt(s: number, out?: Mutable<P>): P;
}

/** Options of {@link arcLength}. */
export interface ArcLengthOptions extends AccuracyOptions {}

/**
 * A build node: t, the speed's Taylor coefficients w₀…w₅ at t, t(s)'s b₁…b₅, then |pₖ|/p₀ for
 * k = 1…5 and Σₖ₌₆|pₖ|/p₀ (P = |B′|²; see `cauchyReaches`).
 */
const NODE = 18;

/**
 * The table is one packed array, ROW numbers per interval: start distance, 1/length, t₀, dt,
 * segment, flag (0: polynomial inverse; 1, 2, 3: Newton, zero speed at the start, end or both),
 * then the 11 inverse coefficients (see `hermiteInverse`): one allocation, and a query reads
 * one or two cache lines.
 */
const ROW = 17;
/** Offset of the inverse coefficients within a row. */
const COEF = 6;

/** The current segment's hodograph in power form, B′(t) = Σ eₖtᵏ (three numbers per term). */
let pow = /*#__PURE__*/ zeros(18);
/** Degree of `pow`. */
let powDeg = 0;
let q = /*#__PURE__*/ zeros(24);

/** Loads segment i's hodograph into `pow`: eₖ = C(m, k)·ΔᵏQ₀ from its Bernstein points Qⱼ. */
function loadSegment(f: Flat, i: number): void {
  const m = Math.max(f.deg[i] - 1, 0);
  const h = f.hod;
  const o = f.hoff[i];
  powDeg = m;
  if (m === 2) {
    // Cubic: e₀ = Q₀, e₁ = 2(Q₁ − Q₀), e₂ = Q₀ − 2Q₁ + Q₂.
    for (let c = 0; c < 3; c++) {
      const q0 = h[o + c];
      const q1 = h[o + 3 + c];
      pow[c] = q0;
      pow[3 + c] = 2 * (q1 - q0);
      pow[6 + c] = q0 - 2 * q1 + h[o + 6 + c];
    }
    return;
  }
  if (pow.length < 3 * (m + 1)) pow = zeros(3 * (m + 1));
  for (let j = 0; j < 3 * (m + 1); j++) pow[j] = h[o + j];
  // Forward differences in place: pow[k] = ΔᵏQ₀, then the binomial factor.
  for (let k = 1; k <= m; k++) {
    for (let j = m; j >= k; j--) {
      for (let c = 0; c < 3; c++) pow[3 * j + c] -= pow[3 * j - 3 + c];
    }
  }
  let binom = 1;
  for (let k = 1; k <= m; k++) {
    binom = (binom * (m - k + 1)) / k;
    for (let c = 0; c < 3; c++) pow[3 * k + c] *= binom;
  }
}

/**
 * Completes the n build nodes in slots o₀, o₀ + NODE, … (each holds its parameter t in nd[o]).
 * A build node at parameter t of the loaded segment is, in nd[o …]: t; the Taylor
 * coefficients wₖ = v⁽ᵏ⁾/k! of the speed v = |B′| = √P (P = |B′|², whose Taylor coefficients are
 * pₖ = Σ qᵢ·qₖ₋ᵢ with qᵢ those of B′), by the square-root recurrence
 *   w₀ = √p₀,  wₖ = (pₖ − Σ₀<ⱼ<ₖ wⱼwₖ₋ⱼ) / (2w₀);
 * then the Taylor coefficients b₁…b₅ of the inverse t(s), by reverting s − s₀ = Σ σₖhᵏ with
 * σₖ = wₖ₋₁/k (Abramowitz & Stegun 3.6.25, with cₖ = σₖ/σ₁):
 *   b₁ = 1/σ₁, b₂ = −c₂/σ₁², b₃ = (2c₂² − c₃)/σ₁³, b₄ = (5c₂c₃ − c₄ − 5c₂³)/σ₁⁴,
 *   b₅ = (6c₂c₄ + 3c₃² + 14c₂⁴ − c₅ − 21c₂²c₃)/σ₁⁵.
 * At a zero speed the b's are infinite; such nodes only bound intervals flagged for Newton.
 * With `withLengths`, also lens[k − 1] = the Hermite length between nodes k − 1 and k
 * (`hermiteLength`, from the data still in registers). One loop for a whole grid: a call per
 * node (the body is too big for V8 to inline) and the hodograph reloaded for each cost the
 * hairpin's build 5–10 % (25 nodes).
 */
function buildNodes(nd: number[], o0: number, n: number, withLengths: boolean): void {
  const e = pow;
  const cubic = powDeg === 2;
  // A cubic's hodograph, B′(t) = E + F·t + G·t² (read once, not per node).
  const ex = e[0];
  const ey = e[1];
  const ez = e[2];
  const fx = e[3];
  const fy = e[4];
  const fz = e[5];
  const gx = e[6];
  const gy = e[7];
  const gz = e[8];
  // The previous node's t and speed coefficients, for the Hermite length to the next.
  let ta = 0;
  let a0 = 0;
  let a1 = 0;
  let a2 = 0;
  let a3 = 0;
  let a4 = 0;
  let a5 = 0;
  for (let k = 0, o = o0; k < n; k++, o += NODE) {
    const t = nd[o];
    let p0: number;
    let p1: number;
    let p2: number;
    let p3: number;
    let p4: number;
    let p5 = 0;
    if (cubic) {
      // Cubic: B′(t + h) = B′(t) + B″(t)·h + G·h², so P is a quartic in h.
      const x1 = fx + 2 * t * gx;
      const y1 = fy + 2 * t * gy;
      const z1 = fz + 2 * t * gz;
      const x0 = ex + t * (fx + t * gx);
      const y0 = ey + t * (fy + t * gy);
      const z0 = ez + t * (fz + t * gz);
      p0 = x0 * x0 + y0 * y0 + z0 * z0;
      p1 = 2 * (x0 * x1 + y0 * y1 + z0 * z1);
      p2 = x1 * x1 + y1 * y1 + z1 * z1 + 2 * (x0 * gx + y0 * gy + z0 * gz);
      p3 = 2 * (x1 * gx + y1 * gy + z1 * gz);
      p4 = gx * gx + gy * gy + gz * gz;
    } else {
      // Other degrees out of line.
      seriesP(t);
      p0 = ps[0];
      p1 = ps[1];
      p2 = ps[2];
      p3 = ps[3];
      p4 = ps[4];
      p5 = ps[5];
    }
    // Normalized, ŵₖ = wₖ/w₀ = (qₖ − Σ₀<ⱼ<ₖ ŵⱼŵₖ₋ⱼ)/2 with qₖ = pₖ/p₀: the recurrence needs 1/p₀,
    // not √p₀, so it runs beside the square root; then cₖ = ŵₖ₋₁/k and 1/σ₁² = 1/p₀.
    const ip = 1 / p0;
    const w0 = Math.sqrt(p0);
    const v1 = 0.5 * p1 * ip;
    const v2 = 0.5 * (p2 * ip - v1 * v1);
    const v3 = 0.5 * p3 * ip - v1 * v2;
    const v4 = 0.5 * (p4 * ip - v2 * v2) - v1 * v3;
    const v5 = 0.5 * p5 * ip - (v1 * v4 + v2 * v3);
    const r = ip * w0;
    const w1 = w0 * v1;
    const w2 = w0 * v2;
    const w3 = w0 * v3;
    const w4 = w0 * v4;
    const w5 = w0 * v5;
    nd[o + 1] = w0;
    nd[o + 2] = w1;
    nd[o + 3] = w2;
    nd[o + 4] = w3;
    nd[o + 5] = w4;
    nd[o + 6] = w5;
    nd[o + 7] = r;
    if (rootCount < 0) {
      // The coefficient bound's data, where the zeros of P are not known (see `cauchyReaches`).
      nd[o + 12] = Math.abs(p1) * ip;
      nd[o + 13] = Math.abs(p2) * ip;
      nd[o + 14] = Math.abs(p3) * ip;
      nd[o + 15] = Math.abs(p4) * ip;
      nd[o + 16] = Math.abs(p5) * ip;
      nd[o + 17] = powDeg === 2 ? 0 : ps[6] * ip;
    }
    const c2 = 0.5 * v1;
    const c3 = v2 * THIRD;
    const c4 = 0.25 * v3;
    const c5 = 0.2 * v4;
    const c22 = c2 * c2;
    nd[o + 8] = -c2 * ip;
    nd[o + 9] = (2 * c22 - c3) * ip * r;
    nd[o + 10] = (5 * c2 * c3 - c4 - 5 * c22 * c2) * ip * ip;
    nd[o + 11] = (6 * c2 * c4 + 3 * c3 * c3 + 14 * c22 * c22 - c5 - 21 * c22 * c3) * ip * ip * r;
    if (withLengths && k > 0) {
      // `hermiteLength` between this node and the previous, from their data in registers.
      const h = t - ta;
      setLen(
        k - 1,
        h *
          (A0 * (a0 + w0) +
            h *
              (A1 * (a1 - w1) +
                h *
                  (A2 * (a2 + w2) +
                    h * (A3 * (a3 - w3) + h * (A4 * (a4 + w4) + h * A5 * (a5 - w5)))))),
      );
    }
    ta = t;
    a0 = w0;
    a1 = w1;
    a2 = w2;
    a3 = w3;
    a4 = w4;
    a5 = w5;
  }
}

/** p₀…p₅ and Σₖ₌₆ |pₖ| of the Taylor series of P at t, for a hodograph of degree ≠ 2. */
const ps = /*#__PURE__*/ zeros(7);

/** Writes P's Taylor data at t into `ps`: a Taylor shift of `pow` into `q`, then products. */
function seriesP(t: number): void {
  const m = powDeg;
  if (q.length < 3 * (m + 6)) q = zeros(3 * (m + 6));
  for (let j = 0; j < 3 * (m + 1); j++) q[j] = pow[j];
  for (let j = 3 * (m + 1); j < q.length; j++) q[j] = 0;
  // Taylor shift to t by repeated synthetic division; q[k] is final after pass k.
  for (let k = 0; k < m; k++) {
    for (let j = m - 1; j >= k; j--) {
      for (let c = 0; c < 3; c++) q[3 * j + c] += t * q[3 * j + 3 + c];
    }
  }
  ps[0] = dot(0, 0);
  ps[1] = 2 * dot(0, 1);
  ps[2] = 2 * dot(0, 2) + dot(1, 1);
  ps[3] = 2 * (dot(0, 3) + dot(1, 2));
  ps[4] = 2 * (dot(0, 4) + dot(1, 3)) + dot(2, 2);
  ps[5] = 2 * (dot(0, 5) + dot(1, 4) + dot(2, 3));
  let tail = 0;
  for (let k = 6; k <= 2 * m; k++) {
    let p = 0;
    for (let i = Math.max(0, k - m); i <= Math.min(k, m); i++) p += dot(i, k - i);
    tail += Math.abs(p);
  }
  ps[6] = tail;
}

const THIRD = 1 / 3;

/** qᵢ·qⱼ of the shifted hodograph coefficients in `q`. */
function dot(i: number, j: number): number {
  const a = 3 * i;
  const b = 3 * j;
  return q[a] * q[b] + q[a + 1] * q[b + 1] + q[a + 2] * q[b + 2];
}

/** Weights αₖ = (6)ₖ₊₁ / ((12)ₖ₊₁·(k + 1)) of the two-point Hermite rule below (falling factorials). */
const A0 = 1 / 2;
const A1 = 5 / 44;
const A2 = 1 / 33;
const A3 = 1 / 132;
const A4 = 1 / 660;
const A5 = 1 / 5544;

/**
 * ∫ v between nodes a and b by the two-point Hermite (Obreshkov) rule on their speed Taylor
 * coefficients, exact for degree 11: Σₖ αₖhᵏ⁺¹(wₖ(a) + (−1)ᵏwₖ(b)), h = t_b − t_a.
 */
function hermiteLength(nd: number[], a: number, b: number): number {
  const h = nd[b] - nd[a];
  return (
    h *
    (A0 * (nd[a + 1] + nd[b + 1]) +
      h *
        (A1 * (nd[a + 2] - nd[b + 2]) +
          h *
            (A2 * (nd[a + 3] + nd[b + 3]) +
              h *
                (A3 * (nd[a + 4] - nd[b + 4]) +
                  h * (A4 * (nd[a + 5] + nd[b + 5]) + h * A5 * (nd[a + 6] - nd[b + 6]))))))
  );
}

/**
 * The two-point Hermite τ(u) of degree 11 that inverts s(t) on the interval between nodes a and
 * b, of length W = r.ds, in normalized units u = (s − s_a)/W, τ = (t − t_a)/dt: τ and its first five derivatives
 * match the inverse's at both ends (the node's bₖ scaled by Wᵏ/dt). Written
 * τ = Tₐ(u) + u⁶·r(u − 1), Tₐ = Σₖ₌₁⁵ aₖuᵏ the Taylor polynomial at 0 and r of degree 5 found from
 * the Taylor coefficients at 1 by a triangular solve against (1 + x)⁶; stored as a₁…a₅, r₀…r₅
 * (`inverseAt` evaluates the two parts as independent Horner chains). Its error is O(W¹²) and
 * peaks at u = ½.
 */
function hermiteInverse(
  r: Refiner,
  nd: number[],
  a: number,
  b: number,
  out: number[],
  p: number,
): void {
  // W = r.ds, the row's length (a double argument would be boxed: this call is not inlined).
  const W = r.ds;
  const s1 = W / (nd[b] - nd[a]);
  const s2 = s1 * W;
  const s3 = s2 * W;
  const s4 = s3 * W;
  const s5 = s4 * W;
  const a1 = nd[a + 7] * s1;
  const a2 = nd[a + 8] * s2;
  const a3 = nd[a + 9] * s3;
  const a4 = nd[a + 10] * s4;
  const a5 = nd[a + 11] * s5;
  out[p + 0] = a1;
  out[p + 1] = a2;
  out[p + 2] = a3;
  out[p + 3] = a4;
  out[p + 4] = a5;
  // Taylor coefficients at u = 1 of the target minus those of Tₐ.
  const e0 = 1 - (a1 + a2 + a3 + a4 + a5);
  const e1 = nd[b + 7] * s1 - (a1 + 2 * a2 + 3 * a3 + 4 * a4 + 5 * a5);
  const e2 = nd[b + 8] * s2 - (a2 + 3 * a3 + 6 * a4 + 10 * a5);
  const e3 = nd[b + 9] * s3 - (a3 + 4 * a4 + 10 * a5);
  const e4 = nd[b + 10] * s4 - (a4 + 5 * a5);
  const e5 = nd[b + 11] * s5 - a5;
  // (1 + x)⁶·r(1 + x) has those coefficients: r's in powers of x = u − 1.
  const r0 = e0;
  const r1 = e1 - 6 * r0;
  const r2 = e2 - 6 * r1 - 15 * r0;
  const r3 = e3 - 6 * r2 - 15 * r1 - 20 * r0;
  const r4 = e4 - 6 * r3 - 15 * r2 - 20 * r1 - 15 * r0;
  out[p + 5] = r0;
  out[p + 6] = r1;
  out[p + 7] = r2;
  out[p + 8] = r3;
  out[p + 9] = r4;
  out[p + 10] = e5 - 6 * r4 - 15 * r3 - 20 * r2 - 15 * r1 - 6 * r0;
}

/**
 * τ(½) of the interpolant `hermiteInverse` would build, without building it: by symmetry
 * τ(½) = Σⱼ gⱼ·(Aⱼ + (−1)ʲBⱼ) over the normalized Taylor coefficients at both ends, with
 * gⱼ = 2⁻⁽ʲ⁺⁶⁾·Σₖ₌₀⁵⁻ʲ C(5 + k, k)·2⁻ᵏ the two-point Taylor basis at ½.
 */
function hermiteMid(nd: number[], a: number, b: number, W: number): number {
  const s1 = W / (nd[b] - nd[a]);
  const s2 = s1 * W;
  const s3 = s2 * W;
  return (
    0.5 +
    (193 / 1024) * (nd[a + 7] - nd[b + 7]) * s1 +
    (65 / 1024) * (nd[a + 8] + nd[b + 8]) * s2 +
    (37 / 2048) * (nd[a + 9] - nd[b + 9]) * s3 +
    (1 / 256) * (nd[a + 10] + nd[b + 10]) * s3 * W +
    (1 / 2048) * (nd[a + 11] - nd[b + 11]) * s3 * W * W
  );
}

/**
 * Writes to slope[0] E′(½) = v(t_c)·dt·τ′(½) − W, W = wst[depth], the slope at u = ½ of the distance error of the
 * interpolant `hermiteInverse` would build between nodes a and b, with the check node c at its middle
 * distance: τ′(½) = Σⱼ hⱼ·(Aⱼ − (−1)ʲBⱼ) over the normalized Taylor coefficients at both ends,
 * hⱼ the derivatives at ½ of the two-point Taylor basis (exact rationals).
 */
function midSlope(nd: number[], a: number, b: number, c: number, depth: number): void {
  // W from wst and the result to `slope`: double arguments and results of a call that is not
  // inlined are boxed.
  const W = wst[depth];
  const dt = nd[b] - nd[a];
  const s1 = W / dt;
  const s2 = s1 * W;
  const s3 = s2 * W;
  const s4 = s3 * W;
  const s5 = s4 * W;
  const d =
    693 / 256 -
    (437 / 512) * (nd[a + 7] + nd[b + 7]) * s1 -
    (61 / 256) * (nd[a + 8] - nd[b + 8]) * s2 -
    (57 / 1024) * (nd[a + 9] + nd[b + 9]) * s3 -
    (5 / 512) * (nd[a + 10] - nd[b + 10]) * s4 -
    (1 / 1024) * (nd[a + 11] + nd[b + 11]) * s5;
  slope[0] = nd[c + 1] * dt * d - W;
}

/** The result of `midSlope`. */
const slope = /*#__PURE__*/ zeros(1);

/**
 * Distance, in units of an interval's dt, that every complex zero of P = |B′|² must keep from the
 * interval: beyond the nearest zero the speed's and the inverse's series diverge, and within a
 * few dt of one the Hermite rules' error need not peak at the middle, where it is checked. At
 * 1.5, 2 of 6000 random 2D cubics (collapsed handles, a zero beyond the interval's end and off
 * the axis) had an interval pass at about 1.5 widths with its error peaking off the middle, at
 * 2.3e-8 and 2.8e-8·L; at 1.75 the worst of the same sweep is 5.4e-9·L, for 3 % more intervals.
 */
const REACH = 1.75;

/** The zeros of g = x′ + iy′ on the current (2D, degree ≤ 3) segment (see `loadRoots`). */
const rootRe = /*#__PURE__*/ zeros(2);
const rootIm = /*#__PURE__*/ zeros(2);
/** How many; −1: not known (3D or above degree 3), then `cauchyReaches` decides instead. */
let rootCount = 0;
/**
 * Allowance for rounding in the roots (a double root's are only good to about √ε). Absolute, so
 * within it of a zero no interval passes `keepsClear`, however short (see `refine`).
 */
const ROOT_SLACK = 1e-7;

/**
 * Finds the zeros of P = |B′|² for the loaded segment, when it is 2D and at most cubic. There
 * P = g·ḡ with g = x′ + iy′ (complex coefficients, degree m ≤ 2), so the zeros of P are those of
 * g and their conjugates, at the same distance from any real t: g's are in closed form. A leading
 * coefficient below 1e-13 of the largest is dropped (its zero lies far outside [0, 1]).
 */
function loadRoots(dim: 2 | 3): void {
  let n = powDeg;
  rootCount = -1;
  if (dim === 3 || n > 2) return;
  const e = pow;
  let big = 0;
  for (let k = 0; k <= n; k++)
    big = Math.max(big, e[3 * k] * e[3 * k] + e[3 * k + 1] * e[3 * k + 1]);
  while (n > 0 && e[3 * n] * e[3 * n] + e[3 * n + 1] * e[3 * n + 1] <= 1e-26 * big) n--;
  rootCount = n;
  if (n === 0) return;
  // Monic: a + bz (+ z²) after dividing by the leading coefficient l.
  const lr = e[3 * n];
  const li = e[3 * n + 1];
  const ld = 1 / (lr * lr + li * li);
  const ar = (e[0] * lr + e[1] * li) * ld;
  const ai = (e[1] * lr - e[0] * li) * ld;
  if (n === 1) {
    rootRe[0] = -ar;
    rootIm[0] = -ai;
    return;
  }
  const br = (e[3] * lr + e[4] * li) * ld;
  const bi = (e[4] * lr - e[3] * li) * ld;
  // q = −(b + √(b² − 4a))/2, the square root's sign chosen against cancellation; zeros q and a/q.
  const dr = br * br - bi * bi - 4 * ar;
  const di = 2 * br * bi - 4 * ai;
  const mod = Math.sqrt(dr * dr + di * di);
  let sr = Math.sqrt(0.5 * (mod + dr));
  let si = Math.sqrt(0.5 * (mod - dr));
  if (di < 0) si = -si;
  if (sr * br + si * bi < 0) {
    sr = -sr;
    si = -si;
  }
  const qr = -0.5 * (br + sr);
  const qi = -0.5 * (bi + si);
  const qd = qr * qr + qi * qi;
  rootRe[0] = qr;
  rootIm[0] = qi;
  rootRe[1] = qd > 0 ? (ar * qr + ai * qi) / qd : 0;
  rootIm[1] = qd > 0 ? (ai * qr - ar * qi) / qd : 0;
}

/**
 * Whether every zero of P is known and keeps more than lim from [ta, tb] (see `loadRoots`). At
 * lim = REACH·dt + ROOT_SLACK the speed and inverse series at both ends converge across the
 * interval, and the Hermite rules built from them behave as their O(dt¹²) error terms say.
 */
function keepsClear(ta: number, tb: number, lim: number): boolean {
  for (let j = 0; j < rootCount; j++) {
    const x = rootRe[j];
    const dx = x < ta ? ta - x : x > tb ? x - tb : 0;
    if (dx * dx + rootIm[j] * rootIm[j] <= lim * lim) return false;
  }
  return true;
}

/**
 * Share of the inverse tolerance an interval passed by `cauchyReaches` may use. That test keeps
 * zeros only dt from either end, so one can sit 0.87·dt over the middle: a collapsed-handle 2D
 * quartic passed its middle check at 0.94 of the tolerance with 2.1× the tolerance off the
 * middle (1.03e-8·L; 1 of 10000 sweep curves). At one half: 5.0e-9·L, 1 % more intervals.
 */
const CAUCHY_MARGIN = 0.5;

/**
 * Whether P = |B′|² has no zero (real or complex) within dt of the node at o, where its zeros are
 * not known (dt = t_b − t_a): true when Σₖ₌₁ |pₖ|dtᵏ < p₀ (then |P − p₀| < p₀ on that disc; the terms from k = 6
 * on are bounded by their sum times dt⁶, as dt ≤ 1). A Cauchy bound: it can understate the
 * distance to the nearest zero several times over (hence the exact `keepsClear` where it can).
 */
function cauchyReaches(nd: number[], o: number, a: number, b: number): boolean {
  // dt from the nodes a and b: a double argument would be boxed where this is not inlined.
  const r = Math.abs(nd[b] - nd[a]);
  const r2 = r * r;
  return (
    r * (nd[o + 12] + r * (nd[o + 13] + r * (nd[o + 14] + r * (nd[o + 15] + r * nd[o + 16])))) +
      r2 * r2 * r2 * nd[o + 17] <
    1
  );
}

/** dτ/du at u from the coefficients at c[k …] (see `hermiteInverse`). */
function inverseSlope(c: number[], k: number, u: number): number {
  const x = u - 1;
  const u2 = u * u;
  const u5 = u2 * u2 * u;
  const taylor =
    c[k] + u * (2 * c[k + 1] + u * (3 * c[k + 2] + u * (4 * c[k + 3] + u * 5 * c[k + 4])));
  const rest =
    c[k + 5] + x * (c[k + 6] + x * (c[k + 7] + x * (c[k + 8] + x * (c[k + 9] + x * c[k + 10]))));
  const slope =
    c[k + 6] + x * (2 * c[k + 7] + x * (3 * c[k + 8] + x * (4 * c[k + 9] + x * 5 * c[k + 10])));
  return taylor + u5 * (6 * rest + u * slope);
}

/**
 * max over [0, 1] of (4u(1 − u))⁶·|u − ½|, at (u − ½)² = 1/52: the most a slope G′ of the
 * interpolant's scaled error adds to its peak (see `gridInterval`).
 */
const TILT = 0.0858;

/** τ(u) from the coefficients at c[k …] (see `hermiteInverse`). */
function inverseAt(c: number[], k: number, u: number): number {
  const x = u - 1;
  const u3 = u * u * u;
  const taylor = u * (c[k] + u * (c[k + 1] + u * (c[k + 2] + u * (c[k + 3] + u * c[k + 4]))));
  const rest =
    c[k + 5] + x * (c[k + 6] + x * (c[k + 7] + x * (c[k + 8] + x * (c[k + 9] + x * c[k + 10]))));
  return taylor + u3 * u3 * rest;
}

/** Scratch lengths of the current segment's pieces. */
const lens = /*#__PURE__*/ zeros(64);

/** Scratch stack of build nodes for `refine` (the build is synchronous, so one suffices). */
const nodes = /*#__PURE__*/ zeros(NODE * (MAX_DEPTH + 8));
/** Scratch rows of the table being built (the build is synchronous, so one set suffices). */
const rows = /*#__PURE__*/ zeros(ROW * 64);

interface Refiner {
  f: Flat;
  i: number;
  relTol: number;
  invTol: number;
  /** Rows written so far. */
  n: number;
  /** Next free node slot in `nodes`. */
  top: number;
  /** Distance at the start of the next row. */
  s: number;
  /** Length of the next row. */
  ds: number;
}

/**
 * Interval lengths handed down `refine`'s recursion, by depth (double arguments and results of
 * a call that is not inlined are boxed: a heap number each).
 */
const wst = /*#__PURE__*/ zeros(MAX_DEPTH + 2);

/**
 * Writes row r.n (not yet counted; its coefficients are written by the caller) for the interval
 * between nodes a and b, of length r.ds, at distance r.s; advances r.s and returns the offset of
 * the row's coefficients in `rows`. No double arguments: they would be boxed where this call is
 * not inlined.
 */
function row(r: Refiner, a: number, b: number, flag: number): number {
  const o = ROW * r.n;
  // Double the scratch (a loop: spreading a long array overflows the call stack).
  if (o + ROW > rows.length) for (let k = rows.length; k < 2 * o + ROW; k++) rows.push(0);
  const w = rows;
  const nd = nodes;
  const ds = r.ds;
  w[o] = r.s;
  w[o + 1] = 1 / ds;
  w[o + 2] = nd[a];
  w[o + 3] = nd[b] - nd[a];
  w[o + 4] = r.i;
  w[o + 5] = flag;
  r.s += ds;
  return o + COEF;
}

/** Appends a Newton row (identity coefficients) for the interval between nodes a and b. */
function newtonRow(r: Refiner, a: number, b: number, flag: number): void {
  const o = row(r, a, b, flag);
  const c = rows;
  c[o] = 1;
  for (let k = 1; k < 11; k++) c[o + k] = 0;
  r.n++;
}

/** Appends the halves a–c and c–b (lengths A and B) of an interval, each with its inverse. */
function appendHalves(r: Refiner, a: number, c: number, b: number, A: number, B: number): void {
  r.ds = A;
  hermiteInverse(r, nodes, a, c, rows, row(r, a, c, 0));
  r.n++;
  r.ds = B;
  hermiteInverse(r, nodes, c, b, rows, row(r, c, b, 0));
  r.n++;
}

/**
 * Refines the interval between nodes a and b (its length in wst[depth]) and appends its
 * accepted intervals.
 */
function refine(r: Refiner, a: number, b: number, depth: number): void {
  const nd = nodes;
  const ta = nd[a];
  const tb = nd[b];
  const dt = tb - ta;
  let W = wst[depth];
  // A parent whose Taylor data did not reach this far can hand down a meaningless length.
  if (!(W > 0)) W = wst[depth] = gl4(r.f, r.i, ta, tb);
  if (!(W > 0)) return;
  const zeroA = nd[a + 1] * dt <= ZERO_SPEED * W;
  const zeroB = nd[b + 1] * dt <= ZERO_SPEED * W;
  // Within ROOT_SLACK of a known zero of P `keepsClear` fails however short the interval: once it
  // is shorter than the slack, it is treated as next to a zero speed (else its halving would
  // double the intervals at each level down to MAX_DEPTH).
  const stuck = REACH * dt <= ROOT_SLACK && rootCount > 0 && !keepsClear(ta, tb, ROOT_SLACK);
  // The check node's slot: the next free one.
  const mark = r.top;
  const c = mark;
  r.top += NODE;
  let A: number;
  let B: number;
  if (zeroA || zeroB || stuck) {
    // Next to a zero speed the Taylor data blow up: lengths by Gauss–Legendre, Newton at query.
    const tc = 0.5 * (ta + tb);
    A = gl4(r.f, r.i, ta, tc);
    B = gl4(r.f, r.i, tc, tb);
    if (Math.abs(A + B - W) <= r.relTol * W || depth >= MAX_DEPTH) {
      r.top = mark;
      r.ds = A + B;
      newtonRow(r, a, b, zeroA && !zeroB ? 1 : zeroB && !zeroA ? 2 : 3);
      return;
    }
    nd[c] = tc;
    buildNodes(nd, c, 1, false);
  } else {
    nd[c] = checkT(nd, a, b, W);
    buildNodes(nd, c, 1, false);
    A = hermiteLength(nd, a, c);
    B = hermiteLength(nd, c, b);
    // The halves' sum is about 4096× more accurate than W: |A + B − W| measures W's error
    // (compared without dividing: a NaN fails every test and splits).
    const lengthOk = Math.abs(A + B - W) <= LOOSE * r.relTol * W;
    // The check trusts the error to peak at the middle, as its O(W¹²) term says; where the
    // interval outruns the end nodes' Taylor data (a complex zero of P near) it need not: split.
    const reach =
      rootCount >= 0
        ? keepsClear(ta, tb, REACH * dt + ROOT_SLACK)
        : cauchyReaches(nd, a, a, b) && cauchyReaches(nd, b, a, b);
    // |A − B| is twice the middle error E(½); its slope there bounds how far the peak can drift
    // above it (as in `gridInterval`, where E′ caught off-middle peaks), added where it matters.
    let invErr = reach ? Math.abs(A - B) : Number.POSITIVE_INFINITY;
    const invTol2 = (rootCount >= 0 ? 2 : 2 * CAUCHY_MARGIN) * r.invTol;
    if (lengthOk && invErr <= LOOSE * invTol2) {
      midSlope(nd, a, b, c, depth);
      invErr += 2 * TILT * Math.abs(slope[0]);
      if (invErr <= invTol2) {
        r.top = mark;
        r.ds = A + B;
        hermiteInverse(r, nd, a, b, rows, row(r, a, b, 0));
        r.n++;
        return;
      }
      if (invErr <= LOOSE * invTol2) {
        r.top = mark;
        appendHalves(r, a, c, b, A, B);
        return;
      }
    }
    if (depth >= MAX_DEPTH) {
      r.top = mark;
      r.ds = gl4(r.f, r.i, ta, tb);
      newtonRow(r, a, b, 3);
      return;
    }
  }
  wst[depth + 1] = A;
  refine(r, a, c, depth + 1);
  wst[depth + 1] = B;
  refine(r, c, b, depth + 1);
  r.top = mark;
}

/**
 * Where the check node of the interval between nodes a and b goes: where the inverse puts the
 * middle distance (its error peaks there), kept off the ends.
 */
function checkT(nd: number[], a: number, b: number, W: number): number {
  const ta = nd[a];
  const dt = nd[b] - ta;
  const tc = ta + dt * hermiteMid(nd, a, b, W);
  return tc > ta + 0.125 * dt && tc < ta + 0.875 * dt ? tc : ta + 0.5 * dt;
}

// Gauss–Legendre 4-point nodes and weights on [−1, 1] (±x1, ±x2).
const X1 = GL4.x[2];
const X2 = GL4.x[3];
const W1 = GL4.w[2];
const W2 = GL4.w[3];

/** ∫ₐᵇ |B′| over segment i by 4-point Gauss–Legendre (cusp intervals and queries). */
function gl4(f: Flat, i: number, a: number, b: number): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const hod = f.hod;
  const o = f.hoff[i];
  const d = Math.max(f.deg[i] - 1, 0);
  return (
    h *
    (W1 * (speedAt(hod, o, d, m - h * X1) + speedAt(hod, o, d, m + h * X1)) +
      W2 * (speedAt(hod, o, d, m - h * X2) + speedAt(hod, o, d, m + h * X2)))
  );
}

/**
 * ∫ₐᵇ |B′| by 4-point Gauss–Legendre on both halves of [a, b]: what queries inside an interval
 * use. The build accepts an interval when the halves agree with the whole, which bounds the
 * whole's error at the interval's end only; inside, that error can peak higher (1.9e-8·L seen
 * on a collapsed handle whose error crossed zero at the end). The halves are about 256× closer.
 */
function gl4Halves(f: Flat, i: number, a: number, b: number): number {
  const m = 0.5 * (a + b);
  return gl4(f, i, a, m) + gl4(f, i, m, b);
}

/**
 * Builds, once, a constant-speed parameterization of a Bézier curve (any degree) or a path.
 *
 * Method: a segment whose speed may vanish is cut where its speed is stationary (cusps and
 * collapsed handles land on interval boundaries, as do segment joins; see `pieces`); a 2D cubic
 * whose speed keeps clear of zero starts from a grid of intervals sized from the zeros of |B′|²
 * (`gridSegment`, checked as `gridInterval` says); each piece is then halved adaptively. At every
 * interval end (a node) the speed's Taylor coefficients to fifth order come from the hodograph
 * (a square-root series), and from them those of the inverse t(s) (series reversion). Between
 * two nodes the length is the two-point Hermite rule on the speed data (exact for degree 11)
 * and t(s) the two-point Hermite interpolant of degree 11 (`hermiteInverse`). An interval is
 * accepted when, at a new node where the inverse puts the middle distance, (1) the halves'
 * lengths add up to the whole (within 64× of `accuracy`/2 relative: the halves are about 4096×
 * better) and (2) the middle distance is within `accuracy`/2 × (segment length) of half the
 * whole (the inverse's error peaks near there; the error's slope there, `midSlope`, bounds how
 * far the peak can rise above it), and (3) no complex zero of |B′|² comes near the
 * interval (beyond it the series diverge; near it the error need not peak at the middle): on a
 * 2D curve of degree ≤ 3 the zeros are found once per segment in closed form and must keep
 * 1.75·dt from the interval (`keepsClear`), elsewhere a coefficient bound must rule out any within
 * dt of either end (`cauchyReaches`, which passes less often, and then (2) allows half the
 * error); within 64× on (2), the two halves are accepted unchecked (halving divides the error
 * by about 4096).
 * No quadrature sums and no iterative root finding: each node costs one square root. `pointAt`
 * then costs a bucket lookup, two degree-5 Horner chains and one evaluation.
 * Intervals next to a zero speed (where the inverse has an infinite slope), and those shorter than
 * ROOT_SLACK within it of a known zero of |B′|² (a near-cusp, where the reach test cannot pass),
 * get their lengths by 4-point Gauss–Legendre and are marked, and there `tAt` runs Newton's
 * method on s(t) (Gauss–Legendre on both halves of [t₀, t]) kept inside the interval, with a
 * bisection fallback.
 *
 * Accuracy: along-path error |s(tAt(s)) − s| ≤ `accuracy` × length, relative (default 1e-8;
 * measured ≤ 3.3e-9 × length on the test cubics, 1.3e-10 on a 50-point road, ≤ 5.0e-9 on 10000
 * random 2D and 3D curves of degree 2–5 with near-cusps and collapsed handles, ≤ 5.1e-9 on 10000
 * random 2D cubics of the same families; see bench/bezier.md).
 * Cost: 2–16 intervals per cubic segment at the default (see bench/bezier.md);
 * `accuracy: 1e-6` builds fewer for tables rebuilt every frame.
 * Throws TypeError/RangeError for a bad curve, path or accuracy.
 */
export function arcLength<P extends Point>(
  input: Curve<P> | BezierPath<P>,
  options?: ArcLengthOptions,
): ArcLength<P> {
  const accuracy = readAccuracy('arcLength', options, DEFAULT_ARC_ACCURACY);
  const f = toFlat('arcLength', 'input', input);
  const count = f.count;
  if (segs.length < 2 * count + 2) segs = zeros(2 * count + 2);
  const r = refiner;
  r.f = f;
  r.relTol = 0.5 * accuracy;
  r.n = 0;
  r.s = 0;
  for (let i = 0; i < count; i++) {
    segs[2 * i] = r.s;
    segs[2 * i + 1] = r.n;
    loadSegment(f, i);
    loadRoots(f.dim);
    r.i = i;
    if (rootsClear()) {
      gridSegment(r, accuracy);
      continue;
    }
    const nb = pieces(f, i);
    // A rough segment length for the inverse tolerance: Gauss–Legendre over the pieces (the
    // Hermite rule over a whole piece can be far off where the Taylor data do not reach across
    // it).
    let rough = 0;
    for (let k = 0; k + 1 < nb; k++) rough += gl4(f, i, brk[k], brk[k + 1]);
    const nd = nodeSpace(NODE * (nb + MAX_DEPTH + 2));
    for (let k = 0; k < nb; k++) nd[NODE * k] = brk[k];
    buildNodes(nd, 0, nb, false);
    for (let k = 0; k + 1 < nb; k++) setLen(k, pieceLength(f, i, NODE * k, NODE * k + NODE));
    r.invTol = 0.5 * accuracy * rough;
    r.top = NODE * nb;
    for (let k = 0; k + 1 < nb; k++) {
      wst[0] = lens[k];
      refine(r, NODE * k, NODE * (k + 1), 0);
    }
  }
  const L = r.s;
  segs[2 * count] = L;
  segs[2 * count + 1] = r.n;
  return new ArcTable<P>(f, pack(r.n, count, L), r.n, L, accuracy);
}

/** Segment start distances and first rows of the table being built, interleaved. */
let segs = /*#__PURE__*/ zeros(16);

/** The one refiner state (the build is synchronous). */
const refiner: Refiner = {
  f: /*#__PURE__*/ toFlat('arcLength', 'input', [{ x: 0, y: 0 }]),
  i: 0,
  // Doubles from the start (0.5), so that these fields never change representation.
  relTol: 0.5,
  invTol: 0.5,
  n: 0,
  top: 0,
  s: 0.5,
  ds: 0.5,
};

/**
 * The table as one fresh array: the n rows, then the buckets (G = max(n, 1) entries; bucket k
 * holds the interval containing s = k·L/G, so a lookup is one multiply and a short walk), the
 * count + 1 segment start distances and the count + 1 first rows of each segment.
 */
function pack(n: number, count: number, L: number): number[] {
  const G = Math.max(n, 1);
  const b0 = ROW * n;
  const s0 = b0 + G;
  const size = s0 + 2 * (count + 1);
  if (rows.length < size) for (let k = rows.length; k < size; k++) rows.push(0);
  const w = rows;
  const step = L / G;
  // A rounding either way at a bucket's edge moves s by an ulp, and u clamps to the interval.
  for (let k = 0, i = 0; k < G; k++) {
    const s = k * step;
    while (i + 1 < n && w[ROW * i + ROW] <= s) i++;
    w[b0 + k] = i;
  }
  for (let k = 0; k <= count; k++) {
    w[s0 + k] = segs[2 * k];
    w[s0 + count + 1 + k] = segs[2 * k + 1];
  }
  return w.slice(0, size);
}

/** Length between the nodes at a and b: the Hermite rule, or GL4 next to a zero speed. */
function pieceLength(f: Flat, i: number, a: number, b: number): number {
  const nd = nodes;
  const W = hermiteLength(nd, a, b);
  const dt = nd[b] - nd[a];
  if (W > 0 && nd[a + 1] * dt > ZERO_SPEED * W && nd[b + 1] * dt > ZERO_SPEED * W) return W;
  return gl4(f, i, nd[a], nd[b]);
}

/**
 * Reach of the intervals `gridSegment` lays out, wider than REACH: halving rarely lands an interval
 * at the limit of the reach test, but a grid would put every interval there, where the middle
 * check is least reliable (before `gridInterval` bounded the peak's drift by the slope, a grid at
 * 0.95 of a 1.5 reach let 1.25e-8·L through; with it, 1.5 sweeps as clean as 2). At 1.5 the
 * intervals are wider but fail and get halved more often than they save tries, so 2 stays
 * (bench/bezier.md, session 5).
 */
const GRID_REACH = 2;
const GRID_INV = 1 / GRID_REACH;
const GRID_R2 = GRID_REACH * GRID_REACH - 1;
const GRID_R2INV = 1 / GRID_R2;

/**
 * The widest d ≤ 1 for which a zero x + iy of P keeps more than R·d from [t, t + d]
 * (R = GRID_REACH), with u = x − t, b = |y|: √(u² + b²)/R when u ≤ 0, b/R when b > R·u (the
 * zero is then over the interval), else the root of (u − d)² + b² = R²d²,
 * d = (√(R²u² + (R² − 1)b²) − u)/(R² − 1).
 */
function reachWidth(u: number, b: number): number {
  return u <= 0
    ? Math.sqrt(u * u + b * b) * GRID_INV
    : b > GRID_REACH * u
      ? b * GRID_INV
      : (Math.sqrt(GRID_REACH * GRID_REACH * u * u + GRID_R2 * b * b) - u) * GRID_R2INV;
}

/**
 * Builds the current segment (r.i) from a grid of intervals each within GRID_REACH of the known
 * zeros of P (the last two share what is left): the adaptive halving then starts at intervals
 * that can pass, instead of halving down to them from [0, 1] one check (one node) at a time.
 * Called only when every zero keeps CLEAR from [0, 1], so each step is at least about
 * CLEAR/GRID_REACH. Grid node k sits in slot 2k and the check node of interval k, at its middle
 * parameter, in slot 2k + 1. The grid's chain of steps comes first; then all the nodes and the
 * Hermite lengths of the halves in one loop (`buildNodes`) before any test: independent work the
 * processor overlaps.
 */
function gridSegment(r: Refiner, accuracy: number): void {
  let nd = nodeSpace(NODE * (3 + MAX_DEPTH + 2));
  nd[0] = 0;
  let t = 0;
  let k = 0;
  for (;;) {
    // The widest step d ≤ 1 that keeps every zero more than GRID_REACH·d away (`reachWidth`).
    let d = 1;
    for (let j = 0; j < rootCount; j++) {
      const dj = reachWidth(rootRe[j] - t, Math.abs(rootIm[j]));
      if (dj < d) d = dj;
    }
    const rest = 1 - t;
    const next = rest <= d ? 1 : t + Math.min(d, 0.5 * rest);
    const a = 2 * NODE * k;
    nd = nodeSpace(a + NODE * (3 + MAX_DEPTH + 2));
    nd[a + 2 * NODE] = next;
    nd[a + NODE] = 0.5 * (t + next);
    k++;
    if (next === 1) break;
    t = next;
  }
  buildNodes(nd, 0, 2 * k + 1, true);
  // The rough length in the grid intervals' order: A + B each.
  let rough = 0;
  for (let j = 0; j < k; j++) rough += lens[2 * j] + lens[2 * j + 1];
  r.invTol = 0.5 * accuracy * rough;
  r.top = NODE * (2 * k + 1);
  for (let j = 0; j < k; j++) gridInterval(r, j);
}

/**
 * Tests and appends grid interval j, between nodes a = 2j and a + 2 (slots of NODE), whose check
 * node a + 1 sits at its middle parameter and splits its length into A and B = lens[2j],
 * lens[2j + 1] (Hermite rules, about 4096× closer than one over the whole: their sum is the
 * interval's length).
 *
 * The inverse τ(u) over the whole is built first (as the row it would be), then compared with
 * the check node: the true τ is ½ at u_c = A/(A + B), so the distance error there is
 * E(u_c) = (τ(u_c) − ½)·dt·v(t_c), and its slope E′(u_c) = τ′(u_c)·dt·v(t_c) − (A + B). A
 * two-point Hermite interpolant with six conditions at each end errs by ω(u)·G(u),
 * ω = (4u(1 − u))⁶, G smooth: from E and E′ at u_c come G and G′, and with G linear the peak of
 * |ω·G| is at most |G(½)| + TILT·|G′| (a zero of P near one end tilts G; the slope term caught
 * the intervals whose error peaked up to 1.36× above |G(½)| in the 2D-cubic sweeps). That peak
 * is held to `accuracy`/2 × (segment length), as `refine` holds the middle error; within LOOSE×
 * of it both halves are accepted unchecked, else they are refined.
 * No reach test: grid intervals reach by construction (GRID_REACH > REACH).
 */
function gridInterval(r: Refiner, j: number): void {
  const nd = nodes;
  // Lengths from `lens`, not as arguments: doubles passed to a call that is not inlined are boxed.
  const A = lens[2 * j];
  const B = lens[2 * j + 1];
  const a = 2 * NODE * j;
  const c = a + NODE;
  const b = c + NODE;
  const W = A + B;
  // A meaningless length (no finite Taylor data): the general path decides.
  if (!(A > 0 && B > 0)) {
    wst[0] = W;
    refine(r, a, b, 0);
    return;
  }
  r.ds = W;
  const p = row(r, a, b, 0);
  hermiteInverse(r, nd, a, b, rows, p);
  // The error E(u) = s(t(τ(u))) − s_a − u·W and its slope at u_c, in distance units.
  const u = A / W;
  const vdt = (nd[b] - nd[a]) * nd[c + 1];
  const e = (inverseAt(rows, p, u) - 0.5) * vdt;
  const e1 = inverseSlope(rows, p, u) * vdt - W;
  // E = ω·G with ω = (4u(1 − u))⁶: G = E/ω and G′ = (E′ω − ω′E)/ω² at u_c, then the peak of
  // ω·G for G linear; all scaled by ω² (no division; a NaN fails every test and splits).
  const q = 4 * u * (1 - u);
  const q2 = q * q;
  const om = q2 * q2 * q2;
  const g1 = e1 * om - 24 * q2 * q2 * q * (1 - 2 * u) * e;
  const err = Math.abs(e * om + g1 * (0.5 - u)) + TILT * Math.abs(g1);
  const tol = r.invTol * om * om;
  if (err <= tol) {
    r.n++;
    return;
  }
  // Not accepted: undo the row's advance of r.s (it is overwritten below).
  r.s -= W;
  if (err <= LOOSE * tol) {
    appendHalves(r, a, c, b, A, B);
    return;
  }
  wst[1] = A;
  refine(r, a, c, 1);
  wst[1] = B;
  refine(r, c, b, 1);
}

/** The node scratch with room for n numbers (grown in place, keeping its contents). */
function nodeSpace(n: number): number[] {
  const nd = nodes;
  for (let k = nd.length; k < n; k++) nd.push(0);
  return nd;
}

/** lens[k] = W (grown in place). */
function setLen(k: number, W: number): void {
  if (k === lens.length) lens.push(W);
  else lens[k] = W;
}

/** Piece boundaries of the current segment (see `pieces`). */
let brk: number[] = [0, 1];

/**
 * Writes the piece boundaries of segment i into `brk` and returns their count: 0 and 1 when its
 * speed cannot vanish (see `clearOfZero`), else also every stationary point of the speed
 * (`speedBreaks`), so that cusps and collapsed handles land on interval boundaries.
 */
function pieces(f: Flat, i: number): number {
  const m = Math.max(f.deg[i] - 1, 0);
  if (sub.length < 6 * (m + 1) * (CLEAR_DEPTH + 1)) sub = zeros(6 * (m + 1) * (CLEAR_DEPTH + 1));
  if (clearOfZero(f.hod, f.hoff[i], m, 0)) {
    brk[0] = 0;
    brk[1] = 1;
    return 2;
  }
  brk = speedBreaks(f, i);
  return brk.length;
}

/**
 * Whether the zeros of P are known (see `loadRoots`) and all keep CLEAR from [0, 1]: then the
 * speed cannot vanish on the segment, and the reach test alone grades the intervals towards them.
 */
function rootsClear(): boolean {
  if (rootCount < 0) return false;
  for (let j = 0; j < rootCount; j++) {
    const x = rootRe[j];
    const dx = x < 0 ? -x : x > 1 ? x - 1 : 0;
    if (dx * dx + rootIm[j] * rootIm[j] <= CLEAR * CLEAR) return false;
  }
  return true;
}

/** Distance from [0, 1] beyond which `rootsClear` trusts a known zero of P not to matter. */
const CLEAR = 0.01;

/** Halvings `clearOfZero` tries before giving up. */
const CLEAR_DEPTH = 3;
/** Scratch halves for `clearOfZero`, two per level. */
let sub = /*#__PURE__*/ zeros(6 * 8 * (CLEAR_DEPTH + 1));

/**
 * Whether the hodograph of degree m at c[o …] (Bernstein points Qⱼ) provably stays away from the
 * origin: every Qⱼ strictly on the side of d = ΣQⱼ (so B′·d > 0 throughout, the convex hull
 * property), or, failing that, both De Casteljau halves clear, up to CLEAR_DEPTH halvings.
 */
function clearOfZero(c: number[], o: number, m: number, depth: number): boolean {
  let dx = 0;
  let dy = 0;
  let dz = 0;
  for (let j = 0; j <= m; j++) {
    dx += c[o + 3 * j];
    dy += c[o + 3 * j + 1];
    dz += c[o + 3 * j + 2];
  }
  let clear = true;
  for (let j = 0; j <= m && clear; j++) {
    clear = c[o + 3 * j] * dx + c[o + 3 * j + 1] * dy + c[o + 3 * j + 2] * dz > 0;
  }
  if (clear) return true;
  if (depth >= CLEAR_DEPTH || m === 0) return false;
  // Halve at ½: the left half's points are the first of each De Casteljau level, the right's the
  // last; the working copy lives in the right half's slots.
  const n3 = 3 * (m + 1);
  const left = 2 * n3 * depth;
  const right = left + n3;
  const w = sub;
  for (let k = 0; k < n3; k++) w[right + k] = c[o + k];
  for (let j = 0; j <= m; j++) {
    for (let k = 0; k < 3; k++) w[left + 3 * j + k] = w[right + k];
    for (let q = 0; q < m - j; q++) {
      for (let k = 0; k < 3; k++) {
        const p = right + 3 * q + k;
        w[p] = 0.5 * (w[p] + w[p + 3]);
      }
    }
  }
  return clearOfZero(w, left, m, depth + 1) && clearOfZero(w, right, m, depth + 1);
}

const p3 = /*#__PURE__*/ zeros(3);

/** The table behind {@link arcLength}: state lives here, methods on the prototype. */
class ArcTable<P extends Point> implements ArcLength<P> {
  readonly length: number;
  readonly segments: number;
  readonly closed: boolean;
  readonly dimension: 2 | 3;
  readonly intervals: number;
  readonly #f: Flat;
  /** The packed table (see `pack`): rows, buckets, segment starts, first rows. */
  readonly #tab: number[];
  /** Offsets of the buckets, the segment start distances and the segments' first rows. */
  readonly #bk: number;
  readonly #ss: number;
  readonly #sf: number;
  readonly #scaleG: number;
  readonly #newtonTol: number;
  /** Result of the last `locate`: segment and local t. */
  #locSeg = 0;
  #locT = 0;

  constructor(f: Flat, tab: number[], N: number, L: number, accuracy: number) {
    this.length = L;
    this.segments = f.count;
    this.closed = f.closed;
    this.dimension = f.dim;
    this.intervals = N;
    this.#f = f;
    this.#tab = tab;
    const G = Math.max(N, 1);
    this.#bk = ROW * N;
    this.#ss = ROW * N + G;
    this.#sf = this.#ss + f.count + 1;
    this.#scaleG = L > 0 ? G / L : 0;
    this.#newtonTol = 0.25 * accuracy * L;
  }

  #wrap(s: number, fn: string): number {
    const L = this.length;
    if (!(s - s === 0)) rangeError(fn, 's', 'a finite number', s);
    if (s > 0 && s < L) return s;
    if (!this.closed || !(L > 0)) return s <= 0 ? 0 : L;
    const r = s % L;
    return r < 0 ? r + L : r === 0 && s > 0 ? L : r;
  }

  /** Sets #locSeg/#locT to the segment and local t at the (wrapped) distance s. */
  #locate(s: number): void {
    const N = this.intervals;
    if (s <= 0 || N === 0) {
      this.#locSeg = 0;
      this.#locT = 0;
      return;
    }
    if (s >= this.length) {
      this.#locSeg = this.segments - 1;
      this.#locT = 1;
      return;
    }
    const tab = this.#tab;
    let k = Math.floor(s * this.#scaleG);
    if (k >= N) k = N - 1;
    let i = tab[this.#bk + k];
    while (i + 1 < N && tab[ROW * i + ROW] <= s) i++;
    const o = ROW * i;
    this.#locSeg = tab[o + 4];
    let u = (s - tab[o]) * tab[o + 1];
    if (u < 0) u = 0;
    else if (u > 1) u = 1;
    const t0 = tab[o + 2];
    const dt = tab[o + 3];
    const fl = tab[o + 5];
    if (fl === 0) {
      const tau = inverseAt(tab, o + COEF, u);
      this.#locT = tau <= 0 ? t0 : tau >= 1 ? t0 + dt : t0 + dt * tau;
      return;
    }
    // s grows like (t − t_cusp)² next to a zero speed: start from that shape.
    const guess = fl === 1 ? Math.sqrt(u) : fl === 2 ? 1 - Math.sqrt(1 - u) : u;
    this.#locT = this.#newton(this.#locSeg, t0, dt, tab[o], s, t0 + dt * guess);
  }

  /** Newton's method on s(t) = s0 + ∫ |B′| − s, kept inside [t0, t0 + dt] (bisection fallback). */
  #newton(si: number, t0: number, dt: number, s0: number, s: number, guess: number): number {
    const f = this.#f;
    const tol = this.#newtonTol;
    let lo = t0;
    let hi = t0 + dt;
    let t = guess;
    const m = Math.max(f.deg[si] - 1, 0);
    const ho = f.hoff[si];
    for (let it = 0; it < 60; it++) {
      const e = s0 + gl4Halves(f, si, t0, t) - s;
      if (e <= tol && e >= -tol) return t;
      if (e > 0) hi = t;
      else lo = t;
      const v = speedAt(f.hod, ho, m, t);
      let next = v > 0 ? t - e / v : lo - 1;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      t = next;
      if (hi - lo <= 1e-15 * Math.max(1, Math.abs(t))) return t;
    }
    return t;
  }

  #output(out: Mutable<P> | undefined, x: number, y: number, z: number): P {
    if (out === undefined) return makePoint<P>(this.dimension, x, y, z);
    return writePoint(out as unknown as P, this.dimension, x, y, z);
  }

  tAt(s: number): number {
    this.#locate(this.#wrap(s, 'arcLength(…).tAt'));
    return this.#locSeg + this.#locT;
  }

  sAt(t: number): number {
    const count = this.segments;
    if (!(t - t === 0)) rangeError('arcLength(…).sAt', 't', 'a finite number', t);
    if (t < 0 || t > count) rangeError('arcLength(…).sAt', 't', `a number in [0, ${count}]`, t);
    const si = t >= count ? count - 1 : Math.floor(t);
    const lt = t - si;
    const tab = this.#tab;
    if (lt >= 1) return tab[this.#ss + si + 1];
    let lo = tab[this.#sf + si];
    let hi = tab[this.#sf + si + 1] - 1;
    if (hi < lo) return tab[this.#ss + si];
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (tab[ROW * mid + 2] <= lt) lo = mid;
      else hi = mid - 1;
    }
    const t0 = tab[ROW * lo + 2];
    return tab[ROW * lo] + gl4Halves(this.#f, si, t0, Math.max(lt, t0));
  }

  pointAt(s: number, out?: Mutable<P>): P {
    this.#locate(this.#wrap(s, 'arcLength(…).pointAt'));
    const f = this.#f;
    const si = this.#locSeg;
    const t = this.#locT;
    if (f.deg[si] === 3 && out !== undefined) {
      // The common case inline: a cubic segment written into `out`.
      const c = f.ctrl;
      const o = f.off[si];
      const u = 1 - t;
      const a = u * u * u;
      const b = 3 * u * u * t;
      const d = 3 * u * t * t;
      const e = t * t * t;
      const w = out as unknown as { x: number; y: number; z?: number };
      w.x = a * c[o] + b * c[o + 3] + d * c[o + 6] + e * c[o + 9];
      w.y = a * c[o + 1] + b * c[o + 4] + d * c[o + 7] + e * c[o + 10];
      if (this.dimension === 3) w.z = a * c[o + 2] + b * c[o + 5] + d * c[o + 8] + e * c[o + 11];
      return out as unknown as P;
    }
    evalFlat(f.ctrl, f.off[si], f.deg[si], t, p3);
    return this.#output(out, p3[0], p3[1], p3[2]);
  }

  tangentAt(s: number, out?: Mutable<P>): P {
    this.#locate(this.#wrap(s, 'arcLength(…).tangentAt'));
    const f = this.#f;
    const si = this.#locSeg;
    const n = f.deg[si];
    evalFlat(f.hod, f.hoff[si], Math.max(n - 1, 0), this.#locT, p3);
    const v = Math.sqrt(p3[0] * p3[0] + p3[1] * p3[1] + p3[2] * p3[2]);
    const ss = this.#ss + si;
    if (v > 0 && v * 1e12 > this.#tab[ss + 1] - this.#tab[ss]) {
      return this.#output(out, p3[0] / v, p3[1] / v, p3[2] / v);
    }
    unitTangentFlat(f.ctrl.slice(f.off[si], f.off[si] + 3 * (n + 1)), n, this.#locT, p3);
    return this.#output(out, p3[0], p3[1], p3[2]);
  }
}
