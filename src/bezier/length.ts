/**
 * Arc length of a Bézier curve of any degree to a stated accuracy.
 */
import { typeError } from '../internal/assert';
import { type GaussRule, GL8 } from '../internal/quadrature';
import { type Flat, toFlat } from './flat';
import { speedAt, speedBreaks } from './speed';
import type { AccuracyOptions, Curve, Point } from './types';
import { curveDimension, readAccuracy } from './validate';

/** Default relative accuracy of {@link bezierLength}. */
export const DEFAULT_LENGTH_ACCURACY = 1e-9;

/** ∫ₐᵇ |B′| over segment i of a flat path with a Gauss–Legendre rule. */
export function segmentIntegral(f: Flat, i: number, a: number, b: number, rule: GaussRule): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const ho = f.hoff[i];
  const deg = Math.max(f.deg[i] - 1, 0);
  const { x, w } = rule;
  let s = 0;
  for (let k = 0; k < x.length; k++) s += w[k] * speedAt(f.hod, ho, deg, m + h * x[k]);
  return s * h;
}

function adapt(
  f: Flat,
  i: number,
  a: number,
  b: number,
  whole: number,
  tol: number,
  depth: number,
): number {
  const m = 0.5 * (a + b);
  const left = segmentIntegral(f, i, a, m, GL8);
  const right = segmentIntegral(f, i, m, b, GL8);
  const halves = left + right;
  if (Math.abs(halves - whole) <= tol || depth >= 40) return halves;
  return (
    adapt(f, i, a, m, left, 0.5 * tol, depth + 1) + adapt(f, i, m, b, right, 0.5 * tol, depth + 1)
  );
}

/** Length of segment i of a flat path, error ≤ accuracy × length (relative). */
export function segmentLength(f: Flat, i: number, accuracy: number): number {
  const ho = f.hoff[i];
  const m = Math.max(f.deg[i] - 1, 0);
  const mean = segmentIntegral(f, i, 0, 1, GL8);
  if (!(mean > 0)) return 0;
  const all = speedBoundedBelow(f, i, NEAR_ZERO * mean) ? NO_BREAKS : speedBreaks(f, i);
  // Only speed minima near zero put a kink (or a sharp bend) into |B′|: cut there; elsewhere the
  // integrand is smooth and one adaptive piece is cheaper.
  const breaks = [0];
  for (let k = 1; k + 1 < all.length; k++) {
    if (speedAt(f.hod, ho, m, all[k]) <= NEAR_ZERO * mean) breaks.push(all[k]);
  }
  breaks.push(1);
  let total = 0;
  for (let k = 0; k + 1 < breaks.length; k++) {
    const a = breaks[k];
    const b = breaks[k + 1];
    const whole = breaks.length === 2 ? mean : segmentIntegral(f, i, a, b, GL8);
    // The estimate |halves − whole| bounds the error of `whole`; `halves` is far more accurate.
    total += adapt(f, i, a, b, whole, 0.5 * accuracy * mean * (b - a), 0);
  }
  return total;
}

/** A stationary speed below this fraction of the mean speed is cut at (cusps, near-cusps). */
const NEAR_ZERO = 0.05;
const NO_BREAKS: readonly number[] = [0, 1];

/**
 * Cheap proof that |B′| ≥ bound on [0, 1]: B′(t) is a convex combination of the hodograph's
 * control points Qⱼ, so if every Qⱼ·e ≥ bound for the unit vector e along ΣQⱼ, then so is
 * B′(t)·e ≤ |B′(t)|. (When it fails, the stationary points are located exactly.)
 */
function speedBoundedBelow(f: Flat, i: number, bound: number): boolean {
  const h = f.hod;
  const o = f.hoff[i];
  const n = Math.max(f.deg[i], 1);
  let ex = 0;
  let ey = 0;
  let ez = 0;
  for (let j = 0; j < n; j++) {
    ex += h[o + 3 * j];
    ey += h[o + 3 * j + 1];
    ez += h[o + 3 * j + 2];
  }
  const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
  if (!(len > 0)) return false;
  for (let j = 0; j < n; j++) {
    const d = (h[o + 3 * j] * ex + h[o + 3 * j + 1] * ey + h[o + 3 * j + 2] * ez) / len;
    if (!(d >= bound)) return false;
  }
  return true;
}

/**
 * The arc length ∫₀¹ |B′(t)| dt of a Bézier curve of any degree.
 *
 * Method: the parameter range is cut where the speed has a minimum near zero (roots of B′·B″ with
 * |B′| ≤ 5 % of its mean: every cusp, where |B′| has a kink, and near-cusp), then each piece is integrated by
 * adaptive 8-point Gauss–Legendre, halving until two halves agree with the whole to the piece's
 * share of the tolerance. Accuracy: |error| ≤ `accuracy` × length, relative (default 1e-9, any
 * finite value > 0; 1e-15 is about the floor of double precision). A curve whose points coincide
 * has length 0. Throws TypeError/RangeError for a bad curve or accuracy. A cubic whose hodograph
 * hull proves the speed ≥ 5 % of its mean (most cubics) takes an allocation-free path with the
 * same quadrature and acceptance test.
 */
