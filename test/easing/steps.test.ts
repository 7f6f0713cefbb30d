import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { describeEasing, registeredDerivative } from '../../src/easing/registry';
import { steps } from '../../src/easing/steps';
import type { StepPosition } from '../../src/easing/types';

const POSITIONS: StepPosition[] = [
  'jump-start',
  'jump-end',
  'jump-none',
  'jump-both',
  'start',
  'end',
];

describe('steps', () => {
  it('gives the spec staircase for steps(3, …) at and between the jumps', () => {
    // Hand-derived from CSS Easing 1 §2.3 for n = 3: [x, jump-start, jump-end, jump-none, jump-both].
    const table: [number, number, number, number, number][] = [
      [0, 1 / 3, 0, 0, 1 / 4],
      [0.2, 1 / 3, 0, 0, 1 / 4],
      [0.5, 2 / 3, 1 / 3, 1 / 2, 2 / 4],
      [0.7, 1, 2 / 3, 1, 3 / 4],
      [1, 1, 1, 1, 1],
    ];
    for (const [x, js, je, jn, jb] of table) {
      expect(steps(3, 'jump-start')(x)).toBe(js);
      expect(steps(3, 'start')(x)).toBe(js);
      expect(steps(3, 'jump-end')(x)).toBe(je);
      expect(steps(3, 'end')(x)).toBe(je);
      expect(steps(3)(x)).toBe(je);
      expect(steps(3, 'jump-none')(x)).toBe(jn);
      expect(steps(3, 'jump-both')(x)).toBe(jb);
    }
  });

  it('takes the left limit at a jump when the before flag is set', () => {
    const s = steps(4, 'end');
    expect(s(0.25)).toBe(0.25);
    expect(s(0.25, true)).toBe(0);
    expect(s(1)).toBe(1);
    expect(s(1, true)).toBe(0.75);
    expect(s(0.3, true)).toBe(0.25); // off a jump the flag changes nothing
    const start = steps(1, 'start');
    expect(start(0)).toBe(1);
    expect(start(0, true)).toBe(0); // clamped at 0 because x >= 0
    expect(start(-0.5, true)).toBe(0);
    expect(start(-1, true)).toBe(-1); // n·x = -1 is an integer: floor(0) - 1, no clamp below 0
  });

  it('does not clamp outside [0, 1]', () => {
    expect(steps(1, 'start')(2)).toBe(3);
    expect(steps(1, 'start')(2, true)).toBe(2);
    expect(steps(1, 'start')(-1.1)).toBe(-1);
    expect(steps(4, 'end')(-2, true)).toBe(-2.25);
    expect(steps(4, 'start')(1.5)).toBe(1.75);
    expect(steps(2, 'jump-none')(2)).toBe(4);
    expect(steps(1, 'jump-both')(1.5)).toBe(1);
    expect(steps(1, 'jump-both')(3)).toBe(2);
  });

  it('is a non-decreasing staircase on [0, 1] with values k / jumps', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 1000 }),
        fc.constantFrom(...POSITIONS),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.boolean(),
        (n, position, a, b, before) => {
          const s = steps(n, position);
          const [lo, hi] = a <= b ? [a, b] : [b, a];
          const ylo = s(lo, before);
          const yhi = s(hi, before);
          const jumps = position === 'jump-none' ? n - 1 : position === 'jump-both' ? n + 1 : n;
          expect(ylo).toBeLessThanOrEqual(yhi);
          expect(ylo).toBeGreaterThanOrEqual(0);
          expect(yhi).toBeLessThanOrEqual(1);
          expect(Math.abs(ylo * jumps - Math.round(ylo * jumps))).toBeLessThan(1e-9);
          // The before flag only moves the output down by one step, and only on a jump.
          const right = s(lo);
          const left = s(lo, true);
          if (Number.isInteger(n * lo)) expect(right - left).toBeLessThanOrEqual(1 / jumps + 1e-15);
          else expect(left).toBe(right);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('handles huge counts without overflow', () => {
    const big = Number.MAX_SAFE_INTEGER;
    const s = steps(big, 'jump-both');
    expect(s(1)).toBe(1);
    expect(s(0)).toBe(1 / (big + 1));
    expect(Number.isFinite(s(0.5))).toBe(true);
    expect(steps(big, 'jump-none')(1)).toBe(1);
    // Chromium keeps jumps = count for jump-both at INT_MAX (its int overflow guard).
    const intMax = 2147483647;
    expect(steps(intMax, 'jump-both')(0)).toBe(1 / (intMax + 1));
    expect(steps(intMax, 'jump-both', { compat: 'chromium' })(0)).toBe(1 / intMax);
  });

  it('registers its description and a zero derivative', () => {
    const s = steps(5, 'jump-both');
    expect(describeEasing(s)).toEqual({ type: 'steps', count: 5, position: 'jump-both' });
    const d = registeredDerivative(s);
    expect(d?.(0.3)).toBe(0);
    expect(describeEasing(steps(2))).toEqual({ type: 'steps', count: 2, position: 'end' });
  });

  it('rejects bad counts and positions with RangeError/TypeError naming steps', () => {
    expect(() => steps(0)).toThrow(
      new RangeError('steps: count must be a positive integer, got 0'),
    );
    expect(() => steps(1.5)).toThrow(
      new RangeError('steps: count must be a positive integer, got 1.5'),
    );
    expect(() => steps(-3)).toThrow(RangeError);
    expect(() => steps(Number.NaN)).toThrow(RangeError);
    expect(() => steps(Number.POSITIVE_INFINITY)).toThrow(RangeError);
    expect(() => steps(2 ** 53)).toThrow(RangeError);
    expect(() => steps(1, 'jump-none')).toThrow(
      new RangeError('steps: count must be at least 2 for "jump-none", got 1'),
    );
    expect(() => steps(2, 'middle' as StepPosition)).toThrow(
      new RangeError(
        'steps: position must be one of "jump-start", "jump-end", "jump-none", "jump-both", "start", "end", got "middle"',
      ),
    );
    expect(() => steps('2' as unknown as number)).toThrow(TypeError);
    expect(() => steps(2, 3 as unknown as StepPosition)).toThrow(TypeError);
  });
});
