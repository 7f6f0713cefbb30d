/**
 * Subdivision: split, subsegment and degree elevation, for any degree.
 */
import { assertFinite, rangeError } from '../internal/assert';
import { zeros } from './kernel';
import type { Curve, Point } from './types';
import { checkUnit, curveDimension, makePoint } from './validate';

/**
 * Splits a Bézier curve at t ∈ [0, 1] into two curves of the same degree that together trace it
 * exactly: `left` covers [0, t] and `right` covers [t, 1], both reparameterized to [0, 1]. Their
 * control points are De Casteljau's intermediate points; left[0] = P₀, right[n] = Pₙ and
 * left[n] = right[0] = B(t). The results are new objects (the input is never aliased).
 * Throws TypeError/RangeError for a bad curve or t.
 */
export function bezierSplit<P extends Point>(curve: Curve<P>, t: number): [P[], P[]] {
  const dim = curveDimension('bezierSplit', 'curve', curve, 1);
  checkUnit('bezierSplit', 't', t);
  const n = curve.length - 1;
  const xs = curve.map((p) => p.x);
  const ys = curve.map((p) => p.y);
  const zs = curve.map((p) => p.z ?? 0);
  const left: P[] = [makePoint<P>(dim, xs[0], ys[0], zs[0])];
  const right: P[] = new Array<P>(n + 1);
  right[n] = makePoint<P>(dim, xs[n], ys[n], zs[n]);
  const s = 1 - t;
  for (let r = n; r > 0; r--) {
    for (let i = 0; i < r; i++) {
      xs[i] = xs[i] * s + xs[i + 1] * t;
      ys[i] = ys[i] * s + ys[i + 1] * t;
      zs[i] = zs[i] * s + zs[i + 1] * t;
    }
    left.push(makePoint<P>(dim, xs[0], ys[0], zs[0]));
    right[r - 1] = makePoint<P>(dim, xs[r - 1], ys[r - 1], zs[r - 1]);
  }
  return [left, right];
}

/**
 * The part of a curve between t0 and t1 (both in [0, 1]) as a curve of the same degree,
 * reparameterized so that it runs from B(t0) at 0 to B(t1) at 1 (reversed when t0 > t1).
 * Control point i is the blossom B(t0, …, t0, t1, …, t1) with n − i copies of t0, so
 * `bezierSubsegment(bezierSubsegment(c, a, b), u, v)` equals
 * `bezierSubsegment(c, a + (b − a)u, a + (b − a)v)` up to rounding.
 */
export function bezierSubsegment<P extends Point>(curve: Curve<P>, t0: number, t1: number): P[] {
  const dim = curveDimension('bezierSubsegment', 'curve', curve, 1);
  checkUnit('bezierSubsegment', 't0', t0);
  checkUnit('bezierSubsegment', 't1', t1);
  const n = curve.length - 1;
  const out: P[] = [];
  const xs = zeros(n + 1);
  const ys = zeros(n + 1);
  const zs = zeros(n + 1);
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j <= n; j++) {
      const p = curve[j];
      xs[j] = p.x;
      ys[j] = p.y;
      zs[j] = p.z ?? 0;
    }
    // Blossom: the first n − i levels use t0, the remaining i levels use t1.
    for (let r = n; r > 0; r--) {
      const u = n - r < n - i ? t0 : t1;
      const s = 1 - u;
      for (let j = 0; j < r; j++) {
        xs[j] = xs[j] * s + xs[j + 1] * u;
        ys[j] = ys[j] * s + ys[j + 1] * u;
        zs[j] = zs[j] * s + zs[j + 1] * u;
      }
    }
    out.push(makePoint<P>(dim, xs[0], ys[0], zs[0]));
  }
  return out;
}

/**
 * Raises the degree by one without changing the curve:
 * Qᵢ = (i/(n+1))·Pᵢ₋₁ + (1 − i/(n+1))·Pᵢ, i = 0..n+1 (Q₀ = P₀ and Qₙ₊₁ = Pₙ exactly).
 * `times` (default 1) repeats it. Throws TypeError/RangeError for a bad curve or count.
 */
export function bezierElevate<P extends Point>(curve: Curve<P>, times = 1): P[] {
  const dim = curveDimension('bezierElevate', 'curve', curve, 1);
  assertFinite('bezierElevate', 'times', times);
  if (!Number.isInteger(times) || times < 0)
    rangeError('bezierElevate', 'times', 'an integer ≥ 0', times);
  let pts: P[] = curve.map((p) => makePoint<P>(dim, p.x, p.y, p.z ?? 0));
  for (let k = 0; k < times; k++) {
    const n = pts.length - 1;
    const next: P[] = [pts[0]];
    for (let i = 1; i <= n; i++) {
      const a = i / (n + 1);
      const p = pts[i - 1];
      const q = pts[i];
      next.push(
        makePoint<P>(
          dim,
          a * p.x + (1 - a) * q.x,
          a * p.y + (1 - a) * q.y,
          a * (p.z ?? 0) + (1 - a) * (q.z ?? 0),
        ),
      );
    }
    next.push(pts[n]);
    pts = next;
  }
  return pts;
}
