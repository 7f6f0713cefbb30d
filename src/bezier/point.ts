/**
 * Evaluation: linear interpolation, the Bernstein basis and points on a Bézier curve.
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { binomial } from './kernel';
import type { Curve, Point } from './types';
import { checkUnit, curveDimension, makePoint, pointDimension } from './validate';

/**
 * Linear interpolation `a·(1 − t) + b·t`: exactly `a` at t = 0 and exactly `b` at t = 1.
 * Any finite t (extrapolates outside [0, 1]). Not validated (a hot helper).
 */
export function lerp(a: number, b: number, t: number): number {
  return a * (1 - t) + b * t;
}

/**
 * Interpolates two points of the same dimension, coordinate-wise with {@link lerp}: exact at
 * both ends. Throws TypeError for mixed 2D/3D points, RangeError for a non-finite t.
 */
export function lerpPoint<P extends Point>(p: P, q: P, t: number): P {
  const dp = pointDimension('lerpPoint', 'p', p);
  const dq = pointDimension('lerpPoint', 'q', q);
  if (dp !== dq) typeError('lerpPoint', 'q', `a ${dp}D point like p (mixed 2D and 3D points)`, q);
  assertFinite('lerpPoint', 't', t);
  const s = 1 - t;
  return makePoint<P>(dp, p.x * s + q.x * t, p.y * s + q.y * t, (p.z ?? 0) * s + (q.z ?? 0) * t);
}

/**
 * Bernstein basis polynomial `b(n, i, t) = C(n, i)·tⁱ·(1 − t)ⁿ⁻ⁱ`.
 * n: integer ≥ 0; i: integer in [0, n]; t ∈ [0, 1]. The basis sums to 1 and is exact at the ends.
 * Throws RangeError otherwise.
 */
export function bernstein(n: number, i: number, t: number): number {
  if (!Number.isInteger(n) || n < 0) rangeError('bernstein', 'n', 'an integer ≥ 0', n);
  if (!Number.isInteger(i) || i < 0 || i > n)
    rangeError('bernstein', 'i', `an integer in [0, ${n}]`, i);
  checkUnit('bernstein', 't', t);
  return binomial(n, i) * t ** i * (1 - t) ** (n - i);
}

/**
 * The point B(t) = Σ b(n, i, t)·Pᵢ of a Bézier curve of any degree n ≥ 0.
 * Closed Bernstein forms up to cubic, De Casteljau's algorithm above; B(0) = P₀ and B(1) = Pₙ
 * exactly. t ∈ [0, 1]. Throws TypeError/RangeError for a bad curve or t.
 */
export function bezierPoint<P extends Point>(curve: Curve<P>, t: number): P {
  const s = 1 - t;
  const st = s * t;
  // st > 0 exactly when 0 < t < 1 (NaN and ±Infinity fail it); the weights reuse it.
  if (st > 0 && typeof t === 'number') {
    // Fast path for the common 2D cubic, kept under V8's inlining budget so that the call inlines
    // and its result object can be scalar-replaced. It validates by the result: with 0 < t < 1
    // every Bernstein weight is positive (or underflows to 0, and 0·±Infinity = NaN), so a
    // non-finite or missing coordinate makes the sum non-finite; typeof guards catch strings and
    // null (which arithmetic would coerce) and the z checks catch mixed 2D/3D points. A null point
    // or no curve makes a property read throw. In every such case the full check below names the
    // culprit. Every check but the length and the result's finiteness folds into the map checks
    // that the loads need anyway; the weights take 8 products (s³, 3st·s, 3st·t, t³).
    try {
      if (curve.length === 4) {
        const p0 = curve[0];
        const p1 = curve[1];
        const p2 = curve[2];
        const p3 = curve[3];
        if (p0.z !== undefined) return cubicPoint3(curve, t);
        const x0 = p0.x;
        const x1 = p1.x;
        const x2 = p2.x;
        const x3 = p3.x;
        const y0 = p0.y;
        const y1 = p1.y;
        const y2 = p2.y;
        const y3 = p3.y;
        const st3 = 3 * st;
        const a = s * s * s;
        const b = st3 * s;
        const c = st3 * t;
        const d = t * t * t;
        const x = a * x0 + b * x1 + c * x2 + d * x3;
        const y = a * y0 + b * y1 + c * y2 + d * y3;
        if (
          x - x + (y - y) === 0 &&
          typeof x0 === 'number' &&
          typeof x1 === 'number' &&
          typeof x2 === 'number' &&
          typeof x3 === 'number' &&
          typeof y0 === 'number' &&
          typeof y1 === 'number' &&
          typeof y2 === 'number' &&
          typeof y3 === 'number' &&
          p1.z === undefined &&
          p2.z === undefined &&
          p3.z === undefined &&
          Array.isArray(curve)
        ) {
          return { x, y } as unknown as P;
        }
      }
    } catch {
      // fall through to the full check, which throws the documented error
    }
  }
  return bezierPointChecked(curve, t);
}

