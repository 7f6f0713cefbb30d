/**
 * Point and curve types of the geometry module.
 *
 * The dimension is part of the type: `Point2` declares `z?: undefined`, so a `Point3` (whose `z`
 * is a number) is not assignable to it and a 2D-only operation cannot take a 3D curve. Every
 * function is generic over `P extends Point` and returns points of the same shape it was given.
 * Mixed 2D/3D arrays are rejected at run time with a `TypeError`.
 */

/** A point (or vector) in the plane. */
export interface Point2 {
  readonly x: number;
  readonly y: number;
  readonly z?: undefined;
}

/** A point (or vector) in space. */
export interface Point3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Either point type; generic functions take `P extends Point`. */
export type Point = Point2 | Point3;

/** A Bézier curve of degree n: a readonly array of its n + 1 control points. */
export type Curve<P extends Point = Point> = readonly P[];

/** A cubic Bézier segment: start, first handle, second handle, end. */
export type Cubic<P extends Point = Point> = readonly [P, P, P, P];

/** The writable counterpart of a point, for `out` parameters. */
export type Mutable<P extends Point> = { -readonly [K in keyof P]: P[K] };

/** Options shared by every approximate routine. */
export interface AccuracyOptions {
  /**
   * Target error, relative to the curve's own scale (its length for lengths and arc-length
   * inverses). Must be a finite number > 0. Each function documents its default.
   */
  readonly accuracy?: number;
}

/**
 * How a path keeps the two handles of an interior knot together when one is moved:
 * `free` (C0, independent), `aligned` (G1, collinear, lengths kept), `mirrored` (C1, collinear and
 * of equal length).
 */
export type HandleMode = 'free' | 'aligned' | 'mirrored';

/**
 * A chain of cubic segments, each ending where the next begins. Plain readonly data: functions
 * that edit a path return a new one.
 */
export interface BezierPath<P extends Point = Point> {
  readonly segments: readonly Cubic<P>[];
  /** Whether the last segment ends at the first segment's start (a loop). */
  readonly closed: boolean;
  /** The handle mode of each knot: segments.length + 1 knots when open, segments.length when closed. */
  readonly modes: readonly HandleMode[];
}
