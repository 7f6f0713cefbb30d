import * as d3 from 'd3-ease';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import * as p from '../../presets/penner';
import type { EasingFunction } from '../../src/easing/index';
import { registeredDerivative } from '../../src/easing/registry';
import { expectClose, grid } from './close';

/** Inputs k/2³⁰, for which 1 − x, 2x and 2 − 2x are exact. */
const dyadic = fc.integer({ min: 0, max: 2 ** 30 }).map((k) => k / 2 ** 30);

type Shapes = {
  in: EasingFunction;
  out: EasingFunction;
  inOut: EasingFunction;
  outIn: EasingFunction;
};
const table: Record<string, Shapes> = {
  quad: { in: p.quadIn, out: p.quadOut, inOut: p.quadInOut, outIn: p.quadOutIn },
  cubic: { in: p.cubicIn, out: p.cubicOut, inOut: p.cubicInOut, outIn: p.cubicOutIn },
  quart: { in: p.quartIn, out: p.quartOut, inOut: p.quartInOut, outIn: p.quartOutIn },
  quint: { in: p.quintIn, out: p.quintOut, inOut: p.quintInOut, outIn: p.quintOutIn },
  sine: { in: p.sineIn, out: p.sineOut, inOut: p.sineInOut, outIn: p.sineOutIn },
  expo: { in: p.expoIn, out: p.expoOut, inOut: p.expoInOut, outIn: p.expoOutIn },
  circ: { in: p.circIn, out: p.circOut, inOut: p.circInOut, outIn: p.circOutIn },
};
const families = Object.keys(table);
const shapes = (name: string): Shapes => {
  const s = table[name];
  if (!s) throw new Error(`no family ${name}`);
  return s;
};

/** d3-ease's implementations of the same formulas. */
const d3Same: [string, EasingFunction, (x: number) => number][] = [
  ['quadIn', p.quadIn, d3.easeQuadIn],
  ['quadOut', p.quadOut, d3.easeQuadOut],
  ['quadInOut', p.quadInOut, d3.easeQuadInOut],
  ['cubicIn', p.cubicIn, d3.easeCubicIn],
  ['cubicOut', p.cubicOut, d3.easeCubicOut],
  ['cubicInOut', p.cubicInOut, d3.easeCubicInOut],
  ['quartIn', p.quartIn, d3.easePolyIn.exponent(4)],
  ['quartOut', p.quartOut, d3.easePolyOut.exponent(4)],
  ['quartInOut', p.quartInOut, d3.easePolyInOut.exponent(4)],
  ['quintIn', p.quintIn, d3.easePolyIn.exponent(5)],
  ['quintOut', p.quintOut, d3.easePolyOut.exponent(5)],
  ['quintInOut', p.quintInOut, d3.easePolyInOut.exponent(5)],
  ['sineIn', p.sineIn, d3.easeSinIn],
  ['sineOut', p.sineOut, d3.easeSinOut],
  ['sineInOut', p.sineInOut, d3.easeSinInOut],
  ['expoIn', p.expoIn, d3.easeExpIn],
  ['expoOut', p.expoOut, d3.easeExpOut],
  ['expoInOut', p.expoInOut, d3.easeExpInOut],
  ['circIn', p.circIn, d3.easeCircleIn],
  ['circOut', p.circOut, d3.easeCircleOut],
  ['circInOut', p.circInOut, d3.easeCircleInOut],
  ['power(2.5)', p.power(2.5), d3.easePolyIn.exponent(2.5)],
  ["power(0.5, 'out')", p.power(0.5, 'out'), d3.easePolyOut.exponent(0.5)],
  ["power(7, 'in-out')", p.power(7, 'in-out'), d3.easePolyInOut.exponent(7)],
];

