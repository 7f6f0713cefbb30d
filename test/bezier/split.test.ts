import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierPoint } from '../../src/bezier/point';
import { bezierElevate, bezierSplit, bezierSubsegment } from '../../src/bezier/split';
import { gentleS } from './curves';
import { refPoint, toVecs } from './reference';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt3 = fc.record({ x: coord, y: coord, z: coord });
const curve = fc.array(pt3, { minLength: 1, maxLength: 8 });
const unitT = fc.double({ min: 0, max: 1, noNaN: true });
const dist = (a: { x: number; y: number; z?: number }, b: number[]) =>
  Math.hypot(a.x - b[0], a.y - b[1], (a.z ?? 0) - (b[2] ?? 0));

describe('bezierSplit', () => {
  it('halves reproduce the curve, for any degree', () => {
    fc.assert(
      fc.property(curve, unitT, unitT, (c, t, u) => {
        const [left, right] = bezierSplit(c, t);
        expect(left.length).toBe(c.length);
        expect(right.length).toBe(c.length);
        const ref = toVecs(c);
        expect(dist(bezierPoint(left, u), refPoint(ref, t * u))).toBeLessThanOrEqual(1e-9);
        expect(dist(bezierPoint(right, u), refPoint(ref, t + (1 - t) * u))).toBeLessThanOrEqual(
          1e-9,
        );
      }),
    );
  });

  it('keeps the ends exact and shares the split point', () => {
    fc.assert(
      fc.property(curve, unitT, (c, t) => {
        const [left, right] = bezierSplit(c, t);
        expect(left[0]).toEqual(c[0]);
        expect(right[right.length - 1]).toEqual(c[c.length - 1]);
        expect(left[left.length - 1]).toEqual(right[0]);
      }),
    );
  });

  it('splits a quartic into quartics (bezier-js returns a cubic with the wrong end point)', () => {
    const q = [
      { x: 0, y: 0 },
      { x: 1, y: 2 },
      { x: 2, y: -1 },
      { x: 3, y: 2 },
      { x: 4, y: 0 },
    ];
    const [left] = bezierSplit(q, 0.5);
    expect(left.length).toBe(5);
    expect(left[4]).toEqual({ x: 2, y: 0.625 });
  });

  it('does not alias input points and rejects bad t', () => {
    const [left] = bezierSplit(gentleS, 0.5);
    expect(left[0]).not.toBe(gentleS[0]);
    expect(() => bezierSplit(gentleS, -0.1)).toThrow(
      /bezierSplit: t must be a number in \[0, 1\], got -0.1/,
    );
  });
});

describe('bezierSubsegment', () => {
  it('traces the curve between t0 and t1 (reversed when t0 > t1)', () => {
    fc.assert(
      fc.property(curve, unitT, unitT, unitT, (c, a, b, u) => {
        const s = bezierSubsegment(c, a, b);
        expect(dist(bezierPoint(s, u), refPoint(toVecs(c), a + (b - a) * u))).toBeLessThanOrEqual(
          1e-9,
        );
      }),
    );
  });

  it('a subsegment of a subsegment is the composed subsegment', () => {
    fc.assert(
      fc.property(curve, unitT, unitT, unitT, unitT, (c, a, b, u, v) => {
        const once = bezierSubsegment(bezierSubsegment(c, a, b), u, v);
        const direct = bezierSubsegment(c, a + (b - a) * u, a + (b - a) * v);
        once.forEach((p, i) => {
          const q = direct[i];
          expect(Math.hypot(p.x - q.x, p.y - q.y, p.z - q.z)).toBeLessThanOrEqual(1e-9);
        });
      }),
    );
  });

  it('matches split for [0, t] and [t, 1]', () => {
    const [l, r] = bezierSplit(gentleS, 0.3);
    const a = bezierSubsegment(gentleS, 0, 0.3);
    const b = bezierSubsegment(gentleS, 0.3, 1);
    a.forEach((p, i) => {
      expect(Math.hypot(p.x - l[i].x, p.y - l[i].y)).toBeLessThanOrEqual(1e-12);
    });
    b.forEach((p, i) => {
      expect(Math.hypot(p.x - r[i].x, p.y - r[i].y)).toBeLessThanOrEqual(1e-12);
    });
  });
});

describe('bezierElevate', () => {
  it('raises the degree without changing the curve', () => {
    fc.assert(
      fc.property(curve, unitT, fc.integer({ min: 0, max: 3 }), (c, t, k) => {
        const e = bezierElevate(c, k);
        expect(e.length).toBe(c.length + k);
        expect(e[0]).toEqual(c[0]);
        expect(e[e.length - 1]).toEqual(c[c.length - 1]);
        expect(dist(bezierPoint(e, t), refPoint(toVecs(c), t))).toBeLessThanOrEqual(1e-9);
      }),
    );
  });

  it('rejects a bad count', () => {
    expect(() => bezierElevate(gentleS, 1.5)).toThrow(
      /bezierElevate: times must be an integer ≥ 0, got 1.5/,
    );
  });
});
