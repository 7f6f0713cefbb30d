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
 * Initial intervals per unit of segment parameter, before adaptive halving: up to INITIAL for a
 * segment whose hodograph turns or changes length a lot (see `initialDensity`), down to 2 for a
 * nearly straight, nearly uniform one. Starting near the final count saves the refinement levels
 * above it (each costs 8–16 speed evaluations, the speed derivatives and an inverse).
 */
const INITIAL = 6;

/**
 * How hard segment i is to invert, in [1/6, 1]: the spread of its hodograph control points,
 * (max|Qⱼ| − min|Qⱼ|)/max|Qⱼ| plus the angle between the first and the last over π/2, capped.
 */
function initialDensity(f: Flat, i: number): number {
  const n = f.deg[i];
  if (n < 2) return 1 / 6;
  const h = f.hod;
  const o = f.hoff[i];
  let lo = Number.POSITIVE_INFINITY;
  let hi = 0;
  for (let j = 0; j < n; j++) {
    const x = h[o + 3 * j];
    const y = h[o + 3 * j + 1];
    const z = h[o + 3 * j + 2];
    const v = Math.sqrt(x * x + y * y + z * z);
    lo = Math.min(lo, v);
    hi = Math.max(hi, v);
  }
  if (!(lo > 0)) return 1;
  const e = o + 3 * (n - 1);
  const dot = h[o] * h[e] + h[o + 1] * h[e + 1] + h[o + 2] * h[e + 2];
  const cos = Math.max(
    -1,
    Math.min(
      1,
      dot /
        Math.sqrt(
          (h[o] * h[o] + h[o + 1] * h[o + 1] + h[o + 2] * h[o + 2]) *
            (h[e] * h[e] + h[e + 1] * h[e + 1] + h[e + 2] * h[e + 2]),
        ),
    ),
  );
  const spread = (hi - lo) / hi + Math.acos(cos) / (0.5 * Math.PI);
  return Math.max(1 / 6, Math.min(1, spread));
}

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

interface Builder {
  starts: number[];
  inv: number[];
  t0: number[];
  dt: number[];
  coef: number[];
  seg: number[];
  flag: number[];
}

const b1 = /*#__PURE__*/ zeros(3);
const b2 = /*#__PURE__*/ zeros(3);
const b3 = /*#__PURE__*/ zeros(3);

/**
 * Speed v = |B′| and its t-derivatives v′ = B′·B″/v and v″ = (|B″|² + B′·B‴)/v − (B′·B″)²/v³ of
 * segment i at t, written to out[o], out[o + 1], out[o + 2].
 */
function kinematics(f: Flat, i: number, t: number, out: number[], o: number): void {
  const n = f.deg[i];
  if (n === 3) {
    // Cubic: B′ quadratic, B″ linear, B‴ constant, inline.
    const h = f.hod;
    const ho = f.hoff[i];
    const r = f.hod2;
    const ro = f.h2off[i];
    const q = f.hod3;
    const qo = f.h3off[i];
    const s = 1 - t;
    const a = s * s;
    const b = 2 * s * t;
    const c = t * t;
    for (let k = 0; k < 3; k++) {
      b1[k] = a * h[ho + k] + b * h[ho + 3 + k] + c * h[ho + 6 + k];
      b2[k] = s * r[ro + k] + t * r[ro + 3 + k];
      b3[k] = q[qo + k];
    }
  } else {
    evalFlat(f.hod, f.hoff[i], Math.max(n - 1, 0), t, b1);
    evalFlat(f.hod2, f.h2off[i], Math.max(n - 2, 0), t, b2);
    evalFlat(f.hod3, f.h3off[i], Math.max(n - 3, 0), t, b3);
  }
  const vv = b1[0] * b1[0] + b1[1] * b1[1] + b1[2] * b1[2];
  const v = Math.sqrt(vv);
  const d = b1[0] * b2[0] + b1[1] * b2[1] + b1[2] * b2[2];
  const aa = b2[0] * b2[0] + b2[1] * b2[1] + b2[2] * b2[2];
  const j = b1[0] * b3[0] + b1[1] * b3[1] + b1[2] * b3[2];
  out[o] = v;
  out[o + 1] = d / v;
  out[o + 2] = (aa + j) / v - (d * d) / (vv * v);
}

