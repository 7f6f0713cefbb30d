/**
 * Catmull–Rom splines (uniform, centripetal, chordal) as cubic Bézier paths.
 */
import { assertInRange, rangeError } from '../internal/assert';
import { path } from './path';
import type { BezierPath, Cubic, Point } from './types';
import { curveDimension, makePoint } from './validate';

/** Options of {@link catmullRom}. */
export interface CatmullRomOptions {
  /**
   * Knot exponent α in [0, 1]: 0 uniform, 0.5 centripetal (default; no cusps or self-intersections
   * within a segment), 1 chordal. Knot intervals are |Pᵢ₊₁ − Pᵢ|^α.
   */
  readonly alpha?: number;
  /** Join the last point back to the first (default false). */
  readonly closed?: boolean;
}

type V = [number, number, number];

const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const len = (a: V) => Math.hypot(a[0], a[1], a[2]);

/**
 * The Catmull–Rom spline through `points` as a path of cubic Bézier segments, one per pair of
 * consecutive points (plus the closing pair when closed).
 *
 * With knot intervals dᵢ = |Pᵢ₊₁ − Pᵢ|^α, the segment P₁ → P₂ (neighbours P₀, P₃) has handles
 *   B₁ = P₁ + (d₂/3)·((P₁ − P₀)/d₁ − (P₂ − P₀)/(d₁ + d₂) + (P₂ − P₁)/d₂)
 *   B₂ = P₂ − (d₂/3)·((P₂ − P₁)/d₂ − (P₃ − P₁)/(d₂ + d₃) + (P₃ − P₂)/d₃)
 * (the Barry–Goldman pyramid; Yuksel, Schaefer, Keyser, "Parameterization and applications of
 * Catmull–Rom curves", CAD 43(7), 2011). Open ends use the mirrored phantom points
 * P₋₁ = 2P₀ − P₁ and Pₙ = 2Pₙ₋₁ − Pₙ₋₂. Repeated points are handled exactly, with no absolute
 * epsilon (so the shape scales with the points): a zero-length segment is a point, and a
 * repeated neighbour is replaced by the mirrored phantom. Knots are `aligned` (G1; `mirrored`,
 * i.e. C1, when α = 0). At least 2 points (3 when closed). Throws TypeError/RangeError otherwise.
 */
export function catmullRom<P extends Point>(
  points: readonly P[],
  options: CatmullRomOptions = {},
): BezierPath<P> {
  const fn = 'catmullRom';
  const closed = options.closed === true;
  const dim = curveDimension(fn, 'points', points, closed ? 3 : 2);
  const alpha = options.alpha ?? 0.5;
  assertInRange(fn, 'options.alpha', alpha, 0, 1);
  const n = points.length;
  const P: V[] = points.map((p) => [p.x, p.y, p.z ?? 0]);
  const at = (i: number): V => {
    if (closed) return P[((i % n) + n) % n];
    if (i < 0) return [2 * P[0][0] - P[1][0], 2 * P[0][1] - P[1][1], 2 * P[0][2] - P[1][2]];
    if (i >= n) {
      const a = P[n - 1];
      const b = P[n - 2];
      return [2 * a[0] - b[0], 2 * a[1] - b[1], 2 * a[2] - b[2]];
    }
    return P[i];
  };
  const count = closed ? n : n - 1;
  if (count < 1) rangeError(fn, 'points', 'at least 2 points', points);
  const segments: Cubic<P>[] = [];
  const mk = (v: V) => makePoint<P>(dim, v[0], v[1], v[2]);
  for (let i = 0; i < count; i++) {
    const p1 = at(i);
    const p2 = at(i + 1);
    let p0 = at(i - 1);
    let p3 = at(i + 2);
    const c12 = len(sub(p2, p1));
    if (c12 === 0) {
      const q = mk(p1);
      segments.push([q, q, q, q]);
      continue;
    }
    if (len(sub(p1, p0)) === 0) p0 = [2 * p1[0] - p2[0], 2 * p1[1] - p2[1], 2 * p1[2] - p2[2]];
    if (len(sub(p3, p2)) === 0) p3 = [2 * p2[0] - p1[0], 2 * p2[1] - p1[1], 2 * p2[2] - p1[2]];
    const d1 = len(sub(p1, p0)) ** alpha;
    const d2 = c12 ** alpha;
    const d3 = len(sub(p3, p2)) ** alpha;
    const b1: V = [0, 0, 0];
    const b2: V = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      const m1 = (p1[k] - p0[k]) / d1 - (p2[k] - p0[k]) / (d1 + d2) + (p2[k] - p1[k]) / d2;
      const m2 = (p2[k] - p1[k]) / d2 - (p3[k] - p1[k]) / (d2 + d3) + (p3[k] - p2[k]) / d3;
      b1[k] = p1[k] + (d2 / 3) * m1;
      b2[k] = p2[k] - (d2 / 3) * m2;
    }
    segments.push([mk(p1), mk(b1), mk(b2), mk(p2)]);
  }
  // Exact joins: each segment starts with the previous segment's end object.
  for (let i = 1; i < segments.length; i++) {
    const s = segments[i];
    segments[i] = [segments[i - 1][3], s[1], s[2], s[3]];
  }
  if (closed) {
    const last = segments[count - 1];
    segments[count - 1] = [last[0], last[1], last[2], segments[0][0]];
  }
  return path(segments, { closed, modes: alpha === 0 ? 'mirrored' : 'aligned' });
}
