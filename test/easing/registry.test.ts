import { describe, expect, it } from 'vitest';
import {
  cubicBezier,
  describeEasing,
  easeIn,
  easingDerivative,
  parseEasing,
  piecewiseLinear,
  steps,
  withDerivative,
} from '../../src/easing/index';

describe('describeEasing', () => {
  it('describes every kind of easing the module builds', () => {
    expect(describeEasing(parseEasing('steps(3, start)'))).toEqual({
      type: 'steps',
      count: 3,
      position: 'start',
    });
    expect(describeEasing(cubicBezier(0.1, 0.2, 0.3, 0.4))).toEqual({
      type: 'cubic-bezier',
      x1: 0.1,
      y1: 0.2,
      x2: 0.3,
      y2: 0.4,
    });
    expect(describeEasing(easeIn)).toEqual({ type: 'keyword', name: 'ease-in' });
    expect(describeEasing(steps(2, 'jump-none'))).toEqual({
      type: 'steps',
      count: 2,
      position: 'jump-none',
    });
    expect(describeEasing(piecewiseLinear([0, 0.25, 1]))).toEqual({
      type: 'linear-function',
      points: [
        { input: 0, output: 0 },
        { input: 0.5, output: 0.25 },
        { input: 1, output: 1 },
      ],
    });
  });

  it('returns undefined for a function it did not build', () => {
    expect(describeEasing((x: number) => x)).toBeUndefined();
  });
});

describe('withDerivative', () => {
  it('gives easingDerivative the exact slope, and leaves the function itself untouched', () => {
    const f = (x: number) => x * x;
    const quad = withDerivative(f, (x) => 2 * x);
    expect(quad).toBe(f);
    expect(Reflect.ownKeys(f).filter((k) => typeof k === 'symbol')).toEqual([]);
    expect(easingDerivative(quad)(0.25)).toBe(0.5);
  });

  it('without one, easingDerivative falls back to a central difference', () => {
    const cube = (x: number) => x * x * x;
    const slope = easingDerivative(cube)(0.5);
    expect(Math.abs(slope - 0.75), `slope ${slope}, expected 0.75 ± 1e-8`).toBeLessThan(1e-8);
  });
});