/** Number of stored inverse coefficients per interval (c1..c11; a septic leaves c8..c11 zero). */
const K = 11;

/**
 * Coefficients c1..c7 of the septic Hermite τ(u) = Σ cₖuᵏ that inverts s(t) on one interval in
 * normalized units (u = (s − s₀)/ds, τ = (t − t₀)/dt): τ(0) = 0, τ(1) = 1, and its first three
 * derivatives match those of the exact inverse at both ends,
 *   t′(s) = 1/v,  t″(s) = −v′/v³,  t‴(s) = (3v′² − v·v″)/v⁵   (v and its t-derivatives),
 * scaled by ds/dt, ds²/dt and ds³/dt. Its error is O(ds⁸) and peaks near u = ½.
 */
function septic(
  ds: number,
  dt: number,
  ka: number[],
  oa: number,
  kb: number[],
  ob: number,
  out: number[],
) {
  const va = ka[oa];
  const vb = kb[ob];
  const m0 = ds / (dt * va);
  const m1 = ds / (dt * vb);
  const a0 = (-(ds * ds) * ka[oa + 1]) / (dt * va * va * va);
  const a1 = (-(ds * ds) * kb[ob + 1]) / (dt * vb * vb * vb);
  const j0 =
    (ds * ds * ds * (3 * ka[oa + 1] * ka[oa + 1] - va * ka[oa + 2])) /
    (dt * (va * va * va * va * va));
  const j1 =
    (ds * ds * ds * (3 * kb[ob + 1] * kb[ob + 1] - vb * kb[ob + 2])) /
    (dt * (vb * vb * vb * vb * vb));
  const c1 = m0;
  const c2 = 0.5 * a0;
  const c3 = j0 / 6;
  const A = 1 - c1 - c2 - c3;
  const B = m1 - c1 - 2 * c2 - 3 * c3;
  const C = a1 - 2 * c2 - 6 * c3;
  const D = j1 - 6 * c3;
  out[0] = c1;
  out[1] = c2;
  out[2] = c3;
  out[3] = 35 * A - 15 * B + 2.5 * C - D / 6;
  out[4] = -84 * A + 39 * B - 7 * C + 0.5 * D;
  out[5] = 70 * A - 34 * B + 6.5 * C - 0.5 * D;
  out[6] = -20 * A + 10 * B - 2 * C + D / 6;
  for (let k = 7; k < K; k++) out[k] = 0;
}

/** Normalized inverse Taylor coefficients τ′, τ″/2, τ‴/6 at one node (see `septic`), into d[p …]. */
function taylor(ds: number, dt: number, kv: number[], o: number, d: number[], p: number): void {
  const v = kv[o];
  const v1 = kv[o + 1];
  d[p] = ds / (dt * v);
  d[p + 1] = (-0.5 * ds * ds * v1) / (dt * v * v * v);
  d[p + 2] = (ds * ds * ds * (3 * v1 * v1 - v * kv[o + 2])) / (6 * dt * (v * v * v * v * v));
}

const tay = /*#__PURE__*/ zeros(3);
const pt = /*#__PURE__*/ zeros(8);

/**
 * Coefficients c1..c11 of the degree-11 Hermite τ(u) through three nodes, u = 0, m, 1 with
 * τ = 0, tm, 1, matching the first three derivatives of the exact inverse at each:
 * τ = p + ω·q, where p is the two-node septic (`septic`, built with this ds), ω = u⁴(u − 1)⁴
 * vanishes to fourth order at both ends, and the cubic q makes the Taylor coefficients at m
 * match (q = (τ − p)/ω there, a triangular solve). Its error is O(ds¹²) and peaks near
 * u = ½ ∓ 1/(2√3).
 */
