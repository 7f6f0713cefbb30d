import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { GL4, GL8, gaussLegendre, integrate } from '../../src/internal/quadrature';
import { bernsteinRoots, bernsteinValue, solveQuadratic } from '../../src/internal/roots';

/** Bernstein coefficients of Π (t − rᵢ) on [0, 1] (by expanding in the power basis, small n). */
function fromRoots(roots: readonly number[]): number[] {
  let power = [1];
  for (const r of roots) {
    const next = new Array<number>(power.length + 1).fill(0);
    power.forEach((c, i) => {
      next[i + 1] += c;
      next[i] -= r * c;
    });
    power = next;
  }
  const n = power.length - 1;
  const binom = (a: number, b: number) => {
    let v = 1;
    for (let i = 1; i <= b; i++) v = (v * (a - b + i)) / i;
    return v;
  };
  // b_k = Σ_{i ≤ k} C(k, i)/C(n, i) · a_i
  return [...Array(n + 1).keys()].map((k) => {
    let s = 0;
    for (let i = 0; i <= k; i++) s += (binom(k, i) / binom(n, i)) * power[i];
    return s;
  });
}

describe('solveQuadratic (pitfall 11: cancellation)', () => {
  it('keeps the small root when b² ≫ 4ac', () => {
    const r = solveQuadratic(1, -1e8, 1).sort((a, b) => a - b);
    expect(Math.abs(r[0] - 1e-8) / 1e-8).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(r[1] - 1e8) / 1e8).toBeLessThanOrEqual(1e-15);
  });

  it('degrades to the linear root at a = 0 and reports none for D < 0', () => {
    expect(solveQuadratic(0, 2, -1)).toEqual([0.5]);
    expect(solveQuadratic(1, 0, 1)).toEqual([]);
    expect(solveQuadratic(1, -2, 1)).toEqual([1]);
  });
});

describe('bernsteinRoots', () => {
  it('finds every simple root in [0, 1] of random polynomials', () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.double({ min: 0.001, max: 0.999, noNaN: true }), {
          minLength: 1,
          maxLength: 6,
        }),
        fc.array(fc.double({ min: 1.2, max: 3, noNaN: true }), { maxLength: 2 }),
        (inside, outside) => {
          const sorted = [...inside].sort((a, b) => a - b);
          fc.pre(sorted.every((r, i) => i === 0 || r - sorted[i - 1] > 1e-3));
          const all = [...inside, ...outside];
          const coefficients = fromRoots(all);
          // The solver treats values below its documented noise floor 8ε(n + 1)·max|cᵢ| as 0, so
          // a root is only determined to ±floor / |f′(r)|. Keep the cases where that is ≤ 1e-10
          // (e.g. five roots 1e-3 apart next to 0 have |f| ≈ 1e-15·max|cᵢ| and are not).
          const floor =
            8 * Number.EPSILON * coefficients.length * Math.max(...coefficients.map(Math.abs));
          const slope = (r: number) =>
            Math.abs(all.reduce((p, q) => (q === r ? p : p * (r - q)), 1));
          fc.pre(sorted.every((r) => floor / slope(r) <= 1e-10));
          const found = bernsteinRoots(coefficients);
          expect(found.length).toBe(sorted.length);
          found.forEach((r, i) => {
            expect(Math.abs(r - sorted[i]), `root ${r} vs ${sorted[i]}`).toBeLessThanOrEqual(1e-9);
          });
        },
      ),
    );
  });

  it('reports roots at the ends and handles extreme coefficient ranges', () => {
    expect(bernsteinRoots([0, 1, 2])).toEqual([0]);
    expect(bernsteinRoots([2, 1, 0])).toEqual([1]);
    const r = bernsteinRoots([5e-324, -7, 7, 0]);
    expect(r.length).toBe(3);
    expect(r[0]).toBeLessThanOrEqual(1e-15);
    expect(Math.abs(r[1] - 0.5)).toBeLessThanOrEqual(1e-15);
    expect(r[2]).toBe(1);
    const tiny = bernsteinRoots([1.5e-121, 4e-5, -4e-5, 6.9e-182, -6.9e-182]);
    expect(
      tiny.some(
        (t) =>
          Math.abs(bernsteinValue([1.5e-121, 4e-5, -4e-5, 6.9e-182, -6.9e-182], t)) < 1e-20 &&
          t > 0.3 &&
          t < 0.5,
      ),
    ).toBe(true);
  });

  it('returns nothing for the zero polynomial and for polynomials without roots', () => {
    expect(bernsteinRoots([0, 0, 0])).toEqual([]);
    expect(bernsteinRoots([1, 2, 3, 1])).toEqual([]);
  });
});

describe('Gauss–Legendre quadrature', () => {
  it('is exact to degree 2n − 1 and symmetric', () => {
    for (const n of [1, 2, 4, 8, 16]) {
      const rule = gaussLegendre(n);
      let w = 0;
      for (let i = 0; i < n; i++) w += rule.w[i];
      expect(Math.abs(w - 2)).toBeLessThanOrEqual(1e-14);
      for (let k = 0; k <= 2 * n - 1; k++) {
        const exact = (1 - (-1) ** (k + 1)) / (k + 1);
        const got = integrate((x) => x ** k, -1, 1, rule);
        expect(Math.abs(got - exact), `n=${n}, x^${k}: ${got} vs ${exact}`).toBeLessThanOrEqual(
          1e-14,
        );
      }
    }
    expect(GL4.x.length).toBe(4);
    expect(GL8.x.length).toBe(8);
    expect(Math.abs(GL4.x[3] - 0.8611363115940526)).toBeLessThanOrEqual(1e-16);
    expect(Math.abs(GL4.w[3] - 0.3478548451374538)).toBeLessThanOrEqual(1e-16);
  });
});
