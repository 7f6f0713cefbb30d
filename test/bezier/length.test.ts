import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierLength } from '../../src/bezier/length';
import { bezierElevate } from '../../src/bezier/split';
import type { Point } from '../../src/bezier/types';
import { collapsed, cusp, gentleS, hairpin, quarter, turn3d } from './curves';
import { reference, toVecs } from './reference';

type V3 = readonly [number, number, number];
const add = (p: V3, q: V3, f: number): V3 => [p[0] + f * q[0], p[1] + f * q[1], p[2] + f * q[2]];

/**
 * Cubics that are hard for adaptive quadrature, from bounded integers only (so a run is cheap and
 * shrinking is short): a near-cusp (the hodograph (t − t₀)(U + V·t) plus e·W), a nearly collapsed
 * handle, a handle nearly collapsed twice (P₀ ≈ P₁ ≈ P₂), a turn back to near the start, and
 * plain random cubics; e = 10⁻ᵏ, k = 1 … 13; 2D or 3D; optionally scaled by 2^±600.
 */
const coord = fc.integer({ min: -1000, max: 1000 });
const vec = fc.tuple(coord, coord, coord);
const small = fc.integer({ min: 1, max: 13 }).map((k) => 10 ** -k);
const hardCubic = fc
  .tuple(
    fc.oneof(
      fc
        .tuple(fc.integer({ min: 0, max: 1000 }), vec, vec, vec, vec, small)
        .map(([k, u, v, w, p0, e]): V3[] => {
          const t0 = k / 1000;
          const q = (t: number): V3 =>
            add([0, 0, 0], add(add([0, 0, 0], u, t - t0), v, (t - t0) * t), 1).map(
              (c, i) => c + e * w[i],
            ) as unknown as V3;
          // Bernstein control points of the quadratic hodograph from q(0), q(½), q(1).
          const a = q(0);
          const c = q(1);
          const b = q(0.5).map((m, i) => 2 * m - 0.5 * (a[i] + c[i])) as unknown as V3;
          const p1 = add(p0, a, 1 / 3);
          const p2 = add(p1, b, 1 / 3);
          return [p0, p1, p2, add(p2, c, 1 / 3)];
        }),
      fc
        .tuple(vec, vec, vec, vec, small)
        .map(([p0, d, p2, p3, e]): V3[] => [p0, add(p0, d, e), p2, p3]),
      fc
        .tuple(vec, vec, vec, vec, small, fc.integer({ min: 0, max: 3 }))
        .map(([p0, d, d2, p3, e, k]): V3[] => [p0, add(p0, d, e), add(p0, d2, e * 10 ** -k), p3]),
      fc
        .tuple(vec, vec, vec, vec, small)
        .map(([p0, a, d, d3, e]): V3[] => [p0, a, add(a, d, e), add(p0, d3, e)]),
      fc.tuple(vec, vec, vec, vec),
    ),
    fc.boolean(),
    fc.oneof(fc.constant(0), fc.integer({ min: -600, max: 600 })),
  )
  .map(([c, is3d, k]): Point[] =>
    c.map(([x, y, z]) => {
      const f = 2 ** k;
      return is3d ? { x: x * f, y: y * f, z: z * f } : { x: x * f, y: y * f };
    }),
  );

/** Closed form of the parabola y = x² from x = a to b: ∫√(1 + 4x²) dx. */
function parabolaLength(a: number, b: number): number {
  const F = (x: number) => (x * Math.sqrt(1 + 4 * x * x)) / 2 + Math.asinh(2 * x) / 4;
  return F(b) - F(a);
}

const accuracies = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11];