function undecic(
  ds: number,
  dt: number,
  m: number,
  tm: number,
  kin: number[],
  ka: number,
  km: number,
  kb: number,
  out: number[],
): void {
  septic(ds, dt, kin, ka, kin, kb, out);
  taylor(ds, dt, kin, km, tay, 0);
  // Taylor coefficients of p at m: repeated synthetic division of p = Σ out[k−1]·uᵏ.
  pt[0] = 0;
  for (let k = 0; k < 7; k++) pt[k + 1] = out[k];
  for (let k = 0; k < 4; k++) for (let j = 6; j >= k; j--) pt[j] += m * pt[j + 1];
  // Those of ω = g⁴ with g = u² − u: g(m) = G, g′(m) = G1, g″ = 2.
  const G = m * m - m;
  const G1 = 2 * m - 1;
  const G2 = G * G;
  const w0 = G2 * G2;
  const w1 = 4 * G2 * G * G1;
  const w2 = 6 * G2 * G1 * G1 + 4 * G2 * G;
  const w3 = 4 * G * G1 * G1 * G1 + 12 * G2 * G1;
  const e0 = tm - pt[0];
  const e1 = tay[0] - pt[1];
  const e2 = tay[1] - pt[2];
  const e3 = tay[2] - pt[3];
  const r = 1 / w0;
  const q0 = e0 * r;
  const q1 = (e1 - w1 * q0) * r;
  const q2 = (e2 - w1 * q1 - w2 * q0) * r;
  const q3 = (e3 - w1 * q2 - w2 * q1 - w3 * q0) * r;
  // q in powers of u, then times ω = u⁴ − 4u⁵ + 6u⁶ − 4u⁷ + u⁸, added to p (out[k] is u^(k+1)).
  const Q0 = q0 - m * (q1 - m * (q2 - m * q3));
  const Q1 = q1 - m * (2 * q2 - 3 * m * q3);
  const Q2 = q2 - 3 * m * q3;
  const Q3 = q3;
  out[3] += Q0;
  out[4] += Q1 - 4 * Q0;
  out[5] += Q2 - 4 * Q1 + 6 * Q0;
  out[6] += Q3 - 4 * Q2 + 6 * Q1 - 4 * Q0;
  out[7] = -4 * Q3 + 6 * Q2 - 4 * Q1 + Q0;
  out[8] = 6 * Q3 - 4 * Q2 + Q1;
  out[9] = -4 * Q3 + Q2;
  out[10] = Q3;
}

function horner(c: ArrayLike<number>, k: number, u: number): number {
  let p = c[k + K - 1];
  for (let j = K - 2; j >= 0; j--) p = c[k + j] + u * p;
  return u * p;
}

/** The two points where the three-node inverse's error peaks (u = ½ ∓ 1/(2√3)). */
const U1 = 0.5 - 0.5 / Math.sqrt(3);
const U3 = 0.5 + 0.5 / Math.sqrt(3);
/** Try the three-node inverse only when the septic misses by at most this many tolerances. */
const GATE = 1e4;
/**
 * The halves' sum A + B is O(h⁹) accurate, so its error is about |A + B − W|/255: the three-node
 * path accepts |A + B − W| up to LOOSE × the length tolerance (its own checks measure with A + B).
 */
const LOOSE = 64;

const hc = /*#__PURE__*/ zeros(K);
/** Scratch stack of end kinematics for `refine` (the build is synchronous, so one suffices). */
const kin = /*#__PURE__*/ zeros(3 * (MAX_DEPTH + 4));

function push(
  b: Builder,
  seg: number,
  s0: number,
  ds: number,
  t0: number,
  dt: number,
  flag: number,
) {
  b.starts.push(s0);
  b.inv.push(1 / ds);
  b.t0.push(t0);
  b.dt.push(dt);
  b.seg.push(seg);
  b.flag.push(flag);
  for (let k = 0; k < K; k++) b.coef.push(flag === 0 ? hc[k] : k === 0 ? 1 : 0);
}

interface Refiner {
  f: Flat;
  i: number;
  relTol: number;
  invTol: number;
  b: Builder;
  /** Stack of end kinematics, three numbers per entry; `top` is the next free slot. */
  kin: number[];
  top: number;
}

/**
 * Refines [ta, tb] (whose GL4 length is W and whose end kinematics are at kin[ka], kin[kb]) and
 * appends its accepted intervals; returns the accepted length.
 */
