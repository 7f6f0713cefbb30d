/**
 * Nearest point on a curve or a path, exact in 2D and 3D.
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { bernsteinRoots, bernsteinValue } from '../internal/roots';
import { bernsteinProduct } from './kernel';
import type { AccuracyOptions, BezierPath, Curve, Point } from './types';
import { curveDimension, makePoint, pointDimension, readAccuracy } from './validate';

/** The nearest point of a curve to a query point. */
export interface NearestResult<P extends Point> {
  /** Parameter of the nearest point, in [0, 1]. */
  readonly t: number;
  readonly point: P;
  /** Squared distance from the query point. */
  readonly distanceSq: number;
}

/** The nearest point of a path: {@link NearestResult} plus the segment index. */
export interface PathNearestResult<P extends Point> extends NearestResult<P> {
  readonly segment: number;
}

/** Options of {@link nearest}. */
export interface NearestOptions extends AccuracyOptions {
  /** A segment to try first (e.g. the previous answer's), which makes pruning start tight. */
  readonly hint?: number;
}

function evalCoord(c: readonly number[], t: number): number {
  return bernsteinValue(c, t);
}

/** Core: nearest point of a validated curve (coordinate arrays) to (px, py, pz). */
function solve(xs: number[][], q: readonly number[]): { t: number; d: number } {
  const n = xs[0].length - 1;
  const cand = [0, 1];
  if (n >= 1) {
    // f(t) = (B(t) − q)·B′(t), a Bernstein polynomial of degree 2n − 1: its roots in [0, 1] are
    // the interior critical points of the squared distance.
    let f: Float64Array | number[] | undefined;
    for (let k = 0; k < xs.length; k++) {
      const a: number[] = [];
      for (let i = 0; i <= n; i++) a.push(xs[k][i] - q[k]);
      const d: number[] = [];
      for (let i = 0; i < n; i++) d.push(n * (xs[k][i + 1] - xs[k][i]));
      const p = bernsteinProduct(a, d);
      if (f === undefined) f = p;
      else for (let i = 0; i < p.length; i++) f[i] += p[i];
    }
    if (f !== undefined) for (const r of bernsteinRoots(f)) cand.push(r);
  }
  let best = 0;
  let bestD = Number.POSITIVE_INFINITY;
  for (const t of cand) {
    let d = 0;
    for (let k = 0; k < xs.length; k++) {
      const v = evalCoord(xs[k], t) - q[k];
      d += v * v;
    }
    if (d < bestD || (d === bestD && t < best)) {
      bestD = d;
      best = t;
    }
  }
  return { t: best, d: bestD };
}

function coords(curve: readonly Point[], dim: 2 | 3): number[][] {
  const xs: number[] = [];
  const ys: number[] = [];
  const zs: number[] = [];
  for (const p of curve) {
    xs.push(p.x);
    ys.push(p.y);
    zs.push(p.z ?? 0);
  }
  return dim === 3 ? [xs, ys, zs] : [xs, ys];
}

/**
 * The point of a Bézier curve (any degree) nearest to `p`, with its parameter and squared
 * distance. Exact: the interior critical points of |B(t) − p|² are the roots of the degree 2n − 1
 * polynomial (B − p)·B′, isolated in Bernstein form (well conditioned on [0, 1]) and polished to
 * ~1e-15 in t; they and the two end points are compared. Ties go to the smaller t. Uses the full
 * 3D distance for 3D curves. `accuracy` is accepted (validated) and has no effect: the answer is
 * exact to rounding. Throws TypeError/RangeError for a bad curve, point (or mixed dimensions).
 */
