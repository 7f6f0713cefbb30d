import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { easingDerivative } from '../../src/easing/derivative';
import {
  ease,
  easeIn,
  easeInOut,
  easeOut,
  keywordEasing,
  linear,
  stepEnd,
  stepStart,
} from '../../src/easing/keywords';
import { describeEasing, registeredDerivative } from '../../src/easing/registry';

describe('keywords', () => {
  it('linear is the identity everywhere', () => {
    for (const x of [-2, -0.2, 0, 0.2, 0.6, 1, 1.6, Number.NaN]) expect(linear(x)).toBe(x);
    expect(registeredDerivative(linear)?.(0.3)).toBe(1);
  });

  it('the ease keywords are their cubic-bezier curves', () => {
    const pairs: [typeof ease, number[]][] = [
      [ease, [0.25, 0.1, 0.25, 1]],
      [easeIn, [0.42, 0, 1, 1]],
      [easeOut, [0, 0, 0.58, 1]],
      [easeInOut, [0.42, 0, 0.58, 1]],
    ];
    for (const [k, [x1, y1, x2, y2]] of pairs) {
      const c = cubicBezier(x1 as number, y1 as number, x2 as number, y2 as number);
      for (const x of [-0.5, 0, 0.1, 0.25, 0.5, 0.75, 0.9, 1, 1.5]) expect(k(x)).toBe(c(x));
      const dk = easingDerivative(k);
      const dc = easingDerivative(c);
      for (const x of [0.1, 0.5, 0.9]) expect(dk(x)).toBe(dc(x));
    }
    // Blink's unit-test values (±0.01 there); ours to 1e-3 of the rounded figures.
    expect(ease(0.25)).toBeCloseTo(0.409, 2);
    expect(easeInOut(0.5)).toBeCloseTo(0.5, 14); // symmetric curve
  });

  it('step-start and step-end are steps(1, start) and steps(1, end)', () => {
    expect(stepStart(0)).toBe(1);
    expect(stepStart(0, true)).toBe(0);
    expect(stepStart(0.5)).toBe(1);
    expect(stepEnd(0.5)).toBe(0);
    expect(stepEnd(1)).toBe(1);
    expect(stepEnd(1, true)).toBe(0);
  });

  it('each keyword is described as its keyword', () => {
    const names = [
      [linear, 'linear'],
      [ease, 'ease'],
      [easeIn, 'ease-in'],
      [easeOut, 'ease-out'],
      [easeInOut, 'ease-in-out'],
      [stepStart, 'step-start'],
      [stepEnd, 'step-end'],
    ] as const;
    for (const [fn, name] of names) {
      expect(describeEasing(fn)).toEqual({ type: 'keyword', name });
      expect(keywordEasing(name)).toBe(fn);
      expect(describeEasing(keywordEasing(name, { compat: 'chromium' }))).toEqual({
        type: 'keyword',
        name,
      });
    }
  });

  it('chromium mode uses Chromium’s solver for the ease keywords', () => {
    const c = keywordEasing('ease', { compat: 'chromium' });
    const chromium = cubicBezier(0.25, 0.1, 0.25, 1, { compat: 'chromium' });
    for (const x of [0.1, 0.3, 0.7]) expect(c(x)).toBe(chromium(x));
  });
});
