import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bernstein, bezierPoint, lerp, lerpPoint } from '../../src/bezier/point';
import type { Point2, Point3 } from '../../src/bezier/types';
import { gentleS, turn3d } from './curves';
import { refPoint, toVecs } from './reference';

const coord = fc.double({ min: -1e3, max: 1e3, noNaN: true, noDefaultInfinity: true });
const pt2 = fc.record({ x: coord, y: coord });
const pt3 = fc.record({ x: coord, y: coord, z: coord });
const unitT = fc.double({ min: 0, max: 1, noNaN: true });

describe('lerp / lerpPoint', () => {
  it('is exact at both ends and linear inside', () => {
    fc.assert(
      fc.property(coord, coord, (a, b) => {
        // Numerically exact (=== ignores the sign of zero: −0·1 + b·0 is +0).
        expect(lerp(a, b, 0) === a, `lerp(${a}, ${b}, 0) = ${lerp(a, b, 0)}`).toBe(true);
        expect(lerp(a, b, 1) === b, `lerp(${a}, ${b}, 1) = ${lerp(a, b, 1)}`).toBe(true);
        const m = lerp(a, b, 0.5);
        expect(Math.abs(m - (a + b) / 2)).toBeLessThanOrEqual(
          1e-12 * (Math.abs(a) + Math.abs(b) + 1),
        );
      }),
      { seed: 20261214, numRuns: 100, endOnFailure: true },
    );
    expect(lerp(0.1, 0.7, 1)).toBe(0.7);
  });

  it('interpolates points of one dimension and rejects mixed ones', () => {
    expect(lerpPoint({ x: 0, y: 10 }, { x: 4, y: 2 }, 0.25)).toEqual({ x: 1, y: 8 });
    expect(lerpPoint({ x: 0, y: 0, z: 0 }, { x: 2, y: 4, z: 8 }, 0.5)).toEqual({
      x: 1,
      y: 2,
      z: 4,
    });
    expect(() => lerpPoint({ x: 0, y: 0 } as Point2, { x: 1, y: 1, z: 1 } as never, 0.5)).toThrow(
      /lerpPoint: q must be a 2D point like p/,
    );
    expect(() => lerpPoint({ x: 0, y: 0 }, { x: 1, y: 1 }, Number.NaN)).toThrow(RangeError);
  });
});

describe('bernstein', () => {
  it('sums to 1 and matches C(n,i) tⁱ(1−t)ⁿ⁻ⁱ', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), unitT, (n, t) => {
        let s = 0;
        for (let i = 0; i <= n; i++) s += bernstein(n, i, t);
        expect(Math.abs(s - 1)).toBeLessThanOrEqual(1e-13);
      }),
      { seed: 20261215, numRuns: 100, endOnFailure: true },
    );
    expect(bernstein(3, 1, 0.5)).toBe(0.375);
    expect(bernstein(4, 2, 0.25)).toBeCloseTo(6 * 0.0625 * 0.5625, 15);
    expect(bernstein(5, 0, 0)).toBe(1);
    expect(bernstein(5, 5, 1)).toBe(1);
    expect(bernstein(5, 2, 1)).toBe(0);
  });

  it('rejects bad n, i, t', () => {
    expect(() => bernstein(-1, 0, 0.5)).toThrow(/bernstein: n must be an integer ≥ 0, got -1/);
    expect(() => bernstein(3, 4, 0.5)).toThrow(
      /bernstein: i must be an integer in \[0, 3\], got 4/,
    );
    expect(() => bernstein(3, 1, 1.5)).toThrow(
      /bernstein: t must be a number in \[0, 1\], got 1.5/,
    );
  });
});

