/**
 * The flat form of a curve or a path that the arc-length table, frames and path queries share:
 * every segment's control points and hodograph in one number[] each (three numbers per point).
 */
import { rangeError, typeError } from '../internal/assert';
import { zeros } from './kernel';
import type { BezierPath, Curve, Point } from './types';
import { curveDimension } from './validate';

export interface Flat {
  readonly dim: 2 | 3;
  readonly count: number;
  readonly closed: boolean;
  /** Degree of each segment. */
  readonly deg: number[];
  /** Offset of each segment's first control point in `ctrl`. */
  readonly off: number[];
  readonly ctrl: number[];
  /** Offset of each segment's hodograph in `hod` (degree deg − 1). */
  readonly hoff: number[];
  readonly hod: number[];
  /** Offset of each segment's second hodograph in `hod2` (degree deg − 2, one zero point if < 0). */
  readonly h2off: number[];
  readonly hod2: number[];
}

/** Is the value a path (an object with a `segments` array) rather than a curve (an array)? */
export function isPath(value: unknown): value is BezierPath {
  return (
    typeof value === 'object' && value !== null && !Array.isArray(value) && 'segments' in value
  );
}

/** Zeros to copy from: a slice of a packed double array is the fastest way to allocate one. */
const ZERO = /*#__PURE__*/ zeros(256);

/**
 * n zeros as packed doubles, like `zeros` but allocated faster: a literal for the sizes of a
 * cubic's, a quadratic's and a line's arrays (its 0.5 makes V8 store doubles; then zeroed), else
 * a slice (a builtin call, about 10 ns more).
 */
