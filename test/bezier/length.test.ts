import { describe, expect, it } from 'vitest';
import { bezierLength } from '../../src/bezier/length';
import type { Point } from '../../src/bezier/types';
import { collapsed, cusp, gentleS, hairpin, quarter, turn3d } from './curves';
import { reference, toVecs } from './reference';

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

  it('scales exactly with the curve (1e10 and 1e-10)', () => {
    const L = bezierLength(gentleS);
    for (const f of [1e10, 1e-10]) {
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
