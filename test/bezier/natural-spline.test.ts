import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { continuity } from '../../src/bezier/continuity';
import { naturalSpline } from '../../src/bezier/natural-spline';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt2 = fc.record({ x: coord, y: coord });
const pt3 = fc.record({ x: coord, y: coord, z: coord });

/** First and second derivatives of a cubic at t = 0 and 1, computed here independently. */
function ends(s: readonly { x: number; y: number; z?: number }[]) {
  const v = s.map((p) => [p.x, p.y, p.z ?? 0]);
  const d = (a: number[], b: number[]) => a.map((x, k) => x - b[k]);
  return {
    d1start: d(v[1], v[0]).map((x) => 3 * x),
    d1end: d(v[3], v[2]).map((x) => 3 * x),
    d2start: d(d(v[2], v[1]), d(v[1], v[0])).map((x) => 6 * x),
    d2end: d(d(v[3], v[2]), d(v[2], v[1])).map((x) => 6 * x),
  };
}
const gap = (a: number[], b: number[]) => Math.hypot(...a.map((x, k) => x - b[k]));

describe('naturalSpline', () => {
  it('passes through its points and is C2 at every join (open and closed)', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 3, maxLength: 12 }), fc.boolean(), (pts, closed) => {
        const p = naturalSpline(pts, { closed });
        const n = pts.length;
        expect(p.segments.length).toBe(closed ? n : n - 1);
        p.segments.forEach((s, i) => {
          expect(s[0]).toEqual(pts[i]);
          expect(s[3]).toEqual(pts[(i + 1) % n]);
        });
        const size = Math.max(...pts.map((q) => Math.hypot(q.x, q.y, q.z)), 1);
        const joins = closed ? n : n - 2;
        for (let j = 0; j < joins; j++) {
          const a = ends(p.segments[j]);
          const b = ends(p.segments[(j + 1) % p.segments.length]);
          expect(gap(a.d1end, b.d1start), 'C1 gap').toBeLessThanOrEqual(1e-10 * size);
          expect(gap(a.d2end, b.d2start), 'C2 gap').toBeLessThanOrEqual(1e-9 * size);
        }
      }),
    );
  });

  it('has zero second derivative at the ends of an open spline', () => {
    fc.assert(
      fc.property(fc.array(pt2, { minLength: 2, maxLength: 10 }), (pts) => {
        const p = naturalSpline(pts);
        const size = Math.max(...pts.map((q) => Math.hypot(q.x, q.y)), 1);
        expect(gap(ends(p.segments[0]).d2start, [0, 0, 0])).toBeLessThanOrEqual(1e-9 * size);
        expect(gap(ends(p.segments[p.segments.length - 1]).d2end, [0, 0, 0])).toBeLessThanOrEqual(
          1e-9 * size,
        );
      }),
    );
  });

  it('reports C2 joins through continuity()', () => {
    const p = naturalSpline([
      { x: 0, y: 0 },
      { x: 10, y: 30 },
      { x: 40, y: 20 },
      { x: 60, y: 60 },
    ]);
    expect(continuity(p).map((j) => j.level)).toEqual(['C2', 'C2']);
    // Two points: a straight line with handles at thirds.
    const line = naturalSpline([
      { x: 0, y: 0 },
      { x: 30, y: 0 },
    ]);
    expect(line.segments[0]).toEqual([
      { x: 0, y: 0 },
      { x: 10, y: 0 },
      { x: 20, y: 0 },
      { x: 30, y: 0 },
    ]);
  });

  it('rejects too few points', () => {
    expect(() => naturalSpline([{ x: 0, y: 0 }])).toThrow(
      /naturalSpline: points must be an array of at least 2 points/,
    );
    expect(() =>
      naturalSpline(
        [
          { x: 0, y: 0 },
          { x: 1, y: 1 },
        ],
        { closed: true },
      ),
    ).toThrow(RangeError);
  });
});