export function doubles(n: number): number[] {
  let a: number[];
  if (n === 1) a = [0.5];
  else if (n === 2) a = [0.5, 0];
  else if (n === 3) a = [0.5, 0, 0];
  else if (n === 6) a = [0.5, 0, 0, 0, 0, 0];
  else if (n === 9) a = [0.5, 0, 0, 0, 0, 0, 0, 0, 0];
  else if (n === 12) a = [0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
  else return n <= ZERO.length ? ZERO.slice(0, n) : zeros(n);
  a[0] = 0;
  return a;
}

/** The offsets of a single segment, shared by every single-curve Flat (read-only; doubles, like
 * every other Flat array, so that the kernels reading them see one element kind). */
const AT0 = /*#__PURE__*/ doubles(1);
/** [n] for the degrees of single curves, shared likewise (read-only). */
const DEGREES: number[][] = [];

/** The shared read-only [n]. */
function degree(n: number): number[] {
  let d = DEGREES[n];
  if (d === undefined) {
    d = doubles(1);
    d[0] = n;
    if (n < 16) DEGREES[n] = d;
  }
  return d;
}

/** Validates a curve or a path and builds its flat form. */
export function toFlat(fn: string, param: string, input: unknown): Flat {
  if (Array.isArray(input)) {
    // A single curve: no list of curves, and the shared offsets. Each point is read once,
    // checked as `curveDimension` checks it and copied; where one fails, that function checks
    // again from the start and throws its message.
    const c = input as readonly unknown[];
    const n = c.length - 1;
    const ctrl = doubles(3 * Math.max(n + 1, 1));
    const hod = doubles(3 * Math.max(n, 1));
    const hod2 = doubles(3 * Math.max(n - 1, 1));
    let dim = n < 0 ? 0 : copyPoints(c, ctrl);
    if (dim === 0) {
      dim = curveDimension(fn, param, input, 1);
      fill(input as Curve<Point>, ctrl, 0);
    }
    derivatives(n, ctrl, 0, hod, 0, hod2, 0);
    const deg = degree(n);
    return {
      dim: dim === 3 ? 3 : 2,
      count: 1,
      closed: false,
      deg,
      off: AT0,
      ctrl,
      hoff: AT0,
      hod,
      h2off: AT0,
      hod2,
    };
  }
  if (!isPath(input)) typeError(fn, param, 'a curve (array of points) or a path', input);
  const segs = input.segments as unknown;
  if (!Array.isArray(segs)) typeError(fn, `${param}.segments`, 'an array of segments', segs);
  if (segs.length === 0) rangeError(fn, `${param}.segments`, 'a non-empty array', segs);
  const curves = segs as readonly Curve<Point>[];
  const closed = input.closed === true;
  let dim: 2 | 3 = 2;
  let points = 0;
  let hpoints = 0;
  let h2points = 0;
  for (let i = 0; i < curves.length; i++) {
    const name = `${param}.segments[${i}]`;
    const d = curveDimension(fn, name, curves[i], 1);
    if (i === 0) dim = d;
    else if (d !== dim) typeError(fn, name, `${dim}D points like the first segment`, curves[i]);
    const n = curves[i].length;
    points += n;
    hpoints += Math.max(n - 1, 1);
    h2points += Math.max(n - 2, 1);
  }
  const count = curves.length;
  const deg = doubles(count);
  const off = doubles(count);
  const hoff = doubles(count);
  const h2off = doubles(count);
  const ctrl = doubles(3 * points);
  const hod = doubles(3 * hpoints);
  const hod2 = doubles(3 * h2points);
  let o = 0;
  let ho = 0;
  let h2o = 0;
  for (let i = 0; i < count; i++) {
    const c = curves[i];
    const n = c.length - 1;
    deg[i] = n;
    off[i] = o;
    hoff[i] = ho;
    h2off[i] = h2o;
    fill(c, ctrl, o);
    derivatives(n, ctrl, o, hod, ho, hod2, h2o);
    o += 3 * (n + 1);
    ho += 3 * Math.max(n, 1);
    h2o += 3 * Math.max(n - 1, 1);
  }
  return { dim, count, closed, deg, off, ctrl, hoff, hod, h2off, hod2 };
}

/**
 * Copies the points of a single curve into ctrl (three numbers each) and returns their
 * dimension, or 0 at the first point `curveDimension` would reject (not an object, a coordinate
 * that is not a finite number, a z on some points only).
 */
function copyPoints(c: readonly unknown[], ctrl: number[]): 0 | 2 | 3 {
  const first = c[0];
  if (typeof first !== 'object' || first === null) return 0;
  const dim = (first as { z?: unknown }).z === undefined ? 2 : 3;
  for (let j = 0; j < c.length; j++) {
    const p = c[j];
    if (typeof p !== 'object' || p === null) return 0;
    const { x, y, z } = p as { x?: unknown; y?: unknown; z?: unknown };
    if (typeof x !== 'number' || x - x !== 0 || typeof y !== 'number' || y - y !== 0) return 0;
    ctrl[3 * j] = x;
    ctrl[3 * j + 1] = y;
    if (dim === 2) {
      if (z !== undefined) return 0;
    } else {
      if (typeof z !== 'number' || z - z !== 0) return 0;
      ctrl[3 * j + 2] = z;
    }
  }
  return dim;
}

/** Writes curve c's control points at ctrl[o …] (z = 0 in 2D). */
function fill(c: Curve<Point>, ctrl: number[], o: number): void {
  for (let j = 0; j < c.length; j++) {
    const p = c[j];
    ctrl[o + 3 * j] = p.x;
    ctrl[o + 3 * j + 1] = p.y;
    ctrl[o + 3 * j + 2] = p.z ?? 0;
  }
}

/** The hodograph and second hodograph of the degree-n control points at ctrl[o …]. */
function derivatives(
  n: number,
  ctrl: number[],
  o: number,
  hod: number[],
  ho: number,
  hod2: number[],
  h2o: number,
): void {
  for (let j = 0; j < 3 * n; j++) hod[ho + j] = n * (ctrl[o + j + 3] - ctrl[o + j]);
  for (let j = 0; j < 3 * (n - 1); j++) hod2[h2o + j] = (n - 1) * (hod[ho + j + 3] - hod[ho + j]);
}