describe('bezierLength', () => {
  it('is exact for lines (any degree, uneven handles)', () => {
    const line = [
      { x: 0, y: 0 },
      { x: 30, y: 40 },
      { x: 31, y: 41.333333333333336 },
      { x: 60, y: 80 },
    ];
    for (const accuracy of accuracies) {
      const L = bezierLength(line, { accuracy });
      expect(Math.abs(L - 100), `line length ${L} at accuracy ${accuracy}`).toBeLessThanOrEqual(
        accuracy * 100,
      );
    }
  });

  it('matches the parabola closed form at every accuracy from 1e-2 to 1e-11', () => {
    // y = x² on [−1, 2] as a quadratic Bézier: P0 = (−1, 1), P1 = (0.5, −2), P2 = (2, 4).
    const q = [
      { x: -1, y: 1 },
      { x: 0.5, y: -2 },
      { x: 2, y: 4 },
    ];
    const exact = parabolaLength(-1, 2);
    for (const accuracy of accuracies) {
      const L = bezierLength(q, { accuracy });
      const err = Math.abs(L - exact);
      expect(
        err,
        `parabola: ${L} vs ${exact}, err ${err}, accuracy ${accuracy}`,
      ).toBeLessThanOrEqual(accuracy * exact);
    }
  });

  it('is within accuracy of the high-precision reference (cusp and collapsed handle included)', () => {
    for (const c of [gentleS, hairpin, cusp, collapsed, quarter, turn3d]) {
      const ref = reference(toVecs(c)).L;
      for (const accuracy of accuracies) {
        const L = bezierLength<Point>(c, { accuracy });
        const err = Math.abs(L - ref);
        expect(err, `length ${L} vs ${ref}, err ${err}, accuracy ${accuracy}`).toBeLessThanOrEqual(
          accuracy * ref,
        );
      }
    }
  });

  it('is within accuracy of the reference on hard random cubics, at every accuracy, and elevated', () => {
    // Fixed seed, bounded runs and values, no shrinking: a failure reports its curve at once.
    fc.assert(
      fc.property(hardCubic, (c) => {
        const ref = reference(toVecs(c)).L;
        for (const accuracy of accuracies) {
          const L = bezierLength<Point>(c, { accuracy });
          const err = Math.abs(L - ref);
          if (!(err <= accuracy * ref)) {
            throw new Error(`length ${L} vs ${ref}, err ${err}, accuracy ${accuracy}`);
          }
        }
        // The same curve as a quartic takes the general path (a cubic usually the fast one).
        const L4 = bezierLength<Point>(bezierElevate(c), { accuracy: 1e-9 });
        expect(Math.abs(L4 - ref), `quartic ${L4} vs ${ref}`).toBeLessThanOrEqual(1e-9 * ref);
      }),
      { seed: 20261213, numRuns: 60, endOnFailure: true },
    );
  });

  it('regressions: near-cusps, nearly collapsed handles and subnormal coordinates', () => {
    // Found by a random-cubic property over doubles in ±1000 (13 Dec): the first three lost 1.4–4.8
    // accuracies (the halves test fooled by a bend narrower than the nodes), the last one 5e-4
    // relative (squared speeds in subnormals) and took the old reference seconds.
    const cases: Point[][] = [
      [
        { x: 1.2529461876246774e-106, y: -1.8740719618187953e-37 },
        { x: 7e-323, y: -7e-323 },
        { x: 999.9999999999991, y: -1.4972498567070625e-241 },
        { x: 2.1426116586131046e-185, y: 0.031067508882932342 },
      ],
      [
        { x: -8.690631537754741e-86, y: 4e-323 },
        { x: -6.493403641027224e-108, y: -6.711679215131847e-202 },
        { x: -0.5793160417926316, y: -2.5e-323 },
        { x: -8.4e-323, y: 999.9999999999985 },
      ],
      [
        { x: -1.1241205205911195e-224, y: -5.915624395021384e-94 },
        { x: -1.8363320734261796e-82, y: 4e-323 },
        { x: 7.926444693733559e-134, y: 0 },
        { x: -5.951112332137625e-102, y: 1.2850677676746036e-76 },
      ],
      [
        { x: 2.7408378627669495e-283, y: -8.4e-323 },
        { x: 9e-323, y: 1.5e-323 },
        { x: -2.586802152633791e-249, y: -3.508467750285912e-161 },
        { x: -7.114774289792036e-218, y: -4.0371215954863804e-231 },
      ],
    ];
    for (const c of cases) {
      const ref = reference(toVecs(c)).L;
      for (const accuracy of accuracies) {
        const L = bezierLength(c, { accuracy });
        const err = Math.abs(L - ref);
        expect(err, `length ${L} vs ${ref}, err ${err}, accuracy ${accuracy}`).toBeLessThanOrEqual(
          accuracy * ref,
        );
      }
    }
  });

  it('handles degree 7 and a near-cusp', () => {
    const c = [
      { x: 0, y: 0 },
      { x: 50, y: 90 },
      { x: 100, y: -40 },
      { x: 60, y: 60 },
      { x: 170, y: 10 },
      { x: 120, y: 120 },
      { x: 220, y: 0 },
      { x: 300, y: 50 },
    ];
    const near = [
      { x: 0, y: 0 },
      { x: 100, y: 100 },
      { x: 0, y: 100 + 1e-6 },
      { x: 100, y: 0 },
    ];
    for (const k of [c, near]) {
      const ref = reference(toVecs(k)).L;
      const L = bezierLength(k, { accuracy: 1e-10 });
      expect(Math.abs(L - ref), `${L} vs ${ref}`).toBeLessThanOrEqual(1e-10 * ref);
    }
  });

  it('is 0 for a single point or a curve of coincident points', () => {
    expect(bezierLength([{ x: 1, y: 2 }])).toBe(0);
    const p = { x: 1, y: 2, z: 3 };
    expect(bezierLength([p, p, p, p])).toBe(0);
  });

  it('scales exactly with the curve (1e10, 1e-10 and 2^±1000)', () => {
    const L = bezierLength(gentleS);
    for (const f of [1e10, 1e-10, 2 ** 1000, 2 ** -1000]) {
      const s = bezierLength(gentleS.map((p) => ({ x: p.x * f, y: p.y * f })));
      expect(Math.abs(s / f - L)).toBeLessThanOrEqual(1e-12 * L);
    }
  });

  it('rejects bad input', () => {
    expect(() => bezierLength(gentleS, { accuracy: -1 })).toThrow(
      /bezierLength: options\.accuracy must be a finite number greater than 0, got -1/,
    );
    expect(() => bezierLength({ segments: [] } as never)).toThrow(TypeError);
    expect(() =>
      bezierLength([
        { x: 0, y: 0 },
        { x: 0, y: 0, z: 1 },
      ] as never),
    ).toThrow(/mixed/);
  });
});
