/**
 * Arc length of a Bézier curve of any degree to a stated accuracy.
 */
import { typeError } from '../internal/assert';
import { type GaussRule, GL8 } from '../internal/quadrature';
import { type Flat, toFlat } from './flat';
import { binomial, zeros } from './kernel';
import { speedAt, speedBreaks } from './speed';
import type { AccuracyOptions, Curve, Point } from './types';
import { curveDimension, makePoint, readAccuracy } from './validate';

/** Default relative accuracy of {@link bezierLength}. */
export const DEFAULT_LENGTH_ACCURACY = 1e-9;

/** A stationary speed below this fraction of the mean speed is cut at (cusps, near-cusps). */
const NEAR_ZERO = 0.05;
const NO_BREAKS: readonly number[] = [0, 1];
/** Below this |halves − whole| (relative) another split only adds rounding: accept. */
const ROUNDING = 4e-16;
/**
 * Curves whose largest coordinate lies outside [2⁻⁴⁰⁰, 2⁴⁰⁰] are measured on a copy scaled by a
 * power of two (exact), so that squared speeds never underflow into subnormals or overflow.
 */
const TINY = 2 ** -400;
const HUGE = 2 ** 400;

/** ∫ₐᵇ |B′| of the flat curve's segment 0 with a Gauss–Legendre rule. */
function integral(f: Flat, a: number, b: number, rule: GaussRule): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const ho = f.hoff[0];
  const deg = Math.max(f.deg[0] - 1, 0);
  const { x, w } = rule;
  let s = 0;
  for (let k = 0; k < x.length; k++) s += w[k] * speedAt(f.hod, ho, deg, m + h * x[k]);
  return s * h;
}

function adapt(f: Flat, a: number, b: number, whole: number, tol: number, depth: number): number {
  const m = 0.5 * (a + b);
  const left = integral(f, a, m, GL8);
  const right = integral(f, m, b, GL8);
  const halves = left + right;
  const diff = Math.abs(halves - whole);
  if (!(diff > tol) || diff <= ROUNDING * halves || depth >= 40) return halves;
  return adapt(f, a, m, left, 0.5 * tol, depth + 1) + adapt(f, m, b, right, 0.5 * tol, depth + 1);
}

/** ∫ |B′| over [a, b] (either order) by adaptive GL8 to `rate` × (b − a) absolute. */
function piece(f: Flat, a: number, b: number, rate: number, whole?: number): number {
  const lo = Math.min(a, b);
  const hi = Math.max(a, b);
  return adapt(f, lo, hi, whole ?? integral(f, lo, hi, GL8), rate * (hi - lo), 0);
}

/**
 * Cuts for one piece [a, b] so that no GL8 cell is wider than its distance to a near-real root of
 * |B′(t)|², the integrand's singularities. Why: where the speed dips near zero without vanishing (a
 * near-cusp, a nearly collapsed handle, a handle nearly collapsed twice) it bends over a width ρ,
 * the root's distance from the real line, and cells much wider than ρ see only the flanks, so whole
 * and halves agree while both miss the bend. For each root z, with c its real part clamped to
 * [a, b] and ρ = |z − c|, the cuts are c and c ± ρ·2ᵏ; a union of such meshes keeps the property
 * for every root. A root is skipped when its whole bend (at most M₂·ρ²·(1 + ln(1 + width/ρ)),
 * M₂ ≥ |B″| from the second hodograph's hull) is far below the piece's tolerance.
 */
function featureCuts(
  a: number,
  b: number,
  roots: readonly number[],
  m2: number,
  rate: number,
): number[] {
  const w = b - a;
  const cuts = [a, b];
  for (let j = 0; j < roots.length; j += 2) {
    const x = roots[j];
    const c = Math.min(b, Math.max(a, x));
    const rho = Math.hypot(x - c, roots[j + 1]);
    if (
      !(rho > 0 && rho < 0.5 * w) ||
      m2 * rho * rho * (1 + Math.log1p(w / rho)) <= 0.01 * rate * w
    ) {
      continue;
    }
    if (c > a && c < b) cuts.push(c);
    for (let d = rho, k = 0; d < w && k < 64; d *= 2, k++) {
      if (c + d < b) cuts.push(c + d);
      if (c - d > a) cuts.push(c - d);
    }
  }
  return cuts.sort((p, q) => p - q);
}

/** Power-basis coefficients (ascending) of |B′(t)|² for segment 0 of a flat curve. */
function speedSquared(f: Flat): number[] {
  const m = Math.max(f.deg[0] - 1, 0);
  const o = f.hoff[0];
  const out = zeros(2 * m + 1);
  const a = zeros(m + 1);
  for (let k = 0; k < 3; k++) {
    // Bernstein → power: aⱼ = C(m, j)·Σᵢ (−1)^(j−i)·C(j, i)·bᵢ.
    for (let j = 0; j <= m; j++) {
      let s = 0;
      for (let i = 0; i <= j; i++) {
        s += ((j - i) % 2 ? -1 : 1) * binomial(j, i) * f.hod[o + 3 * i + k];
      }
      a[j] = binomial(m, j) * s;
    }
    for (let i = 0; i <= m; i++) for (let j = 0; j <= m; j++) out[i + j] += a[i] * a[j];
  }
  return out;
}

