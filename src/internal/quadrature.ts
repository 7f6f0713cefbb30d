/**
 * Gauss–Legendre quadrature rules.
 *
 * The n-point rule integrates polynomials of degree ≤ 2n − 1 exactly: ∫₋₁¹ f ≈ Σ wᵢ·f(xᵢ).
 * Nodes are the roots of the Legendre polynomial Pₙ, found by Newton's method from Tricomi's
 * initial guess cos(π(i − ¼)/(n + ½)); weights wᵢ = 2 / ((1 − xᵢ²)·Pₙ′(xᵢ)²)
 * (Abramowitz & Stegun 25.4.29). Accurate to a few ulps for the n used here (≤ 64).
 */

/** Nodes (ascending, on [−1, 1]) and weights of an n-point Gauss–Legendre rule. */
export interface GaussRule {
  readonly x: Float64Array;
  readonly w: Float64Array;
}

/** Builds the n-point Gauss–Legendre rule (n ≥ 1). */
export function gaussLegendre(n: number): GaussRule {
  const x = new Float64Array(n);
  const w = new Float64Array(n);
  for (let i = 1; i <= n; i++) {
    let r = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    let dp = 1;
    for (let it = 0; it < 100; it++) {
      let p0 = 1;
      let p1 = r;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * r * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n === 1 ? 1 : (n * (r * p1 - p0)) / (r * r - 1);
      const dx = p1 / dp;
      r -= dx;
      if (Math.abs(dx) <= 1e-17) break;
    }
    // Recompute the derivative at the converged node for the weight.
    let p0 = 1;
    let p1 = r;
    for (let k = 2; k <= n; k++) {
      const p2 = ((2 * k - 1) * r * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n === 1 ? 1 : (n * (r * p1 - p0)) / (r * r - 1);
    x[n - i] = r;
    w[n - i] = 2 / ((1 - r * r) * dp * dp);
  }
  return { x, w };
}

/** The 4-point rule (exact to degree 7). */
export const GL4: GaussRule = /*#__PURE__*/ gaussLegendre(4);
/** The 8-point rule (exact to degree 15). */
export const GL8: GaussRule = /*#__PURE__*/ gaussLegendre(8);

/** ∫ₐᵇ f by the given rule. */
export function integrate(f: (t: number) => number, a: number, b: number, rule: GaussRule): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  const { x, w } = rule;
  let s = 0;
  for (let i = 0; i < x.length; i++) s += w[i] * f(m + h * x[i]);
  return s * h;
}