function refine(
  r: Refiner,
  ta: number,
  tb: number,
  W: number,
  ka: number,
  kb: number,
  s0: number,
  depth: number,
): number {
  if (!(W > 0)) return 0;
  const { f, i, kin } = r;
  const dt = tb - ta;
  const zeroA = kin[ka] * dt <= ZERO_SPEED * W;
  const zeroB = kin[kb] * dt <= ZERO_SPEED * W;
  let split = 0.5 * (ta + tb);
  let hermiteOk = false;
  if (!zeroA && !zeroB) {
    septic(W, dt, kin, ka, kin, kb, hc);
    const tg = ta + dt * horner(hc, 0, 0.5);
    // Split where the inverse puts the middle distance: the two halves then serve both as the
    // accuracy check and as the children's lengths.
    if (tg > ta + 0.125 * dt && tg < tb - 0.125 * dt) {
      split = tg;
      hermiteOk = true;
    }
  }
  const A = gl4(f, i, ta, split);
  const B = gl4(f, i, split, tb);
  const ds = A + B;
  const lengthOk = Math.abs(ds - W) <= r.relTol * W;
  const inverseOk = hermiteOk && Math.abs(A - B) <= 2 * r.invTol;
  if ((lengthOk && (inverseOk || zeroA || zeroB)) || depth >= MAX_DEPTH) {
    let flag = 0;
    if (!inverseOk) flag = zeroA && !zeroB ? 1 : zeroB && !zeroA ? 2 : 3;
    // The inverse was built with W for ds; |ds − W| ≤ accuracy/2 × W changes it by far less than
    // the tolerance, so it is kept (u is normalized by the accepted ds).
    push(r.b, i, s0, ds, ta, dt, flag);
    return ds;
  }
  const km = r.top;
  r.top += 3;
  kinematics(f, i, split, kin, km);
  if (
    hermiteOk &&
    Math.abs(ds - W) <= LOOSE * r.relTol * W &&
    Math.abs(A - B) <= GATE * 2 * r.invTol
  ) {
    // One level up from the septic's leaves: a degree-11 inverse through the middle pair
    // (A, split) too, checked where its error peaks.
    undecic(ds, dt, A / ds, (split - ta) / dt, kin, ka, km, kb, hc);
    const q1 = horner(hc, 0, U1);
    const q3 = horner(hc, 0, U3);
    if (q1 > 0 && q1 < q3 && q3 < 1) {
      const e1 = gl4(f, i, ta, ta + dt * q1) - U1 * ds;
      const e3 = gl4(f, i, ta + dt * q3, tb) - (1 - U3) * ds;
      if (Math.abs(e1) <= r.invTol && Math.abs(e3) <= r.invTol) {
        r.top = km;
        push(r.b, i, s0, ds, ta, dt, 0);
        return ds;
      }
    }
  }
  const left = refine(r, ta, split, A, ka, km, s0, depth + 1);
  const right = refine(r, split, tb, B, km, kb, s0 + left, depth + 1);
  r.top = km;
  return left + right;
}

// Gauss–Legendre 4-point nodes and weights on [−1, 1] (±x1, ±x2).
const X1 = GL4.x[2];
const X2 = GL4.x[3];
const W1 = GL4.w[2];
const W2 = GL4.w[3];

