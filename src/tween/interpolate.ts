/**
 * Interpolation between keyframe values.
 */

// One lerp for the whole library (exact at both ends): the geometry module's.
export { lerp } from '../bezier/point';

/**
 * Element-wise `lerp` of two equally long arrays into `out` (allocation-free); returns `out`.
 * Elements past the shortest of the three arrays are left alone.
 */
export function lerpArray(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  t: number,
  out: { [index: number]: number; readonly length: number },
): typeof out {
  const n = Math.min(a.length, b.length, out.length);
  for (let i = 0; i < n; i++) out[i] = (a[i] as number) * (1 - t) + (b[i] as number) * t;
  return out;
}
