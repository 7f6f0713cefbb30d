import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierDerivative } from '../../src/bezier/derivative';
import { hermite } from '../../src/bezier/hermite';
import { bezierPoint } from '../../src/bezier/point';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt3 = fc.record({ x: coord, y: coord, z: coord });

describe('hermite', () => {
  it('interpolates points with the given derivatives at both ends of every segment', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(pt3, pt3), { minLength: 2, maxLength: 8 }), (pairs) => {
        const pts = pairs.map((p) => p[0]);
        const tans = pairs.map((p) => p[1]);
        const h = hermite(pts, tans);
        h.segments.forEach((s, i) => {
          expect(s[0]).toEqual(pts[i]);
          expect(s[3]).toEqual(pts[i + 1]);
          const d = bezierDerivative(s);
          const d0 = bezierPoint(d, 0);
          const d1 = bezierPoint(d, 1);
          const e0 = Math.hypot(d0.x - tans[i].x, d0.y - tans[i].y, d0.z - tans[i].z);
          const e1 = Math.hypot(d1.x - tans[i + 1].x, d1.y - tans[i + 1].y, d1.z - tans[i + 1].z);
          expect(e0 + e1).toBeLessThanOrEqual(1e-12);
        });
      }),
    );
  });

  it('closes a loop and rejects mismatched tangents', () => {
    const pts = [
      { x: 0, y: 0 },
      { x: 10, y: 0 },
      { x: 5, y: 8 },
    ];
    const tans = [
      { x: 5, y: -5 },
      { x: 0, y: 10 },
      { x: -10, y: 0 },
    ];
    const h = hermite(pts, tans, { closed: true });
    expect(h.segments.length).toBe(3);
    expect(h.segments[2][3]).toEqual(pts[0]);
    expect(() => hermite(pts, tans.slice(0, 2))).toThrow(
      /hermite: tangents must be an array of 3 tangents/,
    );
    expect(() =>
      hermite(pts, [
        { x: 0, y: 0, z: 0 },
        { x: 0, y: 0, z: 0 },
        { x: 0, y: 0, z: 0 },
      ] as never),
    ).toThrow(/2D vectors/);
  });
});
