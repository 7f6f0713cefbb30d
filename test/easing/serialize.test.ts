import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import {
  ease,
  easeIn,
  easeInOut,
  easeOut,
  linear,
  stepEnd,
  stepStart,
} from '../../src/easing/keywords';
import { piecewiseLinear } from '../../src/easing/linear';
import { serializeEasing } from '../../src/easing/serialize';
import { steps } from '../../src/easing/steps';

describe('serializeEasing', () => {
  it('writes keywords as Chromium’s getTiming().easing does', () => {
    expect(serializeEasing(linear)).toBe('linear');
    expect(serializeEasing(ease)).toBe('ease');
    expect(serializeEasing(easeIn)).toBe('ease-in');
    expect(serializeEasing(easeOut)).toBe('ease-out');
    expect(serializeEasing(easeInOut)).toBe('ease-in-out');
    expect(serializeEasing(stepStart)).toBe('steps(1, start)');
    expect(serializeEasing(stepEnd)).toBe('steps(1)');
  });

  it('writes cubic-bezier numbers as JavaScript prints them (never as a keyword)', () => {
    expect(serializeEasing(cubicBezier(0.25, 0.1, 0.25, 1))).toBe(
      'cubic-bezier(0.25, 0.1, 0.25, 1)',
    );
    expect(serializeEasing(cubicBezier(1 / 3, -0, 2 / 3, 1e21))).toBe(
      'cubic-bezier(0.3333333333333333, 0, 0.6666666666666666, 1e+21)',
    );
    expect(
      serializeEasing(cubicBezier(0, 1e-7, 1, -Number.MAX_VALUE, { compat: 'chromium' })),
    ).toBe('cubic-bezier(0, 1e-7, 1, -1.7976931348623157e+308)');
  });

  it('drops the end position of steps() and keeps the others', () => {
    expect(serializeEasing(steps(3))).toBe('steps(3)');
    expect(serializeEasing(steps(3, 'jump-end'))).toBe('steps(3)');
    expect(serializeEasing(steps(3, 'end'))).toBe('steps(3)');
    expect(serializeEasing(steps(3, 'start'))).toBe('steps(3, start)');
    expect(serializeEasing(steps(3, 'jump-start'))).toBe('steps(3, jump-start)');
    expect(serializeEasing(steps(3, 'jump-both'))).toBe('steps(3, jump-both)');
    expect(serializeEasing(steps(3, 'jump-none'))).toBe('steps(3, jump-none)');
  });

  it('writes linear() with every input filled in, in percent', () => {
    expect(serializeEasing(piecewiseLinear([0, 1]))).toBe('linear(0 0%, 1 100%)');
    expect(serializeEasing(piecewiseLinear([0, 0.25, 1]))).toBe('linear(0 0%, 0.25 50%, 1 100%)');
    expect(
      serializeEasing(
        piecewiseLinear([
          { output: 0, input: 0, inputEnd: 0.5 },
          { output: 1, input: 0.5, inputEnd: 1 },
        ]),
      ),
    ).toBe('linear(0 0%, 0 50%, 1 50%, 1 100%)');
    // Progress-unit inputs are written as input·100: (1/3)·100 = 33.33333333333333, which is
    // what Chrome then stores (100/3 would be 33.333333333333336).
    expect(serializeEasing(piecewiseLinear([0, { output: 1, input: 1 / 3 }]))).toBe(
      'linear(0 0%, 1 33.33333333333333%)',
    );
  });

  it('throws a TypeError naming serializeEasing for a foreign function', () => {
    expect(() => serializeEasing((x: number) => x)).toThrow(
      new TypeError(
        'serializeEasing: easing must be an easing built by casteljau (cubicBezier, steps, piecewiseLinear, a keyword, parseEasing), got a function',
      ),
    );
    expect(() => serializeEasing('ease' as unknown as (x: number) => number)).toThrow(TypeError);
  });
});
