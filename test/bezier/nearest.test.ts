import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRom } from '../../src/bezier/catmull-rom';
import { bezierNearest, nearest } from '../../src/bezier/nearest';
import { bezierPoint } from '../../src/bezier/point';
import type { Point3 } from '../../src/bezier/types';
import { road, turn3d } from './curves';
import { refPoint, toVecs } from './reference';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt2 = fc.record({ x: coord, y: coord });
const pt3 = fc.record({ x: coord, y: coord, z: coord });

/** Dense brute force: 4000 samples, then golden-section refinement around the best 3. */
function brute(P: readonly (readonly number[])[], q: readonly number[]): number {
  const d2 = (t: number) => refPoint(P, t).reduce((s, v, k) => s + (v - q[k]) ** 2, 0);
  const N = 4000;
  const samples = [...Array(N + 1).keys()].map((k) => ({ t: k / N, d: d2(k / N) }));
  const best = [...samples].sort((a, b) => a.d - b.d).slice(0, 3);
  let out = Number.POSITIVE_INFINITY;
  for (const s of best) {
    let a = Math.max(0, s.t - 1 / N);
    let b = Math.min(1, s.t + 1 / N);
    const g = (Math.sqrt(5) - 1) / 2;
    for (let i = 0; i < 100; i++) {
      const c = b - g * (b - a);
      const d = a + g * (b - a);
      if (d2(c) < d2(d)) b = d;
      else a = c;
    }
    out = Math.min(out, d2((a + b) / 2), s.d);
  }
  return out;
}

describe('bezierNearest', () => {
  it('equals a dense brute-force search on random 2D and 3D curves (far and near points)', () => {
    fc.assert(
      fc.property(
        fc.array(pt2, { minLength: 2, maxLength: 6 }),
        pt2,
        fc.constantFrom(1, 10),
        (c, p, far) => {
          const q = { x: p.x * far, y: p.y * far };
          const r = bezierNearest(c, q);
          const b = brute(toVecs(c), [q.x, q.y]);
          const scale = 1 + b;
          expect(r.distanceSq - b, `nearest ${r.distanceSq} vs brute ${b}`).toBeLessThanOrEqual(
            1e-9 * scale,
          );
        },
      ),
      { numRuns: 60 },
    );
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 2, maxLength: 5 }), pt3, (c, q) => {
        const r = bezierNearest(c, q);
        const b = brute(toVecs(c), [q.x, q.y, q.z]);
        expect(r.distanceSq - b, `nearest ${r.distanceSq} vs brute ${b}`).toBeLessThanOrEqual(
          1e-9 * (1 + b),
        );
        // The reported point is the curve point at t, at the reported distance.
        const p = bezierPoint(c, r.t);
        expect(Math.hypot(p.x - r.point.x, p.y - r.point.y, p.z - r.point.z)).toBeLessThanOrEqual(
          1e-9,
        );
      }),
      { numRuns: 40 },
    );
  });

  it('finds points on the curve at distance 0 (to rounding)', () => {
    fc.assert(
      fc.property(
        fc.array(pt3, { minLength: 2, maxLength: 5 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (c, t) => {
          const on = bezierPoint(c, t);
          const r = bezierNearest(c, on);
          const size = Math.max(...c.map((p) => Math.hypot(p.x, p.y, p.z)), 1);
          expect(r.distanceSq).toBeLessThanOrEqual(1e-18 * size * size);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('uses the 3D distance on 3D curves (bezier-js reports d = 25 at t = 0.5; exact is t ≈ 0.81)', () => {
    const r = bezierNearest(turn3d, { x: 50, y: 50, z: 150 });
    const b = brute(toVecs(turn3d), [50, 50, 150]);
    expect(Math.abs(r.distanceSq - b)).toBeLessThanOrEqual(1e-9 * b);
    expect(r.t).toBeGreaterThan(0.75);
    expect(Math.abs(Math.sqrt(r.distanceSq) - 49.7)).toBeLessThanOrEqual(0.1);
  });

  it('rejects bad input', () => {
    expect(() => bezierNearest(turn3d, { x: 0, y: 0 } as never)).toThrow(
      /bezierNearest: p must be a 3D point/,
    );
    expect(() => bezierNearest(turn3d, { x: 0, y: 0, z: 0 }, { accuracy: 0 })).toThrow(RangeError);
  });
});

describe('nearest on a path', () => {
  const pts = road();
  const p = catmullRom<Point3>(pts, { alpha: 0.5 });

  it('equals the minimum over every segment, with and without a hint', () => {
    const rnd = fc.sample(pt3, { numRuns: 30, seed: 3 });
    for (const r of rnd) {
      const q = { x: r.x * 20 + 1500, y: r.y, z: r.z * 20 };
      let best = Number.POSITIVE_INFINITY;
      for (const s of p.segments) best = Math.min(best, bezierNearest(s, q).distanceSq);
      const a = nearest(p, q);
      const b = nearest(p, q, { hint: 17 });
      expect(a.distanceSq).toBe(best);
      expect(b.distanceSq).toBe(best);
      expect(b.segment).toBe(a.segment);
      expect(b.t).toBe(a.t);
    }
  });

  it('rejects a bad hint and a bare curve', () => {
    expect(() => nearest(p, { x: 0, y: 0, z: 0 }, { hint: 99 })).toThrow(
      /nearest: options\.hint must be an integer in \[0, 48\], got 99/,
    );
    expect(() => nearest(turn3d as never, { x: 0, y: 0, z: 0 })).toThrow(TypeError);
  });
});
