/**
 * A reusable constant-speed (arc-length) parameterization of a curve or a path.
 */
import { rangeError } from '../internal/assert';
import { GL4 } from '../internal/quadrature';
import { unitTangentFlat } from './derivative';
import { type Flat, toFlat } from './flat';
import { evalFlat, zeros } from './kernel';
import { segmentIntegral } from './length';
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

const va3 = zeros(3);
const aa3 = zeros(3);

/** Speed and tangential acceleration (B′·B″) of segment i at t. */
function kinematics(f: Flat, i: number, t: number): [number, number] {
  const n = f.deg[i];
  evalFlat(f.hod, f.hoff[i], Math.max(n - 1, 0), t, va3);
  evalFlat(f.hod2, f.h2off[i], Math.max(n - 2, 0), t, aa3);
  const v = Math.sqrt(va3[0] * va3[0] + va3[1] * va3[1] + va3[2] * va3[2]);
  return [v, va3[0] * aa3[0] + va3[1] * aa3[1] + va3[2] * aa3[2]];
}

/**
 * Coefficients c1..c5 of the quintic Hermite τ(u) = Σ cₖuᵏ that inverts s(t) on one interval in
 * normalized units (u = (s − s₀)/ds, τ = (t − t₀)/dt): τ(0) = 0, τ(1) = 1, and its first and
 * second derivatives match t′(s) = 1/v and t″(s) = −(B′·B″)/v⁴ at both ends.
 */
function hermite(
  ds: number,
  dt: number,
  va: number,
  aa: number,
  vb: number,
  ab: number,
  out: number[],
) {
  const m0 = ds / (dt * va);
  const m1 = ds / (dt * vb);
  const a0 = (-(ds * ds) * aa) / (dt * va * va * va * va);
  const a1 = (-(ds * ds) * ab) / (dt * vb * vb * vb * vb);
  const A = 1 - m0 - 0.5 * a0;
  const B = m1 - m0 - a0;
  const C = a1 - a0;
  out[0] = m0;
  out[1] = 0.5 * a0;
  out[2] = 10 * A - 4 * B + 0.5 * C;
  out[3] = -15 * A + 7 * B - C;
  out[4] = 6 * A - 3 * B + 0.5 * C;
}

function horner(c: ArrayLike<number>, k: number, u: number): number {
  return u * (c[k] + u * (c[k + 1] + u * (c[k + 2] + u * (c[k + 3] + u * c[k + 4]))));
}

const h5 = [0, 0, 0, 0, 0];

function push(
  b: Builder,
  seg: number,
  s0: number,
  ds: number,
  t0: number,
  dt: number,
  flag: number,
  c: number[],
) {
  b.starts.push(s0);
  b.inv.push(1 / ds);
  b.t0.push(t0);
  b.dt.push(dt);
  b.seg.push(seg);
  b.flag.push(flag);
  for (let k = 0; k < 5; k++) b.coef.push(flag === 0 ? c[k] : k === 0 ? 1 : 0);
}

function refine(
  f: Flat,
  i: number,
  ta: number,
  tb: number,
  W: number,
  relTol: number,
  invTol: number,
  s0: number,
  b: Builder,
  depth: number,
): number {
  if (!(W > 0)) return 0;
  const dt = tb - ta;
  const [va, aa] = kinematics(f, i, ta);
  const [vb, ab] = kinematics(f, i, tb);
  const zeroA = va * dt <= ZERO_SPEED * W;
  const zeroB = vb * dt <= ZERO_SPEED * W;
  let split = 0.5 * (ta + tb);
  let hermiteOk = false;
  if (!zeroA && !zeroB) {
    hermite(W, dt, va, aa, vb, ab, h5);
    const tg = ta + dt * horner(h5, 0, 0.5);
    if (tg > ta && tg < tb) {
      split = tg;
      hermiteOk = true;
    }
  }
  const A = segmentIntegral(f, i, ta, split, GL4);
  const B = segmentIntegral(f, i, split, tb, GL4);
  const ds = A + B;
  const lengthOk = Math.abs(ds - W) <= relTol * W;
  const inverseOk = hermiteOk && Math.abs(A - B) <= 2 * invTol;
  if ((lengthOk && (inverseOk || zeroA || zeroB)) || depth >= MAX_DEPTH) {
    let flag = 0;
    if (!inverseOk) flag = zeroA && !zeroB ? 1 : zeroB && !zeroA ? 2 : 3;
    if (flag === 0) hermite(ds, dt, va, aa, vb, ab, h5);
    push(b, i, s0, ds, ta, dt, flag, h5);
    return ds;
  }
  const tm = 0.5 * (ta + tb);
  const L = segmentIntegral(f, i, ta, tm, GL4);
  const R = segmentIntegral(f, i, tm, tb, GL4);
  const left = refine(f, i, ta, tm, L, relTol, invTol, s0, b, depth + 1);
  return left + refine(f, i, tm, tb, R, relTol, invTol, s0 + left, b, depth + 1);
}

