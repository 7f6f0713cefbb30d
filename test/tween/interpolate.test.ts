import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { lerp, lerpArray } from '../../src/tween/interpolate';

describe('lerp', () => {
  it('is exact at both ends', () => {
    fc.assert(
      fc.property(
        fc.double({ noNaN: true, min: -1e12, max: 1e12 }),
        fc.double({ noNaN: true, min: -1e12, max: 1e12 }),
        (a, b) => {
          // === rather than Object.is: a·1 + b·0 may turn −0 into +0, which is equal
          expect(lerp(a, b, 0) === a, `lerp(${a}, ${b}, 0) = ${lerp(a, b, 0)}`).toBe(true);
          expect(lerp(a, b, 1) === b, `lerp(${a}, ${b}, 1) = ${lerp(a, b, 1)}`).toBe(true);
        },
      ),
    );
  });
  it('interpolates and extrapolates on the line', () => {
    expect(lerp(10, 20, 0.25)).toBe(12.5);
    expect(lerp(10, 20, -0.5)).toBe(5);
  });
  it('lerpArray writes into out', () => {
    const out = [0, 0, 9];
    expect(lerpArray([0, 10], [10, 20], 0.5, out)).toBe(out);
    expect(out).toEqual([5, 15, 9]);
  });
});
