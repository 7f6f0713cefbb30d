/**
 * Axis extrema and the tight axis-aligned bounding box, exact for any degree.
 */
import { bernsteinRoots, solveQuadratic } from '../internal/roots';
import type { Curve, Point } from './types';
import { curveDimension, makePoint } from './validate';

/** Parameters in [0, 1] where each coordinate of the curve is stationary. */
export interface Extrema {
  /** t where dx/dt = 0, ascending. */
  readonly x: readonly number[];
  /** t where dy/dt = 0, ascending. */
  readonly y: readonly number[];
  /** t where dz/dt = 0, ascending (empty in 2D). */
  readonly z: readonly number[];
  /** The union of the above, ascending, without duplicates. */
  readonly values: readonly number[];
}

/** Roots in [0, 1] of one coordinate of the derivative, given the coordinate's control values. */
function axisRoots(q: readonly number[]): number[] {
  const n = q.length - 1;
  if (n < 1) return [];
  // Derivative coefficients (Bernstein, degree n − 1); the factor n does not move the roots.
  const d: number[] = [];
  for (let i = 0; i < n; i++) d.push(q[i + 1] - q[i]);
  let roots: number[];
  if (d.length === 3) {
    // Cubic: a quadratic derivative, solved in the cancellation-free form.
    const [d0, d1, d2] = d as [number, number, number];
    const scale = Math.max(Math.abs(d0), Math.abs(d1), Math.abs(d2));
    if (scale === 0) return [];
    roots = solveQuadratic((d0 - 2 * d1 + d2) / scale, (2 * (d1 - d0)) / scale, d0 / scale);
  } else if (d.length === 2) {
    const [d0, d1] = d as [number, number];
    roots = d0 === d1 ? [] : [d0 / (d0 - d1)];
  } else if (d.length === 1) {
    roots = [];
  } else {
    roots = bernsteinRoots(d);
  }
  return roots.filter((t) => t >= 0 && t <= 1).sort((a, b) => a - b);
}

/**
 * The parameters where dx/dt, dy/dt (and dz/dt) vanish, for a Bézier curve of any degree.
 * Cubics solve their quadratic derivative in the cancellation-free form; higher degrees isolate
 * the roots of the derivative in Bernstein form by subdivision (exact to about 1e-15 in t).
 * A coordinate that is constant has no isolated extrema (empty list). Throws for a bad curve.
 */
export function bezierExtrema<P extends Point>(curve: Curve<P>): Extrema {
  const dim = curveDimension('bezierExtrema', 'curve', curve, 1);
  const x = axisRoots(curve.map((p) => p.x));
  const y = axisRoots(curve.map((p) => p.y));
  const z = dim === 3 ? axisRoots(curve.map((p) => p.z ?? 0)) : [];
  const all = [...x, ...y, ...z].sort((a, b) => a - b);
  const values: number[] = [];
  for (const t of all) if (values.length === 0 || t !== values[values.length - 1]) values.push(t);
  return { x, y, z, values };
}

/** An axis-aligned box. */
export interface Bounds<P extends Point> {
  readonly min: P;
  readonly max: P;
}

/**
 * The tight axis-aligned bounding box of a Bézier curve of any degree: the end points and the
 * points at {@link bezierExtrema}. Every point of the curve lies inside it, and each face touches
 * the curve. Throws for a bad curve.
 */
export function bezierBounds<P extends Point>(curve: Curve<P>): Bounds<P> {
  const dim = curveDimension('bezierBounds', 'curve', curve, 1);
  const n = curve.length - 1;
  const axes: (readonly number[])[] = [curve.map((p) => p.x), curve.map((p) => p.y)];
  if (dim === 3) axes.push(curve.map((p) => p.z ?? 0));
  const lo: number[] = [];
  const hi: number[] = [];
  for (const q of axes) {
    let mn = Math.min(q[0], q[n]);
    let mx = Math.max(q[0], q[n]);
    for (const t of axisRoots(q)) {
      const v = bernstein1(q, t);
      if (v < mn) mn = v;
      if (v > mx) mx = v;
    }
    lo.push(mn);
    hi.push(mx);
  }
  return {
    min: makePoint<P>(dim, lo[0], lo[1], lo[2] ?? 0),
    max: makePoint<P>(dim, hi[0], hi[1], hi[2] ?? 0),
  };
}

/** One coordinate of B(t) by De Casteljau. */
function bernstein1(q: readonly number[], t: number): number {
  const w = q.slice();
  const s = 1 - t;
  for (let r = w.length - 1; r > 0; r--) for (let i = 0; i < r; i++) w[i] = w[i] * s + w[i + 1] * t;
  return w[0];
}