/**
 * Builds, once, a constant-speed parameterization of a Bézier curve (any degree) or a path.
 *
 * Method: each segment is cut where its speed is stationary (cusps and collapsed handles land on
 * interval boundaries, as do segment joins), and each piece is halved adaptively until, on every
 * interval, (1) 4-point Gauss–Legendre over the whole and over two halves agree to
 * `accuracy`/2 relative, and (2) a quintic Hermite inverse t(s), built from the speed and the
 * tangential acceleration at the interval's ends, maps the interval's middle distance to within
 * `accuracy`/4 × (segment length) of it. `pointAt` then costs a bucket lookup, a degree-5 Horner
 * step and one evaluation, with no root finding. Intervals next to a zero speed (where the inverse
 * has an infinite slope) are marked, and `tAt` there runs Newton's method on s(t) kept inside the
 * interval's bracket, with a bisection fallback.
 *
 * Accuracy: along-path error |s(tAt(s)) − s| ≤ `accuracy` × length, relative (default 1e-8).
 * Cost: a few hundred ns to 2 µs per cubic segment to build.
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
    const cuts: number[] = [];
    for (let k = 0; k + 1 < breaks.length; k++) {
      const a = breaks[k];
      const e = breaks[k + 1];
      const pieces = Math.max(1, Math.round(4 * (e - a)));
      for (let j = 0; j < pieces; j++) cuts.push(a + ((e - a) * j) / pieces);
    }
    cuts.push(1);
    const wholes: number[] = [];
    let rough = 0;
    for (let k = 0; k + 1 < cuts.length; k++) {
      const w = segmentIntegral(f, i, cuts[k], cuts[k + 1], GL4);
      wholes.push(w);
      rough += w;
    }
    const invTol = 0.25 * accuracy * rough;
    for (let k = 0; k + 1 < cuts.length; k++) {
      total += refine(f, i, cuts[k], cuts[k + 1], wholes[k], 0.5 * accuracy, invTol, total, b, 0);
    }
  }
  segS[f.count] = total;
  segFirst[f.count] = b.starts.length;
  return makeTable<P>(f, b, total, segS, segFirst, accuracy);
}

function makeTable<P extends Point>(
  f: Flat,
  b: Builder,
  L: number,
  segS: number[],
  segFirst: number[],
  accuracy: number,
): ArcLength<P> {
  const N = b.starts.length;
  const starts = Array.from(b.starts);
  const inv = Array.from(b.inv);
  const T0 = Array.from(b.t0);
  const DT = Array.from(b.dt);
  const coef = Array.from(b.coef);
  const seg = Array.from(b.seg);
  const flag = Array.from(b.flag);
  const { dim, count, closed, ctrl, off, deg, hod, hoff } = f;
  // Bucket k holds the interval containing s = k·L/G: a lookup is one division and a short walk.
  const G = Math.max(N, 1);
  const bucket = zeros(G);
  for (let k = 0, i = 0; k < G; k++) {
    const s = (k * L) / G;
    while (i + 1 < N && starts[i + 1] <= s) i++;
    bucket[k] = i;
  }
  const scaleG = L > 0 ? G / L : 0;
  const newtonTol = 0.25 * accuracy * L;
  const p3 = zeros(3);
  const lastSeg = count - 1;

  function wrap(s: number, fn: string): number {
    if (!(s - s === 0)) rangeError(fn, 's', 'a finite number', s);
    if (s > 0 && s < L) return s;
    if (!closed || !(L > 0)) return s <= 0 ? 0 : L;
    const r = s % L;
    return r < 0 ? r + L : r === 0 && s > 0 ? L : r;
  }

  function find(s: number): number {
    let k = Math.floor(s * scaleG);
    if (k >= G) k = G - 1;
    let i = bucket[k];
    while (i + 1 < N && starts[i + 1] <= s) i++;
    return i;
  }

  /** Local parameter of interval i at distance s (Newton in the bracket on marked intervals). */
  function localT(i: number, s: number): number {
    let u = (s - starts[i]) * inv[i];
    if (u < 0) u = 0;
    else if (u > 1) u = 1;
    const t0 = T0[i];
    const dt = DT[i];
    const fl = flag[i];
    if (fl === 0) {
      const k = 5 * i;
      const tau =
        u * (coef[k] + u * (coef[k + 1] + u * (coef[k + 2] + u * (coef[k + 3] + u * coef[k + 4]))));
      return tau <= 0 ? t0 : tau >= 1 ? t0 + dt : t0 + dt * tau;
    }
    // s grows like (t − t_cusp)² next to a zero speed: start from that shape.
    const guess = fl === 1 ? Math.sqrt(u) : fl === 2 ? 1 - Math.sqrt(1 - u) : u;
    return newton(seg[i], t0, dt, starts[i], s, t0 + dt * guess);
  }

  function newton(
    si: number,
    t0: number,
    dt: number,
    s0: number,
    s: number,
    guess: number,
  ): number {
    let lo = t0;
    let hi = t0 + dt;
    let t = guess;
    const m = Math.max(deg[si] - 1, 0);
    const ho = hoff[si];
    for (let it = 0; it < 60; it++) {
      const e = s0 + segmentIntegral(f, si, t0, t, GL4) - s;
      if (e <= newtonTol && e >= -newtonTol) return t;
      if (e > 0) hi = t;
      else lo = t;
      const v = speedAt(hod, ho, m, t);
      let next = v > 0 ? t - e / v : lo - 1;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      t = next;
      if (hi - lo <= 1e-15 * Math.max(1, Math.abs(t))) return t;
    }
    return t;
  }

  function evalAt(si: number, t: number, out: number[]) {
    evalFlat(ctrl, off[si], deg[si], t, out);
  }

  /** Segment and local t of distance s (already wrapped), into locSeg/locT. */
  let locSeg = 0;
  let locT = 0;
  function locate(s: number) {
    if (s <= 0 || N === 0) {
      locSeg = 0;
      locT = 0;
      return;
    }
    if (s >= L) {
      locSeg = lastSeg;
      locT = 1;
      return;
    }
    const i = find(s);
    locSeg = seg[i];
    locT = localT(i, s);
  }

  function output(out: Mutable<P> | undefined, x: number, y: number, z: number): P {
    if (out === undefined) return makePoint<P>(dim, x, y, z);
    return writePoint(out as unknown as P, dim, x, y, z);
  }

  return {
    length: L,
    segments: count,
    closed,
    dimension: dim,
    intervals: N,
    tAt(s: number): number {
      locate(wrap(s, 'arcLength(…).tAt'));
      return locSeg + locT;
    },
    sAt(t: number): number {
      if (!(t - t === 0)) rangeError('arcLength(…).sAt', 't', 'a finite number', t);
      if (t < 0 || t > count) rangeError('arcLength(…).sAt', 't', `a number in [0, ${count}]`, t);
      const si = t >= count ? lastSeg : Math.floor(t);
      const lt = t - si;
      if (lt >= 1) return segS[si + 1];
      let lo = segFirst[si];
      let hi = segFirst[si + 1] - 1;
      if (hi < lo) return segS[si];
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (T0[mid] <= lt) lo = mid;
        else hi = mid - 1;
      }
      return starts[lo] + segmentIntegral(f, si, T0[lo], Math.max(lt, T0[lo]), GL4);
    },
    pointAt(s: number, out?: Mutable<P>): P {
      locate(wrap(s, 'arcLength(…).pointAt'));
      evalAt(locSeg, locT, p3);
      return output(out, p3[0], p3[1], p3[2]);
    },
    tangentAt(s: number, out?: Mutable<P>): P {
      locate(wrap(s, 'arcLength(…).tangentAt'));
      const si = locSeg;
      const n = deg[si];
      evalFlat(hod, hoff[si], Math.max(n - 1, 0), locT, p3);
      const v = Math.sqrt(p3[0] * p3[0] + p3[1] * p3[1] + p3[2] * p3[2]);
      if (v > 0 && v * 1e12 > segS[si + 1] - segS[si]) {
        return output(out, p3[0] / v, p3[1] / v, p3[2] / v);
      }
      unitTangentFlat(ctrl.slice(off[si], off[si] + 3 * (n + 1)), n, locT, p3);
      return output(out, p3[0], p3[1], p3[2]);
    },
  };
}