/** The 3D cubic at 0 < t < 1 (p0.z is defined), validated by the result like the 2D fast path. */
function cubicPoint3<P extends Point>(curve: Curve<P>, t: number): P {
  const p0 = curve[0];
  const p1 = curve[1];
  const p2 = curve[2];
  const p3 = curve[3];
  if (
    Array.isArray(curve) &&
    typeof p1 === 'object' &&
    p1 !== null &&
    typeof p2 === 'object' &&
    p2 !== null &&
    typeof p3 === 'object' &&
    p3 !== null
  ) {
    const z0 = p0.z;
    const z1 = p1.z;
    const z2 = p2.z;
    const z3 = p3.z;
    if (
      typeof p0.x === 'number' &&
      typeof p1.x === 'number' &&
      typeof p2.x === 'number' &&
      typeof p3.x === 'number' &&
      typeof p0.y === 'number' &&
      typeof p1.y === 'number' &&
      typeof p2.y === 'number' &&
      typeof p3.y === 'number' &&
      typeof z0 === 'number' &&
      typeof z1 === 'number' &&
      typeof z2 === 'number' &&
      typeof z3 === 'number'
    ) {
      const s = 1 - t;
      const a = s * s * s;
      const b = 3 * s * s * t;
      const c = 3 * s * t * t;
      const d = t * t * t;
      const x = a * p0.x + b * p1.x + c * p2.x + d * p3.x;
      const y = a * p0.y + b * p1.y + c * p2.y + d * p3.y;
      const z = a * z0 + b * z1 + c * z2 + d * z3;
      if (x - x === 0 && y - y === 0 && z - z === 0) return { x, y, z } as unknown as P;
    }
  }
  return bezierPointChecked(curve, t);
}

function bezierPointChecked<P extends Point>(curve: Curve<P>, t: number): P {
  const dim = curveDimension('bezierPoint', 'curve', curve, 1);
  checkUnit('bezierPoint', 't', t);
  const n = curve.length - 1;
  if (t === 0 || t === 1) {
    const e = curve[t === 0 ? 0 : n];
    return makePoint<P>(dim, e.x, e.y, e.z ?? 0);
  }
  const s = 1 - t;
  if (n === 3) {
    const p0 = curve[0];
    const p1 = curve[1];
    const p2 = curve[2];
    const p3 = curve[3];
    const a = s * s * s;
    const b = 3 * s * s * t;
    const c = 3 * s * t * t;
    const d = t * t * t;
    const x = a * p0.x + b * p1.x + c * p2.x + d * p3.x;
    const y = a * p0.y + b * p1.y + c * p2.y + d * p3.y;
    if (dim === 2) return { x, y } as unknown as P;
    const z = a * (p0.z ?? 0) + b * (p1.z ?? 0) + c * (p2.z ?? 0) + d * (p3.z ?? 0);
    return { x, y, z } as unknown as P;
  }
  if (n === 2) {
    const p0 = curve[0];
    const p1 = curve[1];
    const p2 = curve[2];
    const a = s * s;
    const b = 2 * s * t;
    const d = t * t;
    return makePoint<P>(
      dim,
      a * p0.x + b * p1.x + d * p2.x,
      a * p0.y + b * p1.y + d * p2.y,
      a * (p0.z ?? 0) + b * (p1.z ?? 0) + d * (p2.z ?? 0),
    );
  }
  if (n === 1) {
    const p0 = curve[0];
    const p1 = curve[1];
    return makePoint<P>(
      dim,
      p0.x * s + p1.x * t,
      p0.y * s + p1.y * t,
      (p0.z ?? 0) * s + (p1.z ?? 0) * t,
    );
  }
  const xs = curve.map((p) => p.x);
  const ys = curve.map((p) => p.y);
  const zs = curve.map((p) => p.z ?? 0);
  for (let r = n; r > 0; r--) {
    for (let i = 0; i < r; i++) {
      xs[i] = xs[i] * s + xs[i + 1] * t;
      ys[i] = ys[i] * s + ys[i + 1] * t;
      zs[i] = zs[i] * s + zs[i + 1] * t;
    }
  }
  return makePoint<P>(dim, xs[0], ys[0], zs[0]);
}