export function bezierNearest<P extends Point>(
  curve: Curve<P>,
  p: P,
  options?: AccuracyOptions,
): NearestResult<P> {
  const fn = 'bezierNearest';
  const dim = curveDimension(fn, 'curve', curve, 1);
  if (pointDimension(fn, 'p', p) !== dim) typeError(fn, 'p', `a ${dim}D point like the curve's`, p);
  readAccuracy(fn, options, 1e-12);
  const xs = coords(curve, dim);
  const q = [p.x, p.y, p.z ?? 0];
  const { t, d } = solve(xs, q);
  return {
    t,
    point: makePoint<P>(
      dim,
      evalCoord(xs[0], t),
      evalCoord(xs[1], t),
      dim === 3 ? evalCoord(xs[2], t) : 0,
    ),
    distanceSq: d,
  };
}

/**
 * The point of a path nearest to `p`: {@link bezierNearest} on the segments that can contain it.
 * Each segment lies in the box of its control points (convex hull property), so a segment whose
 * box is farther than the best distance so far is skipped; `hint` names a segment to try first
 * (temporal coherence: pass the previous answer's segment), which only changes the cost, never
 * the answer. Returns the segment index and the local t. Throws for a bad path, point or hint.
 */
export function nearest<P extends Point>(
  pathOrCurve: BezierPath<P>,
  p: P,
  options: NearestOptions = {},
): PathNearestResult<P> {
  const fn = 'nearest';
  if (typeof pathOrCurve !== 'object' || pathOrCurve === null || Array.isArray(pathOrCurve)) {
    typeError(fn, 'path', 'a path (use bezierNearest for a single curve)', pathOrCurve);
  }
  const segs = pathOrCurve.segments;
  if (!Array.isArray(segs) || segs.length === 0)
    rangeError(fn, 'path.segments', 'a non-empty array', segs);
  const dim = curveDimension(fn, 'path.segments[0]', segs[0], 1);
  if (pointDimension(fn, 'p', p) !== dim) typeError(fn, 'p', `a ${dim}D point like the path's`, p);
  readAccuracy(fn, options, 1e-12);
  const n = segs.length;
  let hint = 0;
  if (options.hint !== undefined) {
    assertFinite(fn, 'options.hint', options.hint);
    if (!Number.isInteger(options.hint) || options.hint < 0 || options.hint >= n) {
      rangeError(fn, 'options.hint', `an integer in [0, ${n - 1}]`, options.hint);
    }
    hint = options.hint;
  }
  const q = [p.x, p.y, p.z ?? 0];
  const bound: number[] = [];
  for (let i = 0; i < n; i++) {
    const s = segs[i];
    if (i > 0 && curveDimension(fn, `path.segments[${i}]`, s, 1) !== dim) {
      typeError(fn, `path.segments[${i}]`, `${dim}D points like path.segments[0]`, s);
    }
    // Squared distance from q to the control-point box: a lower bound for the segment.
    let d = 0;
    for (let k = 0; k < dim; k++) {
      let lo = Number.POSITIVE_INFINITY;
      let hi = Number.NEGATIVE_INFINITY;
      for (const c of s) {
        const v = k === 0 ? c.x : k === 1 ? c.y : (c.z ?? 0);
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
      const e = q[k] < lo ? lo - q[k] : q[k] > hi ? q[k] - hi : 0;
      d += e * e;
    }
    bound.push(d);
  }
  const order = [...Array(n).keys()].sort((a, b) =>
    a === hint ? -1 : b === hint ? 1 : bound[a] - bound[b],
  );
  let best = { t: 0, d: Number.POSITIVE_INFINITY };
  let bestSeg = 0;
  for (const i of order) {
    if (bound[i] > best.d) continue;
    const r = solve(coords(segs[i], dim), q);
    if (r.d < best.d || (r.d === best.d && i < bestSeg)) {
      best = r;
      bestSeg = i;
    }
  }
  const xs = coords(segs[bestSeg], dim);
  const t = best.t;
  return {
    segment: bestSeg,
    t,
    point: makePoint<P>(
      dim,
      evalCoord(xs[0], t),
      evalCoord(xs[1], t),
      dim === 3 ? evalCoord(xs[2], t) : 0,
    ),
    distanceSq: best.d,
  };
}