/** ∫ₐᵇ |B′| over segment i by 4-point Gauss–Legendre (the table's workhorse). */
function gl4(f: Flat, i: number, a: number, b: number): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const hod = f.hod;
  const o = f.hoff[i];
  const d = Math.max(f.deg[i] - 1, 0);
  if (d === 2) {
    // Cubic segment: the quadratic hodograph inline (Bernstein form, as in speedAt).
    const x0 = hod[o];
    const y0 = hod[o + 1];
    const z0 = hod[o + 2];
    const x1 = hod[o + 3];
    const y1 = hod[o + 4];
    const z1 = hod[o + 5];
    const x2 = hod[o + 6];
    const y2 = hod[o + 7];
    const z2 = hod[o + 8];
    let sum = 0;
    for (let k = 0; k < 4; k++) {
      const t = m + h * (k === 0 ? -X1 : k === 1 ? X1 : k === 2 ? -X2 : X2);
      const s = 1 - t;
      const p = s * s;
      const q = 2 * s * t;
      const r = t * t;
      const x = p * x0 + q * x1 + r * x2;
      const y = p * y0 + q * y1 + r * y2;
      const z = p * z0 + q * z1 + r * z2;
      sum += (k < 2 ? W1 : W2) * Math.sqrt(x * x + y * y + z * z);
    }
    return h * sum;
  }
  return (
    h *
    (W1 * (speedAt(hod, o, d, m - h * X1) + speedAt(hod, o, d, m + h * X1)) +
      W2 * (speedAt(hod, o, d, m - h * X2) + speedAt(hod, o, d, m + h * X2)))
  );
}

/**
 * Builds, once, a constant-speed parameterization of a Bézier curve (any degree) or a path.
 *
 * Method: each segment is cut where its speed is stationary (cusps and collapsed handles land on
 * interval boundaries, as do segment joins), and each piece is halved adaptively until, on every
 * interval, (1) 4-point Gauss–Legendre over the whole and over two halves agree to
 * `accuracy`/2 relative, and (2) a septic Hermite inverse t(s), built from the speed and its
 * first two t-derivatives at the interval's ends (see `septic`), maps the interval's middle
 * distance to within `accuracy`/2 × (segment length) of it (its error peaks there). An interval
 * whose septic misses but whose halves' length is good instead gets the degree-11 inverse through
 * the middle pair too (see `undecic`), checked the same way at its two error peaks; it passes at
 * about twice the septic's interval width, which halves the table. `pointAt` then costs a bucket
 * lookup, a degree-11 Horner step and one evaluation, with no root finding.
 * Intervals next to a zero speed (where the inverse has an infinite slope) are marked, and there
 * `tAt` runs Newton's method on s(t) kept inside the interval, with a bisection fallback.
 *
 * Accuracy: along-path error |s(tAt(s)) − s| ≤ `accuracy` × length, relative (default 1e-8;
 * measured 0.3–5e-9 × length on the test cubics, 1.4e-10 on a 50-point road).
 * Cost: 3–11 intervals per cubic segment at the default (a few µs to build, see bench/bezier.md);
 * `accuracy: 1e-6` builds fewer for tables rebuilt every frame.
 * Throws TypeError/RangeError for a bad curve, path or accuracy.
 */
