/**
 * Arc length of a Bézier curve of any degree to a stated accuracy.
 */
import { typeError } from '../internal/assert';
import { type GaussRule, GL8 } from '../internal/quadrature';
import { type Flat, toFlat } from './flat';
import { speedAt, speedBreaks } from './speed';
import type { AccuracyOptions, Curve, Point } from './types';
import { readAccuracy } from './validate';

/** Default relative accuracy of {@link bezierLength}. */
export const DEFAULT_LENGTH_ACCURACY = 1e-9;

/** ∫ₐᵇ |B′| over segment i of a flat path with a Gauss–Legendre rule. */
export function segmentIntegral(f: Flat, i: number, a: number, b: number, rule: GaussRule): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const ho = f.hoff[i];
  const deg = Math.max(f.deg[i] - 1, 0);
  const { x, w } = rule;
  let s = 0;
  for (let k = 0; k < x.length; k++) s += w[k] * speedAt(f.hod, ho, deg, m + h * x[k]);
  return s * h;
}

function adapt(
  f: Flat,
  i: number,
  a: number,
  b: number,
  whole: number,
  tol: number,
  depth: number,
): number {
  const m = 0.5 * (a + b);
  const left = segmentIntegral(f, i, a, m, GL8);
  const right = segmentIntegral(f, i, m, b, GL8);
  const halves = left + right;
  if (Math.abs(halves - whole) <= tol || depth >= 40) return halves;
  return (
    adapt(f, i, a, m, left, 0.5 * tol, depth + 1) + adapt(f, i, m, b, right, 0.5 * tol, depth + 1)
  );
}

/** Length of segment i of a flat path, error ≤ accuracy × length (relative). */
export function segmentLength(f: Flat, i: number, accuracy: number): number {
  const breaks = speedBreaks(f, i);
  const wholes: number[] = [];
  let rough = 0;
  for (let k = 0; k + 1 < breaks.length; k++) {
    const w = segmentIntegral(f, i, breaks[k], breaks[k + 1], GL8);
    wholes.push(w);
    rough += w;
  }
  if (!(rough > 0)) return 0;
  let total = 0;
  for (let k = 0; k + 1 < breaks.length; k++) {
    const a = breaks[k];
    const b = breaks[k + 1];
    // The estimate |halves − whole| bounds the error of `whole`; `halves` is far more accurate.
    total += adapt(f, i, a, b, wholes[k], 0.5 * accuracy * rough * (b - a), 0);
  }
  return total;
}

/**
 * The arc length ∫₀¹ |B′(t)| dt of a Bézier curve of any degree.
 *
 * Method: the parameter range is cut where the speed is stationary (roots of B′·B″, which include
 * every cusp and collapsed handle, where |B′| has a kink), then each piece is integrated by
 * adaptive 8-point Gauss–Legendre, halving until two halves agree with the whole to the piece's
 * share of the tolerance. Accuracy: |error| ≤ `accuracy` × length, relative (default 1e-9, any
 * finite value > 0; 1e-15 is about the floor of double precision). A curve whose points coincide
 * has length 0. Throws TypeError/RangeError for a bad curve or accuracy.
 */
export function bezierLength<P extends Point>(curve: Curve<P>, options?: AccuracyOptions): number {
  if (!Array.isArray(curve)) typeError('bezierLength', 'curve', 'an array of points', curve);
  const accuracy = readAccuracy('bezierLength', options, DEFAULT_LENGTH_ACCURACY);
  const f = toFlat('bezierLength', 'curve', curve);
  return segmentLength(f, 0, accuracy);
}
