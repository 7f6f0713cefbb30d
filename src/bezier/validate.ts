/**
 * Boundary checks for points and curves (never called from hot closures).
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { zeros } from './kernel';
import type { Point } from './types';

/** Checks one point and returns its dimension (3 when it has a numeric `z`). */
export function pointDimension(fn: string, param: string, p: unknown): 2 | 3 {
  return pointDim(fn, param, -1, p);
}

const finite = (v: unknown): boolean => typeof v === 'number' && v - v === 0;

/** The name of element `index` of `param` (just `param` when index < 0); built only for errors. */
const at = (param: string, index: number): string => (index < 0 ? param : `${param}[${index}]`);

function pointDim(fn: string, param: string, index: number, p: unknown): 2 | 3 {
  if (typeof p !== 'object' || p === null) {
    typeError(fn, at(param, index), 'a point {x, y} or {x, y, z}', p);
  }
  const q = p as { x?: unknown; y?: unknown; z?: unknown };
  if (!finite(q.x)) assertFinite(fn, `${at(param, index)}.x`, q.x);
  if (!finite(q.y)) assertFinite(fn, `${at(param, index)}.y`, q.y);
  if (q.z === undefined) return 2;
  if (!finite(q.z)) assertFinite(fn, `${at(param, index)}.z`, q.z);
  return 3;
}

/**
 * Checks a curve (an array of at least `min` points of one dimension) and returns the dimension.
 * Throws TypeError for a non-array, a non-point or mixed 2D/3D points, RangeError for too few
 * points or a non-finite coordinate.
 */
export function curveDimension(fn: string, param: string, curve: unknown, min: number): 2 | 3 {
  if (!Array.isArray(curve)) typeError(fn, param, 'an array of points', curve);
  if (curve.length < min) {
    rangeError(fn, param, `an array of at least ${min} point${min === 1 ? '' : 's'}`, curve);
  }
  const dim = pointDim(fn, param, 0, curve[0]);
  for (let i = 1; i < curve.length; i++) {
    if (pointDim(fn, param, i, curve[i]) !== dim) {
      typeError(
        fn,
        `${param}[${i}]`,
        `a ${dim}D point like ${param}[0] (mixed 2D and 3D points)`,
        curve[i],
      );
    }
  }
  return dim;
}

/** Checks a parameter t ∈ [0, 1] (RangeError otherwise, NaN included). */
export function checkUnit(fn: string, param: string, t: unknown): asserts t is number {
  assertFinite(fn, param, t);
  if (t < 0 || t > 1) rangeError(fn, param, 'a number in [0, 1]', t);
}

/** Reads an `accuracy` option: undefined → `fallback`; otherwise a finite number > 0. */
export function readAccuracy(fn: string, options: unknown, fallback: number): number {
  if (options === undefined) return fallback;
  if (typeof options !== 'object' || options === null) {
    typeError(fn, 'options', 'an object', options);
  }
  const a = (options as { accuracy?: unknown }).accuracy;
  if (a === undefined) return fallback;
  assertFinite(fn, 'options.accuracy', a);
  if (!(a > 0)) rangeError(fn, 'options.accuracy', 'a finite number greater than 0', a);
  return a;
}

/** Builds a point of the given dimension (z dropped in 2D). */
export function makePoint<P extends Point>(dim: 2 | 3, x: number, y: number, z: number): P {
  return (dim === 3 ? { x, y, z } : { x, y }) as unknown as P;
}

/** Writes into an `out` point (z only in 3D) and returns it. */
export function writePoint<P extends Point>(
  out: P,
  dim: 2 | 3,
  x: number,
  y: number,
  z: number,
): P {
  const o = out as unknown as { x: number; y: number; z?: number };
  o.x = x;
  o.y = y;
  if (dim === 3) o.z = z;
  return out;
}

/** Copies a curve's coordinates into a flat array, three per point (z = 0 in 2D). */
export function flatten(curve: readonly Point[]): number[] {
  const n = curve.length;
  const out = zeros(3 * n);
  for (let i = 0; i < n; i++) {
    const p = curve[i] as Point;
    out[3 * i] = p.x;
    out[3 * i + 1] = p.y;
    out[3 * i + 2] = p.z ?? 0;
  }
  return out;
}
