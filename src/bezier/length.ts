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
  const ho = f.hoff[i];
  const m = Math.max(f.deg[i] - 1, 0);
  const mean = segmentIntegral(f, i, 0, 1, GL8);
  if (!(mean > 0)) return 0;
  const all = speedBoundedBelow(f, i, NEAR_ZERO * mean) ? NO_BREAKS : speedBreaks(f, i);
  // Only speed minima near zero put a kink (or a sharp bend) into |B′|: cut there; elsewhere the
  // integrand is smooth and one adaptive piece is cheaper.
  const breaks = [0];
  for (let k = 1; k + 1 < all.length; k++) {
    if (speedAt(f.hod, ho, m, all[k]) <= NEAR_ZERO * mean) breaks.push(all[k]);
  }
  breaks.push(1);
  let total = 0;
  for (let k = 0; k + 1 < breaks.length; k++) {
    const a = breaks[k];
    const b = breaks[k + 1];
    const whole = breaks.length === 2 ? mean : segmentIntegral(f, i, a, b, GL8);
    // The estimate |halves − whole| bounds the error of `whole`; `halves` is far more accurate.
    total += adapt(f, i, a, b, whole, 0.5 * accuracy * mean * (b - a), 0);
  }
  return total;
}

/** A stationary speed below this fraction of the mean speed is cut at (cusps, near-cusps). */
const NEAR_ZERO = 0.05;
const NO_BREAKS: readonly number[] = [0, 1];

/**
 * Cheap proof that |B′| ≥ bound on [0, 1]: B′(t) is a convex combination of the hodograph's
 * control points Qⱼ, so if every Qⱼ·e ≥ bound for the unit vector e along ΣQⱼ, then so is
 * B′(t)·e ≤ |B′(t)|. (When it fails, the stationary points are located exactly.)
 */
function speedBoundedBelow(f: Flat, i: number, bound: number): boolean {
  const h = f.hod;
  const o = f.hoff[i];
  const n = Math.max(f.deg[i], 1);
  let ex = 0;
  let ey = 0;
  let ez = 0;
  for (let j = 0; j < n; j++) {
    ex += h[o + 3 * j];
    ey += h[o + 3 * j + 1];
    ez += h[o + 3 * j + 2];
  }
  const len = Math.sqrt(ex * ex + ey * ey + ez * ez);
  if (!(len > 0)) return false;
  for (let j = 0; j < n; j++) {
    const d = (h[o + 3 * j] * ex + h[o + 3 * j + 1] * ey + h[o + 3 * j + 2] * ez) / len;
    if (!(d >= bound)) return false;
  }
  return true;
}

/**
 * The arc length ∫₀¹ |B′(t)| dt of a Bézier curve of any degree.
 *
 * Method: the parameter range is cut where the speed has a minimum near zero (roots of B′·B″ with
 * |B′| ≤ 5 % of its mean: every cusp, where |B′| has a kink, and near-cusp), then each piece is integrated by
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
