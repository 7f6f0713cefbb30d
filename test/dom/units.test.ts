import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { dimensionInterpolator, parseDimension } from '../../src/dom/units';

describe('parseDimension', () => {
  it('reads numbers with every unit', () => {
    expect(parseDimension('12.5px')).toEqual({ value: 12.5, unit: 'px' });
    expect(parseDimension(' -3% ')).toEqual({ value: -3, unit: '%' });
    expect(parseDimension('.5em')).toEqual({ value: 0.5, unit: 'em' });
    expect(parseDimension('2REM')).toEqual({ value: 2, unit: 'rem' });
    expect(parseDimension('1e2vw')).toEqual({ value: 100, unit: 'vw' });
    expect(parseDimension('+7vh')).toEqual({ value: 7, unit: 'vh' });
    expect(parseDimension('90deg')).toEqual({ value: 90, unit: 'deg' });
    expect(parseDimension('0.25turn')).toEqual({ value: 0.25, unit: 'turn' });
    expect(parseDimension('3')).toEqual({ value: 3, unit: '' });
    expect(parseDimension(4)).toEqual({ value: 4, unit: '' });
  });

  it('throws SyntaxError with the text and the position', () => {
    expect(() => parseDimension('abc')).toThrow(/position 0 in "abc"/);
    expect(() => parseDimension('  10 px')).toThrow(/position 2 in " {2}10 px"/);
    expect(() => parseDimension('10pt')).toThrow(/unknown unit "pt" at position 2 in "10pt"/);
    expect(() => parseDimension('10px20')).toThrow(SyntaxError);
    expect(() => parseDimension(Number.NaN)).toThrow(
      /parseDimension: text must be a finite number, got NaN/,
    );
    expect(() => parseDimension(null as unknown as string)).toThrow(TypeError);
  });
});

describe('dimensionInterpolator', () => {
  it('mixes one unit linearly with exact ends', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -1e6, max: 1e6, noNaN: true }),
        fc.double({ min: -0.5, max: 1.5, noNaN: true }),
        (a, b, p) => {
          const f = dimensionInterpolator({ value: a, unit: 'px' }, { value: b, unit: 'px' });
          expect(f(0)).toBe(`${a}px`);
          expect(f(1)).toBe(`${b}px`);
          const got = Number.parseFloat(f(p));
          const want = a + (b - a) * p;
          expect(Math.abs(got - want), `${got} vs ${want}, tolerance 1e-6`).toBeLessThan(1e-6);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('lets a unitless zero take the other unit and applies the fallback unit', () => {
    expect(dimensionInterpolator(parseDimension(0), parseDimension('10em'))(0.5)).toBe('5em');
    expect(dimensionInterpolator(parseDimension('10%'), parseDimension('0'))(0.5)).toBe('5%');
    expect(dimensionInterpolator(parseDimension(0), parseDimension(90), 'deg')(0.5)).toBe('45deg');
    expect(dimensionInterpolator(parseDimension(1), parseDimension(3))(0.25)).toBe('1.5');
  });

  it('mixes different units through calc(), as CSS does', () => {
    const f = dimensionInterpolator(parseDimension('10px'), parseDimension('50%'));
    expect(f(0)).toBe('10px');
    expect(f(1)).toBe('50%');
    expect(f(0.25)).toBe('calc(7.5px + 12.5%)');
  });
});
