import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierDerivative } from '../../src/bezier/derivative';
import { bezierBounds, bezierExtrema } from '../../src/bezier/extrema';
import { bezierPoint } from '../../src/bezier/point';
import { gentleS, turn3d } from './curves';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt3 = fc.record({ x: coord, y: coord, z: coord });

describe('bezierExtrema', () => {
  it('the derivative coordinate vanishes at every reported t', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 2, maxLength: 8 }), (c) => {
        const e = bezierExtrema(c);
        const d = bezierDerivative(c);
        const size = Math.max(...d.map((p) => Math.hypot(p.x, p.y, p.z)), 1e-300);
        for (const [axis, ts] of [
          ['x', e.x],
          ['y', e.y],
          ['z', e.z],
        ] as const) {
          for (const t of ts) {
            const v = bezierPoint(d, t)[axis];
            expect(Math.abs(v), `d${axis}/dt = ${v} at t = ${t}`).toBeLessThanOrEqual(1e-9 * size);
          }
        }
      }),
    );
  });

  it('finds the gentle S extrema in closed form', () => {
    // y′(t)/3 = (1−t)²·200 + 2(1−t)t·(−300) + t²·200 = 1000t² − 1000t + 200 → t = (1 ± √0.2)/2.
    const e = bezierExtrema(gentleS);
    expect(e.x).toEqual([]);
    const r = [(1 - Math.sqrt(0.2)) / 2, (1 + Math.sqrt(0.2)) / 2];
    expect(e.y.length).toBe(2);
    e.y.forEach((t, i) => {
      expect(Math.abs(t - r[i])).toBeLessThanOrEqual(1e-15);
    });
    expect(e.values).toEqual(e.y);
  });

  it('avoids cancellation when the quadratic term is tiny (pitfall 11)', () => {
    // x′ ∝ a t² + b t + c with |a| ≪ |b|: the naive formula loses the small root.
    const eps = 1e-9;
    const c = [
      { x: 0, y: 0 },
      { x: 1, y: 0 },
      { x: 2 - 1e6 / 3, y: 0 },
      { x: 3 - 1e6 + eps, y: 1 },
    ];
    const e = bezierExtrema(c);
    const d = bezierDerivative(c);
    for (const t of e.x) expect(Math.abs(bezierPoint(d, t).x)).toBeLessThanOrEqual(1e-9 * 1e6);
    expect(e.x.length).toBe(1);
  });
});

describe('bezierBounds', () => {
  it('contains every sampled point and each face touches the curve', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 1, maxLength: 8 }), (c) => {
        const b = bezierBounds(c);
        const tol = 1e-9 * (1 + Math.max(...c.map((p) => Math.hypot(p.x, p.y, p.z))));
        let touch = [0, 0, 0, 0, 0, 0].map(() => Number.POSITIVE_INFINITY);
        for (let k = 0; k <= 100; k++) {
          const p = bezierPoint(c, k / 100);
          expect(p.x).toBeGreaterThanOrEqual(b.min.x - tol);
          expect(p.y).toBeGreaterThanOrEqual(b.min.y - tol);
          expect(p.z).toBeGreaterThanOrEqual(b.min.z - tol);
          expect(p.x).toBeLessThanOrEqual(b.max.x + tol);
          expect(p.y).toBeLessThanOrEqual(b.max.y + tol);
          expect(p.z).toBeLessThanOrEqual(b.max.z + tol);
          touch = touch.map((v, i) =>
            Math.min(
              v,
              [
                p.x - b.min.x,
                p.y - b.min.y,
                p.z - b.min.z,
                b.max.x - p.x,
                b.max.y - p.y,
                b.max.z - p.z,
              ][i],
            ),
          );
        }
        // Sampling at 1/100 steps gets within a small fraction of the extent of each face.
        const ext = Math.max(b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z);
        for (const v of touch) expect(v).toBeLessThanOrEqual(1e-2 * ext + 2 * tol);
      }),
      { endOnFailure: true },
    );
  });

  it('is exact for a quartic (bezier-js reports y ∈ [0, 0]; the true max is 0.727)', () => {
    const q = [
      { x: 0, y: 0 },
      { x: 1, y: 2 },
      { x: 2, y: -1 },
      { x: 3, y: 2 },
      { x: 4, y: 0 },
    ];
    const b = bezierBounds(q);
    let maxY = Number.NEGATIVE_INFINITY;
    for (let k = 0; k <= 100000; k++) maxY = Math.max(maxY, bezierPoint(q, k / 100000).y);
    expect(b.max.y).toBeGreaterThanOrEqual(maxY);
    expect(b.max.y - maxY).toBeLessThanOrEqual(1e-9);
    expect(Math.abs(b.max.y - 0.727)).toBeLessThanOrEqual(5e-4);
    expect(b.min.x).toBe(0);
    expect(b.max.x).toBe(4);
  });

  it('keeps the dimension', () => {
    const b = bezierBounds(turn3d);
    expect(b.min).toEqual({ x: 0, y: 0, z: 0 });
    expect(b.max.z).toBe(150);
    expect(bezierBounds(gentleS).min.z).toBeUndefined();
  });
});
