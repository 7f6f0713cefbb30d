/**
 * Derivatives: the hodograph, unit tangent, normal and curvature.
 */
import { evalFlat, flatScale, hodograph, zeros } from './kernel';
import type { Curve, Point } from './types';
import { checkUnit, curveDimension, flatten, makePoint } from './validate';

/** Relative size below which a derivative counts as vanishing (scale-invariant). */
const VANISH = 1e-12;

/**
 * The hodograph of a degree-n Bézier curve: the degree n − 1 curve with control points
 * Qᵢ = n·(Pᵢ₊₁ − Pᵢ), so that B′(t) = Q(t). A single point (degree 0) has the zero curve
 * `[{x: 0, y: 0}]` as derivative. Throws TypeError/RangeError for a bad curve.
 */
export function bezierDerivative<P extends Point>(curve: Curve<P>): P[] {
  const dim = curveDimension('bezierDerivative', 'curve', curve, 1);
  const n = curve.length - 1;
  if (n === 0) return [makePoint<P>(dim, 0, 0, 0)];
  const out: P[] = [];
  for (let i = 0; i < n; i++) {
    const a = curve[i];
    const b = curve[i + 1];
    out.push(makePoint<P>(dim, n * (b.x - a.x), n * (b.y - a.y), n * ((b.z ?? 0) - (a.z ?? 0))));
  }
  return out;
}

/** Derivatives of orders 1..n of a flat curve, as flat hodographs (index k − 1 has degree n − k). */
function hodographs(c: number[], n: number): number[][] {
  const out: number[][] = [];
  let h = c;
  for (let k = 1; k <= n; k++) {
    h = hodograph(h, n - k + 1);
    out.push(h);
  }
  return out;
}

const v = /*#__PURE__*/ zeros(3);

/**
 * Writes the unit tangent at t of a flat curve into `out` and returns the order of the derivative
 * it came from (0 when the curve is a single point and the x axis was used).
 *
 * At a collapsed handle or a cusp B′(t) = 0; the tangent is then the direction of the first
 * non-vanishing derivative B⁽ᵏ⁾(t), which is the limit of B′/|B′| from the right, and at t = 1
 * from the left (multiplied by (−1)ᵏ⁻¹).
 */
export function unitTangentFlat(c: number[], n: number, t: number, out: number[]): number {
  const scale = flatScale(c, n);
  if (scale > 0) {
    let h = c;
    let size = scale;
    for (let k = 1; k <= n; k++) {
      h = hodograph(h, n - k + 1);
      size *= n - k + 1;
      evalFlat(h, 0, n - k, t, v);
      const m = Math.hypot(v[0], v[1], v[2]);
      if (m > VANISH * size) {
        const sign = t === 1 && k % 2 === 0 ? -1 : 1;
        out[0] = (sign * v[0]) / m;
        out[1] = (sign * v[1]) / m;
        out[2] = (sign * v[2]) / m;
        return k;
      }
    }
  }
  out[0] = 1;
  out[1] = 0;
  out[2] = 0;
  return 0;
}

const tan = /*#__PURE__*/ zeros(3);

/**
 * The unit tangent B′(t)/|B′(t)|, t ∈ [0, 1]. Never NaN: where B′ vanishes (a collapsed handle
 * P₀ = P₁, a cusp) it is the direction of the first non-vanishing derivative (the one-sided limit:
 * from the right, and from the left at t = 1); a curve whose points all coincide gets the x axis.
 * "Vanishing" is relative to the curve's size (|B⁽ᵏ⁾| ≤ 1e-12·n!/(n−k)!·scale).
 */
export function bezierTangent<P extends Point>(curve: Curve<P>, t: number): P {
  const dim = curveDimension('bezierTangent', 'curve', curve, 1);
  checkUnit('bezierTangent', 't', t);
  unitTangentFlat(flatten(curve), curve.length - 1, t, tan);
  return makePoint<P>(dim, tan[0], tan[1], tan[2]);
}

/**
 * The unit normal at t ∈ [0, 1].
 * - 2D: the left normal (−Tᵧ, Tₓ) of {@link bezierTangent}: it is defined everywhere and does not
 *   depend on the bending direction.
 * - 3D: the Frenet principal normal (the part of the next non-vanishing derivative perpendicular
 *   to the tangent, normalized), pointing to the centre of curvature. Where the curve is straight
 *   it is a deterministic perpendicular (the coordinate axis least aligned with the tangent,
 *   orthogonalized). Frenet normals flip at inflections: use {@link frames} to move along a curve.
 */
