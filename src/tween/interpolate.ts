/**
 * Interpolation between keyframe values.
 */

/**
 * Linear interpolation `a·(1 − t) + b·t`: exactly `a` at t = 0 and exactly `b` at t = 1 (the
 * form `a + (b − a)·t` can miss `b` by an ulp); any real t extrapolates along the line.
 */
export function lerp(a: number, b: number, t: number): number {
  return a * (1 - t) + b * t;
}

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