/**
 * Complex roots of a real polynomial (ascending coefficients) by Durand–Kerner iteration, as
 * [re₀, im₀, re₁, im₁, …]. Near-double roots come out to about √ε of their spacing: ample here.
 */
function complexRoots(c: readonly number[]): number[] {
  let n = c.length - 1;
  let big = 0;
  for (const v of c) big = Math.max(big, Math.abs(v));
  while (n > 0 && !(Math.abs(c[n]) > 1e-14 * big)) n--;
  if (n < 1) return [];
  const lead = c[n];
  let radius = 0;
  for (let k = 0; k < n; k++) radius = Math.max(radius, Math.abs(c[k] / lead) ** (1 / (n - k)));
  const z = zeros(2 * n);
  for (let k = 0; k < n; k++) {
    const angle = (2 * Math.PI * k) / n + 0.4;
    z[2 * k] = 2 * radius * Math.cos(angle);
    z[2 * k + 1] = 2 * radius * Math.sin(angle);
  }
  for (let it = 0; it < 200; it++) {
    let moved = 0;
    for (let k = 0; k < n; k++) {
      const x = z[2 * k];
      const y = z[2 * k + 1];
      // p(z)/lead by Horner, over the product of (z − zⱼ) for the other roots.
      let pr = 1;
      let pi = 0;
      for (let j = n - 1; j >= 0; j--) {
        const r = pr * x - pi * y + c[j] / lead;
        pi = pr * y + pi * x;
        pr = r;
      }
      let qr = 1;
      let qi = 0;
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const dx = x - z[2 * j];
        const dy = y - z[2 * j + 1];
        const r = qr * dx - qi * dy;
        qi = qr * dy + qi * dx;
        qr = r;
      }
      const den = qr * qr + qi * qi;
      if (!(den > 0)) continue;
      const sr = (pr * qr + pi * qi) / den;
      const si = (pi * qr - pr * qi) / den;
      z[2 * k] = x - sr;
      z[2 * k + 1] = y - si;
      moved = Math.max(moved, Math.hypot(sr, si) / (1 + Math.hypot(x, y)));
    }
    if (!(moved > 1e-15)) break;
  }
  return z;
}

/** Length of a validated flat curve (segment 0), error ≤ accuracy × length (relative). */
function flatLength(f: Flat, accuracy: number): number {
  const ho = f.hoff[0];
  const m = Math.max(f.deg[0] - 1, 0);
  const mean = integral(f, 0, 1, GL8);
  if (!(mean > 0)) return 0;
  const all = speedBoundedBelow(f, NEAR_ZERO * mean) ? NO_BREAKS : speedBreaks(f, 0);
  // Only speed minima near zero put a kink (or a sharp bend) into |B′|: cut there; elsewhere the
  // integrand is smooth and one adaptive piece is cheaper.
  const breaks = [0];
  for (let k = 1; k + 1 < all.length; k++) {
    if (speedAt(f.hod, ho, m, all[k]) <= NEAR_ZERO * mean) breaks.push(all[k]);
  }
  breaks.push(1);
  // The estimate |halves − whole| bounds the error of `whole`; `halves` is far more accurate.
  const rate = 0.5 * accuracy * mean;
  if (all === NO_BREAKS) return piece(f, 0, 1, rate, mean);
  const roots = complexRoots(speedSquared(f));
  // M₂ ≥ |B″| on [0, 1]: the largest second-hodograph control point.
  let m2 = 0;
  for (let j = 0; j < f.hod2.length; j += 3) {
    m2 = Math.max(m2, Math.hypot(f.hod2[j], f.hod2[j + 1], f.hod2[j + 2]));
  }
  let total = 0;
  for (let k = 0; k + 1 < breaks.length; k++) {
    const cuts = featureCuts(breaks[k], breaks[k + 1], roots, m2, rate);
    for (let j = 0; j + 1 < cuts.length; j++) total += piece(f, cuts[j], cuts[j + 1], rate);
  }
  return total;
}

/**
 * Cheap proof that |B′| ≥ bound on [0, 1]: B′(t) is a convex combination of the hodograph's
 * control points Qⱼ, so if every Qⱼ·e ≥ bound for the unit vector e along ΣQⱼ, then so is
 * B′(t)·e ≤ |B′(t)|. (When it fails, the stationary points are located exactly.)
 */
