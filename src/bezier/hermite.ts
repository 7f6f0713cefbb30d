/**
 * Cubic Hermite splines as cubic Bézier paths.
 */
import { rangeError } from '../internal/assert';
import { path } from './path';
import type { BezierPath, Cubic, Point } from './types';
import { curveDimension, makePoint } from './validate';

/** Options of {@link hermite}. */
export interface HermiteOptions {
  /** Join the last point back to the first (default false). */
  readonly closed?: boolean;
}

/**
 * The cubic Hermite spline through `points` with the given derivatives (per unit of segment
 * parameter, one tangent per point): segment i is the Bézier
 *   [Pᵢ, Pᵢ + Tᵢ/3, Pᵢ₊₁ − Tᵢ₊₁/3, Pᵢ₊₁],
 * so B′(0) = Tᵢ and B′(1) = Tᵢ₊₁, and the path is C1 (knots `mirrored`). At least 2 points (3 when
 * closed) and exactly one tangent per point, all of one dimension. Throws TypeError/RangeError.
 */
export function hermite<P extends Point>(
  points: readonly P[],
  tangents: readonly P[],
  options: HermiteOptions = {},
): BezierPath<P> {
  const fn = 'hermite';
  const closed = options.closed === true;
  const dim = curveDimension(fn, 'points', points, closed ? 3 : 2);
  const dt = curveDimension(fn, 'tangents', tangents, 1);
  if (tangents.length !== points.length) {
    rangeError(fn, 'tangents', `an array of ${points.length} tangents (one per point)`, tangents);
  }
  if (dt !== dim) rangeError(fn, 'tangents', `${dim}D vectors like the points`, tangents);
  const n = points.length;
  const knots = points.map((p) => makePoint<P>(dim, p.x, p.y, p.z ?? 0));
  const handle = (i: number, s: number) => {
    const p = points[i];
    const t = tangents[i];
    return makePoint<P>(
      dim,
      p.x + (s * t.x) / 3,
      p.y + (s * t.y) / 3,
      (p.z ?? 0) + (s * (t.z ?? 0)) / 3,
    );
  };
  const segments: Cubic<P>[] = [];
  const count = closed ? n : n - 1;
  for (let i = 0; i < count; i++) {
    const j = (i + 1) % n;
    segments.push([knots[i], handle(i, 1), handle(j, -1), knots[j]]);
  }
  return path(segments, { closed, modes: 'mirrored' });
}