export function bezierLength<P extends Point>(curve: Curve<P>, options?: AccuracyOptions): number {
  if (!Array.isArray(curve)) typeError('bezierLength', 'curve', 'an array of points', curve);
  const accuracy = readAccuracy('bezierLength', options, DEFAULT_LENGTH_ACCURACY);
  if (curve.length === 4) {
    curveDimension('bezierLength', 'curve', curve, 1);
    const length = cubicLength(curve, accuracy);
    if (length >= 0) return length;
  }
  const f = toFlat('bezierLength', 'curve', curve);
  return segmentLength(f, 0, accuracy);
}

/**
 * Power-form hodograph of the cubic being measured, B′(t) = (A·t + B)·t + C per coordinate, as
 * [Ax, Bx, Cx, Ay, By, Cy, Az, Bz, Cz] (module scratch: no allocation, no closure per call).
 */
const H = /*#__PURE__*/ new Float64Array(9);

/** ∫ₐᵇ |B′| of the cubic in H by 8-point Gauss–Legendre. */
function cubicGL8(a: number, b: number): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const ax = H[0];
  const bx = H[1];
  const cx = H[2];
  const ay = H[3];
  const by = H[4];
  const cy = H[5];
  const az = H[6];
  const bz = H[7];
  const cz = H[8];
  let s = 0;
  for (let k = 0; k < 8; k++) {
    const t = m + h * GX[k];
    const dx = (ax * t + bx) * t + cx;
    const dy = (ay * t + by) * t + cy;
    const dz = (az * t + bz) * t + cz;
    s += GW[k] * Math.sqrt(dx * dx + dy * dy + dz * dz);
  }
  return s * h;
}

const GX = GL8.x;
const GW = GL8.w;

/** {@link adapt} for the cubic in H. */
function cubicAdapt(a: number, b: number, whole: number, tol: number, depth: number): number {
  const m = 0.5 * (a + b);
  const left = cubicGL8(a, m);
  const right = cubicGL8(m, b);
  const halves = left + right;
  if (Math.abs(halves - whole) <= tol || depth >= 40) return halves;
  return (
    cubicAdapt(a, m, left, 0.5 * tol, depth + 1) + cubicAdapt(m, b, right, 0.5 * tol, depth + 1)
  );
}

/**
 * The length of a validated cubic when the hodograph hull proves its speed ≥ 5 % of the mean
 * (no cusp or near-cusp: one adaptive piece, the same acceptance test as {@link segmentLength}),
 * else −1 (the general path then cuts at the speed minima). The integrand is evaluated in power
 * form: with the speed bounded below like that, its relative rounding error stays near 1e-15.
 */
function cubicLength(curve: readonly Point[], accuracy: number): number {
  const p0 = curve[0];
  const p1 = curve[1];
  const p2 = curve[2];
  const p3 = curve[3];
  // Hodograph control points Qⱼ = 3(Pⱼ₊₁ − Pⱼ).
  const q0x = 3 * (p1.x - p0.x);
  const q1x = 3 * (p2.x - p1.x);
  const q2x = 3 * (p3.x - p2.x);
  const q0y = 3 * (p1.y - p0.y);
  const q1y = 3 * (p2.y - p1.y);
  const q2y = 3 * (p3.y - p2.y);
  const q0z = 3 * ((p1.z ?? 0) - (p0.z ?? 0));
  const q1z = 3 * ((p2.z ?? 0) - (p1.z ?? 0));
  const q2z = 3 * ((p3.z ?? 0) - (p2.z ?? 0));
  H[0] = q0x - 2 * q1x + q2x;
  H[1] = 2 * (q1x - q0x);
  H[2] = q0x;
  H[3] = q0y - 2 * q1y + q2y;
  H[4] = 2 * (q1y - q0y);
  H[5] = q0y;
  H[6] = q0z - 2 * q1z + q2z;
  H[7] = 2 * (q1z - q0z);
  H[8] = q0z;
  const mean = cubicGL8(0, 1);
  if (!(mean > 0)) return -1;
  // The hull test of speedBoundedBelow, on the three hodograph points.
  const ex = q0x + q1x + q2x;
  const ey = q0y + q1y + q2y;
  const ez = q0z + q1z + q2z;
  const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
  const bound = NEAR_ZERO * mean * len;
  if (
    !(len > 0) ||
    !(q0x * ex + q0y * ey + q0z * ez >= bound) ||
    !(q1x * ex + q1y * ey + q1z * ez >= bound) ||
    !(q2x * ex + q2y * ey + q2z * ez >= bound)
  ) {
    return -1;
  }
  return cubicAdapt(0, 1, mean, 0.5 * accuracy * mean, 0);
}