function speedBoundedBelow(f: Flat, bound: number): boolean {
  const h = f.hod;
  const o = f.hoff[0];
  const n = Math.max(f.deg[0], 1);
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
 * |B′| ≤ 5 % of its mean: every cusp, where |B′| has a kink, and near-cusp), then each piece is
 * integrated by adaptive 8-point Gauss–Legendre, halving until two halves agree with the whole to
 * the piece's share of the tolerance. Where the speed dips near zero without vanishing (a near-cusp,
 * a nearly collapsed handle), the piece is first cut geometrically towards the dip, down to the
 * dip's width, so that the halves test cannot be fooled by a bend narrower than the rule's nodes.
 * A cubic whose hodograph hull proves the speed ≥ 5 % of its mean everywhere (most cubics) takes an
 * allocation-free path with the same quadrature and test. Curves of extreme magnitude are measured
 * on a copy scaled by a power of two, so the answer scales exactly with the curve.
 *
 * Accuracy: |error| ≤ `accuracy` × length, relative (default 1e-9, any finite value > 0; about
 * 1e-15 is the floor of double precision). A curve whose points coincide has length 0. Throws
 * TypeError/RangeError for a bad curve or accuracy.
 */
export function bezierLength<P extends Point>(curve: Curve<P>, options?: AccuracyOptions): number {
  if (!Array.isArray(curve)) typeError('bezierLength', 'curve', 'an array of points', curve);
  const accuracy = readAccuracy('bezierLength', options, DEFAULT_LENGTH_ACCURACY);
  const dim = curveDimension('bezierLength', 'curve', curve, 1);
  if (curve.length === 4) {
    const length = cubicLength(curve, accuracy);
    if (length >= 0) return length;
  }
  let big = 0;
  for (const p of curve) big = Math.max(big, Math.abs(p.x), Math.abs(p.y), Math.abs(p.z ?? 0));
  if (big === 0 || (big >= TINY && big <= HUGE)) {
    return flatLength(toFlat('bezierLength', 'curve', curve), accuracy);
  }
  // Scale by 2^-k in two exact steps (one factor 2^±1074 would overflow).
  const k = Math.round(Math.log2(big));
  const f1 = 2 ** -Math.trunc(k / 2);
  const f2 = 2 ** (Math.trunc(k / 2) - k);
  const scaled = curve.map((p) =>
    makePoint<Point>(dim, p.x * f1 * f2, p.y * f1 * f2, (p.z ?? 0) * f1 * f2),
  );
  return flatLength(toFlat('bezierLength', 'curve', scaled), accuracy) / f1 / f2;
}

/**
 * Power-form hodograph of the cubic being measured, B′(t) = (A·t + B)·t + C per coordinate, as
 * [Ax, Bx, Cx, Ay, By, Cy, Az, Bz, Cz] (module scratch: no allocation, no closure per call).
 */
const H = /*#__PURE__*/ new Float64Array(9);
const GX = GL8.x;
const GW = GL8.w;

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

/** {@link adapt} for the cubic in H. */
function cubicAdapt(a: number, b: number, whole: number, tol: number, depth: number): number {
  const m = 0.5 * (a + b);
  const left = cubicGL8(a, m);
  const right = cubicGL8(m, b);
  const halves = left + right;
  const diff = Math.abs(halves - whole);
  if (!(diff > tol) || diff <= ROUNDING * halves || depth >= 40) return halves;
  return (
    cubicAdapt(a, m, left, 0.5 * tol, depth + 1) + cubicAdapt(m, b, right, 0.5 * tol, depth + 1)
  );
}

/**
 * The length of a validated cubic when the hodograph hull proves its speed ≥ 5 % of the mean
 * everywhere (no cusp, near-cusp or nearly collapsed handle, so one adaptive piece and the same
 * acceptance test as the general path), else −1: the general path then cuts at the speed minima,
 * grades towards near-zero dips and rescales extreme magnitudes. The integrand is evaluated in
 * power form: with the speed bounded below like that, its relative rounding error stays near 1e-15.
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
  // The hull test of speedBoundedBelow, on the three hodograph points, with the chord direction
  // e = ΣQⱼ; its length also screens out extreme magnitudes (left to the rescaling general path).
  const ex = q0x + q1x + q2x;
  const ey = q0y + q1y + q2y;
  const ez = q0z + q1z + q2z;
  const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
  if (!(len >= TINY && len <= HUGE)) return -1;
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
  const bound = NEAR_ZERO * mean * len;
  if (
    !(q0x * ex + q0y * ey + q0z * ez >= bound) ||
    !(q1x * ex + q1y * ey + q1z * ez >= bound) ||
    !(q2x * ex + q2y * ey + q2z * ez >= bound)
  ) {
    return -1;
  }
  return cubicAdapt(0, 1, mean, 0.5 * accuracy * mean, 0);
}
