/**
 * Parametric and geometric continuity at the joins of a path.
 */

import { rangeError, typeError } from '../internal/assert';
import { isPath } from './flat';
import type { AccuracyOptions, BezierPath, Point } from './types';
import { curveDimension, readAccuracy } from './validate';

/** The highest continuity a join reaches. */
export type ContinuityLevel = 'C2' | 'C1' | 'G1' | 'C0' | 'none';

/** Continuity at one join (the knot between segment `knot − 1` and segment `knot`). */
export interface JoinContinuity {
  /** Knot index (for a closed path, knot 0 is the join of the last and the first segment). */
  readonly knot: number;
  /** Positions meet. */
  readonly c0: boolean;
  /** Unit tangents agree (from the first non-vanishing derivative on each side). */
  readonly g1: boolean;
  /** First derivatives agree. */
  readonly c1: boolean;
  /** First and second derivatives agree. */
  readonly c2: boolean;
  readonly level: ContinuityLevel;
}

type V = [number, number, number];
const vec = (p: Point): V => [p.x, p.y, p.z ?? 0];
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const norm = (a: V) => Math.hypot(a[0], a[1], a[2]);
const close = (a: V, b: V, tol: number) => norm(sub(a, b)) <= tol;

/** Derivatives of orders 1..3 at t = 0 (start) or t = 1 (end) of a cubic. */
function endDerivatives(seg: readonly Point[], end: boolean): V[] {
  const [p0, p1, p2, p3] = seg.map(vec) as [V, V, V, V];
  const d1 = end ? sub(p3, p2) : sub(p1, p0);
  const d2 = end ? sub(sub(p3, p2), sub(p2, p1)) : sub(sub(p2, p1), sub(p1, p0));
  const d3 = sub(sub(sub(p3, p2), sub(p2, p1)), sub(sub(p2, p1), sub(p1, p0)));
  return [d1.map((v) => 3 * v) as V, d2.map((v) => 6 * v) as V, d3.map((v) => 6 * v) as V];
}

/**
 * Reports C0, G1, C1 and C2 at every join of a path (n − 1 joins open, n closed), comparing the
 * end derivatives of the two segments in their own parameters. Tolerances are relative:
 * positions to `accuracy` × the path's size, derivatives to `accuracy` × the larger of the two
 * magnitudes (default accuracy 1e-9). G1 compares the directions of the first non-vanishing
 * derivative on each side (a collapsed handle still has a direction). Throws for a bad path.
 */
export function continuity<P extends Point>(
  p: BezierPath<P>,
  options?: AccuracyOptions,
): JoinContinuity[] {
  const fn = 'continuity';
  if (!isPath(p)) typeError(fn, 'path', 'a path (an object with segments)', p);
  const acc = readAccuracy(fn, options, 1e-9);
  const segs = p.segments;
  if (!Array.isArray(segs) || segs.length === 0)
    rangeError(fn, 'path.segments', 'a non-empty array', segs);
  for (let i = 0; i < segs.length; i++) curveDimension(fn, `path.segments[${i}]`, segs[i], 4);
  const o = vec(segs[0][0]);
  let size = 0;
  for (const s of segs) for (const q of s) size = Math.max(size, norm(sub(vec(q), o)));
  const out: JoinContinuity[] = [];
  const n = segs.length;
  const joins = p.closed ? n : n - 1;
  for (let j = 0; j < joins; j++) {
    const a = segs[j];
    const b = segs[(j + 1) % n];
    const knot = (j + 1) % n;
    const c0 = close(vec(a[3]), vec(b[0]), acc * size);
    const da = endDerivatives(a, true);
    const db = endDerivatives(b, false);
    const same = (x: V, y: V) => close(x, y, acc * Math.max(norm(x), norm(y)));
    const c1 = c0 && same(da[0], db[0]);
    const c2 = c1 && same(da[1], db[1]);
    // Direction arriving at the knot: first non-vanishing derivative from the left is
    // (−1)^(k−1)·d_k; leaving it, d_k.
    const dir = (d: V[], left: boolean): V | undefined => {
      for (let k = 0; k < 3; k++) {
        const m = norm(d[k]);
        if (m > acc * size * 6) {
          const s = left && k % 2 === 1 ? -1 : 1;
          return d[k].map((v) => (s * v) / m) as V;
        }
      }
      return undefined;
    };
    const ua = dir(da, true);
    const ub = dir(db, false);
    const g1 = c1 || (c0 && ua !== undefined && ub !== undefined && close(ua, ub, acc));
    const level: ContinuityLevel = c2 ? 'C2' : c1 ? 'C1' : g1 ? 'G1' : c0 ? 'C0' : 'none';
    out.push({ knot, c0, g1, c1, c2, level });
  }
  return out;
}
