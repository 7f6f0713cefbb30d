/**
 * Natural cubic splines (C2) through points, as cubic Bézier paths.
 */
import { path } from './path';
import type { BezierPath, Cubic, Point } from './types';
import { curveDimension, makePoint } from './validate';

/** Options of {@link naturalSpline}. */
export interface NaturalSplineOptions {
  /** Periodic spline through the points and back to the first (default false). */
  readonly closed?: boolean;
}

/**
 * Solves the tridiagonal system a·x[i−1] + b[i]·x[i] + c·x[i+1] = r[i] (a = c = 1) by the Thomas
 * algorithm; b and r are overwritten.
 */
function thomas(b: number[], r: number[]): number[] {
  const n = b.length;
  for (let i = 1; i < n; i++) {
    const w = 1 / b[i - 1];
    b[i] -= w;
    r[i] -= w * r[i - 1];
  }
  const x = new Array<number>(n);
  x[n - 1] = r[n - 1] / b[n - 1];
  for (let i = n - 2; i >= 0; i--) x[i] = (r[i] - x[i + 1]) / b[i];
  return x;
}

/** Solves the cyclic system x[i−1] + 4x[i] + x[i+1] = r[i] (indices mod n) by Sherman–Morrison. */
function cyclic(r: number[]): number[] {
  const n = r.length;
  // A = B + u·vᵀ with u = (γ, 0, …, 0, 1), v = (1, 0, …, 0, 1/γ), γ = −4 (Numerical Recipes §2.7).
  const gamma = -4;
  const diag = () => {
    const b = new Array<number>(n).fill(4);
    b[0] = 4 - gamma;
    b[n - 1] = 4 - 1 / gamma;
    return b;
  };
  const x = thomas(diag(), r.slice());
  const u = new Array<number>(n).fill(0);
  u[0] = gamma;
  u[n - 1] = 1;
  const z = thomas(diag(), u);
  const fact = (x[0] + x[n - 1] / gamma) / (1 + z[0] + z[n - 1] / gamma);
  return x.map((v, i) => v - fact * z[i]);
}

/**
 * The natural cubic spline through `points` (uniform parameter, one unit per segment) as a path of
 * cubic Bézier segments: C2 at every interior knot, with zero second derivative at the two ends
 * (open), or periodic and C2 everywhere (closed). The knot derivatives Dᵢ solve
 *   2D₀ + D₁ = 3(P₁ − P₀),  Dᵢ₋₁ + 4Dᵢ + Dᵢ₊₁ = 3(Pᵢ₊₁ − Pᵢ₋₁),  Dₙ₋₂ + 2Dₙ₋₁ = 3(Pₙ₋₁ − Pₙ₋₂)
 * (Thomas algorithm; the closed system is cyclic, solved by Sherman–Morrison), and segment i has
 * handles Pᵢ + Dᵢ/3 and Pᵢ₊₁ − Dᵢ₊₁/3. Knots are `mirrored`. At least 2 points (3 when closed).
 * Throws TypeError/RangeError otherwise.
 */
export function naturalSpline<P extends Point>(
  points: readonly P[],
  options: NaturalSplineOptions = {},
): BezierPath<P> {
  const fn = 'naturalSpline';
  const closed = options.closed === true;
  const dim = curveDimension(fn, 'points', points, closed ? 3 : 2);
  const n = points.length;
  const coords = [points.map((p) => p.x), points.map((p) => p.y), points.map((p) => p.z ?? 0)];
  const D = coords.map((c) => {
    if (closed) return cyclic(c.map((_, i) => 3 * (c[(i + 1) % n] - c[(i - 1 + n) % n])));
    const b = new Array<number>(n).fill(4);
    b[0] = 2;
    b[n - 1] = 2;
    const r = c.map((_, i) =>
      i === 0
        ? 3 * (c[1] - c[0])
        : i === n - 1
          ? 3 * (c[n - 1] - c[n - 2])
          : 3 * (c[i + 1] - c[i - 1]),
    );
    return thomas(b, r);
  });
  const knots = points.map((p) => makePoint<P>(dim, p.x, p.y, p.z ?? 0));
  const count = closed ? n : n - 1;
  const segments: Cubic<P>[] = [];
  for (let i = 0; i < count; i++) {
    const j = (i + 1) % n;
    const h = (k: number, s: number) =>
      makePoint<P>(
        dim,
        coords[0][k] + (s * D[0][k]) / 3,
        coords[1][k] + (s * D[1][k]) / 3,
        coords[2][k] + (s * D[2][k]) / 3,
      );
    segments.push([knots[i], h(i, 1), h(j, -1), knots[j]]);
  }
  return path(segments, { closed, modes: 'mirrored' });
}