export function arcLength<P extends Point>(
  input: Curve<P> | BezierPath<P>,
  options?: ArcLengthOptions,
): ArcLength<P> {
  const accuracy = readAccuracy('arcLength', options, DEFAULT_ARC_ACCURACY);
  const f = toFlat('arcLength', 'input', input);
  const b: Builder = { starts: [], inv: [], t0: [], dt: [], coef: [], seg: [], flag: [] };
  const segS = zeros(f.count + 1);
  const segFirst = zeros(f.count + 1);
  let total = 0;
  for (let i = 0; i < f.count; i++) {
    segS[i] = total;
    segFirst[i] = b.starts.length;
    const breaks = speedBreaks(f, i);
    const density = initialDensity(f, i);
    const cuts: number[] = [];
    for (let k = 0; k + 1 < breaks.length; k++) {
      const a = breaks[k];
      const e = breaks[k + 1];
      const pieces = Math.max(1, Math.round(density * INITIAL * (e - a)));
      for (let j = 0; j < pieces; j++) cuts.push(a + ((e - a) * j) / pieces);
    }
    cuts.push(1);
    const wholes: number[] = [];
    let rough = 0;
    for (let k = 0; k + 1 < cuts.length; k++) {
      const w = gl4(f, i, cuts[k], cuts[k + 1]);
      wholes.push(w);
      rough += w;
    }
    const r: Refiner = {
      f,
      i,
      relTol: 0.5 * accuracy,
      invTol: 0.5 * accuracy * rough,
      b,
      kin,
      top: 6,
    };
    kinematics(f, i, cuts[0], kin, 0);
    for (let k = 0; k + 1 < cuts.length; k++) {
      // Slots 0 and 3 hold this cut's start and end; refinement pushes above them.
      kinematics(f, i, cuts[k + 1], kin, 3);
      total += refine(r, cuts[k], cuts[k + 1], wholes[k], 0, 3, total, 0);
      for (let j = 0; j < 3; j++) kin[j] = kin[3 + j];
    }
  }
  segS[f.count] = total;
  segFirst[f.count] = b.starts.length;
  return new ArcTable<P>(f, b, total, segS, segFirst, accuracy);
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
  readonly #starts: number[];
  readonly #inv: number[];
  readonly #t0: number[];
  readonly #dt: number[];
  readonly #coef: number[];
  readonly #seg: number[];
  readonly #flag: number[];
  readonly #segS: number[];
  readonly #segFirst: number[];
  readonly #bucket: number[];
  readonly #scaleG: number;
  readonly #newtonTol: number;
  /** Result of the last `locate`: segment and local t. */
  #locSeg = 0;
  #locT = 0;

  constructor(
    f: Flat,
    b: Builder,
    L: number,
    segS: number[],
    segFirst: number[],
    accuracy: number,
  ) {
    const N = b.starts.length;
    this.length = L;
    this.segments = f.count;
    this.closed = f.closed;
    this.dimension = f.dim;
    this.intervals = N;
    this.#f = f;
    this.#starts = b.starts;
    this.#inv = b.inv;
    this.#t0 = b.t0;
    this.#dt = b.dt;
    this.#coef = b.coef;
    this.#seg = b.seg;
    this.#flag = b.flag;
    this.#segS = segS;
    this.#segFirst = segFirst;
    // Bucket k holds the interval containing s = k·L/G: a lookup is one multiply and a short walk.
    const G = Math.max(N, 1);
    const bucket = zeros(G);
    for (let k = 0, i = 0; k < G; k++) {
      const s = (k * L) / G;
      while (i + 1 < N && b.starts[i + 1] <= s) i++;
      bucket[k] = i;
    }
    this.#bucket = bucket;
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
    const starts = this.#starts;
    const G = this.#bucket.length;
    let k = Math.floor(s * this.#scaleG);
    if (k >= G) k = G - 1;
    let i = this.#bucket[k];
    while (i + 1 < N && starts[i + 1] <= s) i++;
    this.#locSeg = this.#seg[i];
    let u = (s - starts[i]) * this.#inv[i];
    if (u < 0) u = 0;
    else if (u > 1) u = 1;
    const t0 = this.#t0[i];
    const dt = this.#dt[i];
    const fl = this.#flag[i];
    if (fl === 0) {
      const tau = horner(this.#coef, K * i, u);
      this.#locT = tau <= 0 ? t0 : tau >= 1 ? t0 + dt : t0 + dt * tau;
      return;
    }
    // s grows like (t − t_cusp)² next to a zero speed: start from that shape.
    const guess = fl === 1 ? Math.sqrt(u) : fl === 2 ? 1 - Math.sqrt(1 - u) : u;
    this.#locT = this.#newton(this.#locSeg, t0, dt, starts[i], s, t0 + dt * guess);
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
      const e = s0 + gl4(f, si, t0, t) - s;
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
    if (lt >= 1) return this.#segS[si + 1];
    const T0 = this.#t0;
    let lo = this.#segFirst[si];
    let hi = this.#segFirst[si + 1] - 1;
    if (hi < lo) return this.#segS[si];
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (T0[mid] <= lt) lo = mid;
      else hi = mid - 1;
    }
    return this.#starts[lo] + gl4(this.#f, si, T0[lo], Math.max(lt, T0[lo]));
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
    if (v > 0 && v * 1e12 > this.#segS[si + 1] - this.#segS[si]) {
      return this.#output(out, p3[0] / v, p3[1] / v, p3[2] / v);
    }
    unitTangentFlat(f.ctrl.slice(f.off[si], f.off[si] + 3 * (n + 1)), n, this.#locT, p3);
    return this.#output(out, p3[0], p3[1], p3[2]);
  }
}