describe('Penner family', () => {
  it.each(d3Same)('%s agrees with d3-ease within 1e-12 at 10^4 inputs', (_, ours, theirs) => {
    for (const x of grid(9999)) expectClose(ours(x), theirs(x), 1e-12, `x=${x}`);
  });

  it.each(families)('%s: exact ends, and ½ ↦ ½ for the two-halves shapes', (name) => {
    const s = shapes(name);
    for (const [k, f] of Object.entries(s)) {
      expect(f(0), `${name} ${k}(0)`).toBe(0);
      expect(f(1), `${name} ${k}(1)`).toBe(1);
    }
    expect(s.inOut(0.5)).toBe(0.5);
    expect(s.outIn(0.5)).toBe(0.5);
  });

  it.each(families)(
    '%s: out(x) = 1 − in(1 − x), inOut and outIn symmetric about (½, ½)',
    (name) => {
      const s = shapes(name);
      fc.assert(
        fc.property(fc.double({ min: 0, max: 1, noNaN: true }), dyadic, (x, k) => {
          expect(s.out(x)).toBe(1 - s.in(1 - x));
          // On inputs k/2³⁰ (1 − k, 2k, 2 − 2k exact) the symmetry holds to one rounding.
          for (const f of [s.inOut, s.outIn]) {
            expectClose(f(1 - k), 1 - f(k), 2.3e-16, `${name} x=${k}`);
          }
          // outIn is out on the first half and in on the second, rescaled.
          if (x < 0.5) expectClose(s.outIn(x), s.out(2 * x) / 2, 1e-15, `outIn x=${x}`);
        }),
        { numRuns: 300 },
      );
    },
  );

  it.each(families)('%s: registered derivatives match a central difference', (name) => {
    for (const [k, f] of Object.entries(shapes(name))) {
      const df = registeredDerivative(f);
      expect(df, `${name}${k} derivative`).toBeTypeOf('function');
      if (!df) continue;
      for (const x of grid(64)) {
        if (x === 0 || x === 1 || x === 0.5) continue; // kinks and the circle's vertical tangents
        const h = 1e-6;
        const fd = (f(x + h) - f(x - h)) / (2 * h);
        expectClose(df(x), fd, 1e-5 * Math.max(1, Math.abs(fd)), `${name}${k}'(${x})`);
      }
    }
  });

  it('golden values', () => {
    expectClose(p.quadIn(0.3), 0.09, 1e-16, 'quadIn(0.3)');
    expectClose(p.cubicOut(0.5), 0.875, 1e-16, 'cubicOut(0.5)');
    expectClose(p.sineInOut(0.25), (1 - Math.SQRT1_2) / 2, 1e-16, 'sineInOut(0.25)');
    expectClose(p.expoIn(0.5), 31 / 1023, 1e-16, 'expoIn(0.5)');
    expectClose(p.circOut(0.5), Math.sqrt(0.75), 1e-16, 'circOut(0.5)');
    expectClose(p.quartOutIn(0.25), (1 - 0.5 ** 4) / 2, 1e-16, 'quartOutIn(0.25)');
  });

  it('aliases are the same function', () => {
    expect(p.circleIn).toBe(p.circIn);
    expect(p.circleOut).toBe(p.circOut);
    expect(p.circleInOut).toBe(p.circInOut);
    expect(p.circleOutIn).toBe(p.circOutIn);
  });

  it('power: validates its exponent and variant', () => {
    for (const bad of [0, -1, Number.NaN, Number.POSITIVE_INFINITY]) {
      expect(() => p.power(bad)).toThrow(RangeError);
    }
    expect(() => p.power(0)).toThrow(
      'power: exponent must be a finite number greater than 0, got 0',
    );
    // @ts-expect-error: not a variant
    expect(() => p.power(2, 'both')).toThrow('power: variant must be');
    expect(p.power(2)(0.3)).toBe(p.quadIn(0.3));
    expect(p.power(3, 'out-in')(0.2)).toBe(p.cubicOutIn(0.2));
  });
});