describe('bezierPoint', () => {
  it('matches the explicit Bernstein sum for degrees 0–8 in 2D and 3D', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 1, maxLength: 9 }), unitT, (pts, t) => {
        const p = bezierPoint(pts, t);
        const r = refPoint(toVecs(pts), t);
        for (const [a, b] of [
          [p.x, r[0]],
          [p.y, r[1]],
          [p.z, r[2]],
        ]) {
          expect(Math.abs(a - b), `coordinate ${a} vs ${b}`).toBeLessThanOrEqual(1e-9);
        }
      }),
      { seed: 20261216, numRuns: 100, endOnFailure: true },
    );
    fc.assert(
      fc.property(fc.array(pt2, { minLength: 1, maxLength: 9 }), unitT, (pts, t) => {
        const p = bezierPoint(pts, t);
        expect('z' in p).toBe(false);
        const r = refPoint(toVecs(pts), t);
        expect(Math.abs(p.x - r[0]) + Math.abs(p.y - r[1])).toBeLessThanOrEqual(2e-9);
      }),
      { seed: 20261217, numRuns: 100, endOnFailure: true },
    );
  });

  it('returns the end points exactly, for every degree', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 1, maxLength: 9 }), (pts) => {
        expect(bezierPoint(pts, 0)).toEqual(pts[0]);
        expect(bezierPoint(pts, 1)).toEqual(pts[pts.length - 1]);
      }),
      { seed: 20261218, numRuns: 100, endOnFailure: true },
    );
  });

  it('golden values', () => {
    // B(½) of the gentle S = (P0 + 3P1 + 3P2 + P3)/8.
    expect(bezierPoint(gentleS, 0.5)).toEqual({ x: 200, y: 50 });
    expect(bezierPoint(turn3d, 0.5)).toEqual({ x: 75, y: 50, z: 75 });
    expect(
      bezierPoint(
        [
          { x: 0, y: 0 },
          { x: 1, y: 2 },
          { x: 2, y: -1 },
          { x: 3, y: 2 },
          { x: 4, y: 0 },
        ],
        0.5,
      ),
    ).toEqual({
      x: 2,
      y: 0.625,
    });
  });

  it('never aliases the input points', () => {
    const q = bezierPoint(gentleS, 0);
    expect(q).not.toBe(gentleS[0]);
  });

  it('rejects bad curves and parameters', () => {
    expect(() => bezierPoint([], 0.5)).toThrow(
      /bezierPoint: curve must be an array of at least 1 point, got an array of length 0/,
    );
    expect(() =>
      bezierPoint(
        [
          { x: 0, y: 0 },
          { x: 1, y: 1, z: 1 },
        ] as never,
        0.5,
      ),
    ).toThrow(TypeError);
    expect(() =>
      bezierPoint(
        [
          { x: 0, y: 0 },
          { x: 1, y: 1, z: 1 },
        ] as never,
        0.5,
      ),
    ).toThrow(/mixed 2D and 3D/);
    expect(() => bezierPoint([{ x: 0, y: Number.NaN }], 0.5)).toThrow(
      /bezierPoint: curve\[0\]\.y must be a finite number, got NaN/,
    );
    expect(() => bezierPoint(gentleS, 1.5)).toThrow(
      /bezierPoint: t must be a number in \[0, 1\], got 1.5/,
    );
    expect(() => bezierPoint(gentleS, Number.NaN)).toThrow(RangeError);
    expect(() => bezierPoint('curve' as never, 0.5)).toThrow(TypeError);
  });

  it('keeps the dimension in the type: a 3D curve is not a 2D curve', () => {
    const c3: readonly Point3[] = turn3d;
    // @ts-expect-error a Point3 is not assignable to Point2 (z is number, not undefined)
    const asTwo: readonly Point2[] = c3;
    expect(asTwo.length).toBe(4);
  });
});

describe('bezierPoint fast path (cubics) validates like the general path', () => {
  const bad = (q: unknown) => [{ x: 0, y: 0 }, q, { x: 2, y: 0 }, { x: 3, y: 0 }] as never;
  it('rejects strings, null, missing and non-finite coordinates at interior t', () => {
    expect(() => bezierPoint(bad({ x: '1', y: 0 }), 0.5)).toThrow(
      /bezierPoint: curve\[1\]\.x must be a finite number/,
    );
    expect(() => bezierPoint(bad(null), 0.5)).toThrow(/bezierPoint: curve\[1\] must be a point/);
    expect(() => bezierPoint(bad({ x: 1 }), 0.5)).toThrow(/curve\[1\]\.y/);
    expect(() => bezierPoint(bad({ x: Number.POSITIVE_INFINITY, y: 0 }), 1e-200)).toThrow(
      RangeError,
    );
    expect(() => bezierPoint(bad({ x: 1, y: 0, z: 1 }), 0.5)).toThrow(/mixed 2D and 3D/);
    const c3 = [
      { x: 0, y: 0, z: 0 },
      { x: 1, y: 0, z: null },
      { x: 2, y: 0, z: 0 },
      { x: 3, y: 0, z: 0 },
    ];
    expect(() => bezierPoint(c3 as never, 0.5)).toThrow(TypeError);
    const p3 = { x: 1, y: 1, z: 1 };
    expect(() => bezierPoint([p3, p3, null, p3] as never, 0.5)).toThrow(
      /bezierPoint: curve\[2\] must be a point/,
    );
    expect(() => bezierPoint([p3, p3, { x: 1, y: 1, z: '1' }, p3] as never, 0.5)).toThrow(
      /curve\[2\]\.z must be a finite number/,
    );
    expect(() => bezierPoint([p3, p3, { x: 1, y: 1 }, p3] as never, 0.5)).toThrow(
      /mixed 2D and 3D/,
    );
    expect(() => bezierPoint(null as never, 0.5)).toThrow(/bezierPoint: curve/);
    // A t that arithmetic would coerce into (0, 1) is still rejected by name.
    expect(() => bezierPoint(gentleS, '0.5' as never)).toThrow(
      /bezierPoint: t must be a finite number, got "0.5"/,
    );
    expect(() => bezierPoint(gentleS, [0.5] as never)).toThrow(/bezierPoint: t must be/);
    expect(() => bezierPoint(turn3d, '0.5' as never)).toThrow(/bezierPoint: t must be/);
    expect(() => bezierPoint(gentleS, Number.POSITIVE_INFINITY)).toThrow(RangeError);
    const like = { length: 4, 0: p3, 1: p3, 2: p3, 3: p3 };
    expect(() => bezierPoint(like as never, 0.5)).toThrow(TypeError);
    expect(() => bezierPoint([null, p3, p3, p3] as never, 0.5)).toThrow(
      /curve\[0\] must be a point/,
    );
  });
});
