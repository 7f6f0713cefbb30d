import { describe, expect, it } from 'vitest';
import { formatColor, parseColor } from '../../src/dom/color';
import { complexInterpolator, parseComplex } from '../../src/dom/complex';

/** How Chromium prints a value casteljau wrote: every color as getComputedStyle shows it. */
const printed = (text: string): string =>
  text.replace(/rgba?\([^)]*\)/g, (c) => formatColor(parseColor(c)));

describe('parseComplex', () => {
  it('splits numbers and colors from literal text', () => {
    const v = parseComplex('0 2px 10px -3px rgba(0, 0, 0, 0.5), inset 1px 1px #fff');
    expect(v.literals).toEqual(['', ' ', 'px ', 'px ', 'px ', ', inset ', 'px ', 'px ', '']);
    expect(v.values.slice(0, 4)).toEqual([0, 2, 10, -3]);
    expect(v.values[4]).toEqual({ r: 0, g: 0, b: 0, alpha: 128 / 255 });
    expect(v.values[7]).toEqual({ r: 255, g: 255, b: 255, alpha: 1 });
  });

  it('keeps numbers glued to words as text and finds named colors as whole words', () => {
    const v = parseComplex('drop-shadow(2px 4px red) url(#a2) h1 reduce');
    expect(v.values).toEqual([2, 4, { r: 255, g: 0, b: 0, alpha: 1 }]);
    expect(v.literals.join('|')).toBe('drop-shadow(|px |px |) url(#a2) h1 reduce');
  });
});

describe('complexInterpolator', () => {
  it('mixes numbers and colors piecewise with exact ends', () => {
    const f = complexInterpolator('0px 0px 10px rgba(0,0,0,0.5)', '10px 5px 20px rgb(255,0,0)');
    expect(f(0)).toBe('0px 0px 10px rgba(0,0,0,0.5)');
    expect(f(1)).toBe('10px 5px 20px rgb(255,0,0)');
    // Chromium 156 computes rgba(102, 0, 0, 0.627) 2.5px 1.25px 12.5px 0px for this pair at 0.25
    // (it moves the color first and adds the spread); the numbers and the color agree.
    expect(printed(f(0.25))).toBe('2.5px 1.25px 12.5px rgba(102, 0, 0, 0.627)');
    expect(printed(f(0.5))).toBe('5px 2.5px 15px rgba(170, 0, 0, 0.753)');
  });

  it('is discrete, flipping at 0.5, when the shapes differ', () => {
    const f = complexInterpolator('1px 2px', '1px 2px 3px');
    expect(f(0.49)).toBe('1px 2px');
    expect(f(0.5)).toBe('1px 2px 3px');
    const g = complexInterpolator('blur(1px)', 'blur(1em)');
    expect(g(0.4)).toBe('blur(1px)');
  });

  it('interpolates custom-property style values', () => {
    expect(complexInterpolator('0.5', '1.5')(0.5)).toBe('1');
    expect(complexInterpolator('red', 'blue')(0.5)).toBe('rgb(128, 0, 128)');
  });
});
