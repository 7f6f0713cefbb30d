/**
 * A small class around one cubic Bézier, for users who start from the classic article's API.
 * Built entirely on the functions of this module.
 */
import { type ArcLength, arcLength } from './arc-length';
import { bezierTangent } from './derivative';
import { bezierPoint } from './point';
import { bezierSplit } from './split';
import type { Cubic, Point } from './types';
import { checkUnit, curveDimension, makePoint } from './validate';

/**
 * A cubic Bézier curve P₀ P₁ P₂ P₃ (2D or 3D). The points are copied; the instance is immutable.
 * Its arc-length table is built on the first `evaluateArc` or `length` and kept (state lives here,
 * not in the points). Throws TypeError/RangeError for bad or mixed points.
 */
export class CubicBezier<P extends Point> {
  readonly p0: P;
  readonly p1: P;
  readonly p2: P;
  readonly p3: P;
  #arc: ArcLength<P> | undefined;

  constructor(p0: P, p1: P, p2: P, p3: P) {
    const pts = [p0, p1, p2, p3];
    const dim = curveDimension('CubicBezier', 'points', pts, 4);
    const copy = pts.map((p) => makePoint<P>(dim, p.x, p.y, p.z ?? 0));
    this.p0 = copy[0];
    this.p1 = copy[1];
    this.p2 = copy[2];
    this.p3 = copy[3];
  }

  /** The control points as a curve. */
  get points(): Cubic<P> {
    return [this.p0, this.p1, this.p2, this.p3];
  }

  /** B(t), t ∈ [0, 1]; exact at the ends. */
  evaluate(t: number): P {
    return bezierPoint(this.points, t);
  }

  /** Unit tangent at t ∈ [0, 1] (defined at collapsed handles and cusps; see bezierTangent). */
  tangent(t: number): P {
    return bezierTangent(this.points, t);
  }

  /** The point at fraction u ∈ [0, 1] of the length: constant speed in u (error ≤ 1e-8 × length). */
  evaluateArc(u: number): P {
    checkUnit('CubicBezier.evaluateArc', 'u', u);
    const arc = this.#table();
    return arc.pointAt(u * arc.length);
  }

  /** The arc length (relative error ≤ 1e-8). */
  get length(): number {
    return this.#table().length;
  }

  /** Splits at t ∈ [0, 1] into the curves over [0, t] and [t, 1]. */
  split(t: number): [CubicBezier<P>, CubicBezier<P>] {
    const [a, b] = bezierSplit(this.points, t);
    return [new CubicBezier(a[0], a[1], a[2], a[3]), new CubicBezier(b[0], b[1], b[2], b[3])];
  }

  #table(): ArcLength<P> {
    if (this.#arc === undefined) this.#arc = arcLength(this.points);
    return this.#arc;
  }
}