export function bezierNormal<P extends Point>(curve: Curve<P>, t: number): P {
  const dim = curveDimension('bezierNormal', 'curve', curve, 1);
  checkUnit('bezierNormal', 't', t);
  const c = flatten(curve);
  const n = curve.length - 1;
  const order = unitTangentFlat(c, n, t, tan);
  if (dim === 2) return makePoint<P>(2, -tan[1], tan[0], 0);
  const hs = hodographs(c, n);
  let size = flatScale(c, n);
  for (let k = 1; k <= n; k++) {
    size *= n - k + 1;
    if (k <= order) continue;
    evalFlat(hs[k - 1], 0, n - k, t, v);
    const d = v[0] * tan[0] + v[1] * tan[1] + v[2] * tan[2];
    const x = v[0] - d * tan[0];
    const y = v[1] - d * tan[1];
    const z = v[2] - d * tan[2];
    const m = Math.hypot(x, y, z);
    if (m > VANISH * size) return makePoint<P>(3, x / m, y / m, z / m);
  }
  perpendicular(tan, v);
  return makePoint<P>(3, v[0], v[1], v[2]);
}

/** Writes a unit vector perpendicular to the unit vector `t` (axis least aligned with t). */
export function perpendicular(t: number[], out: number[]): void {
  const ax = Math.abs(t[0]);
  const ay = Math.abs(t[1]);
  const az = Math.abs(t[2]);
  let ex = 0;
  let ey = 0;
  let ez = 0;
  if (ax <= ay && ax <= az) ex = 1;
  else if (ay <= az) ey = 1;
  else ez = 1;
  const d = ex * t[0] + ey * t[1] + ez * t[2];
  const x = ex - d * t[0];
  const y = ey - d * t[1];
  const z = ez - d * t[2];
  const m = Math.hypot(x, y, z);
  out[0] = x / m;
  out[1] = y / m;
  out[2] = z / m;
}

const d1 = /*#__PURE__*/ zeros(3);
const d2 = /*#__PURE__*/ zeros(3);

/**
 * Curvature κ(t), t ∈ [0, 1]: signed in 2D, κ = (x′y″ − y′x″)/|B′|³ (positive when the curve turns
 * left), and κ = |B′ × B″|/|B′|³ ≥ 0 in 3D. Units: 1/length. Where B′ vanishes (a cusp, a collapsed
 * handle) the curvature is unbounded: the result is ±Infinity (the sign of B″ × B‴ in 2D), or 0
 * when B″ and B‴ are parallel there (the curve is straight through that point). Never NaN.
 */
export function bezierCurvature<P extends Point>(curve: Curve<P>, t: number): number {
  const dim = curveDimension('bezierCurvature', 'curve', curve, 1);
  checkUnit('bezierCurvature', 't', t);
  const n = curve.length - 1;
  if (n < 2) return 0;
  const c = flatten(curve);
  const hs = hodographs(c, n);
  const scale = flatScale(c, n);
  evalFlat(hs[0], 0, n - 1, t, d1);
  evalFlat(hs[1], 0, n - 2, t, d2);
  const speed = Math.hypot(d1[0], d1[1], d1[2]);
  if (speed <= VANISH * n * scale) {
    if (n < 3) return 0;
    evalFlat(hs[1], 0, n - 2, t, d1);
    evalFlat(hs[2], 0, n - 3, t, d2);
    const big = n * (n - 1) * (n - 2) * scale * scale * VANISH;
    if (dim === 2) {
      const cr = d1[0] * d2[1] - d1[1] * d2[0];
      return Math.abs(cr) <= big ? 0 : cr > 0 ? Infinity : -Infinity;
    }
    const cx = d1[1] * d2[2] - d1[2] * d2[1];
    const cy = d1[2] * d2[0] - d1[0] * d2[2];
    const cz = d1[0] * d2[1] - d1[1] * d2[0];
    return Math.hypot(cx, cy, cz) <= big ? 0 : Infinity;
  }
  const s3 = speed * speed * speed;
  if (dim === 2) return (d1[0] * d2[1] - d1[1] * d2[0]) / s3;
  const cx = d1[1] * d2[2] - d1[2] * d2[1];
  const cy = d1[2] * d2[0] - d1[0] * d2[2];
  const cz = d1[0] * d2[1] - d1[1] * d2[0];
  return Math.hypot(cx, cy, cz) / s3;
}
