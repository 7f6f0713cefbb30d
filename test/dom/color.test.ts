import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  colorInterpolator,
  colorToCss,
  formatColor,
  hslToRgb,
  mixColor,
  oklabToRgb,
  parseColor,
  rgbToOklab,
  tryParseColor,
} from '../../src/dom/color';
import { namedColorNames } from '../../src/dom/named-colors';

const text = (c: string): string => formatColor(parseColor(c));

describe('parseColor', () => {
  it('reads the four hex forms', () => {
    expect(parseColor('#f80')).toEqual({ r: 255, g: 136, b: 0, alpha: 1 });
    expect(parseColor('#F808')).toEqual({ r: 255, g: 136, b: 0, alpha: 136 / 255 });
    expect(parseColor('#0a1B2c')).toEqual({ r: 10, g: 27, b: 44, alpha: 1 });
    expect(parseColor('#0a1b2c80')).toEqual({ r: 10, g: 27, b: 44, alpha: 128 / 255 });
  });

  it('reads legacy and modern rgb(), rounding and clamping as Chromium 156 prints them', () => {
    // Each right-hand side was read from getComputedStyle in Chromium 156.
    expect(text('rgb(12.6, 0.5, 1.5)')).toBe('rgb(13, 1, 2)');
    expect(text('rgb(12.4 2.5 3.5 / 0.3333)')).toBe('rgba(12, 3, 4, 0.333)');
    expect(text('rgba(0,0,0,0.123456)')).toBe('rgba(0, 0, 0, 0.12)');
    expect(text('rgba(0,0,0,0.5019607)')).toBe('rgba(0, 0, 0, 0.5)');
    expect(text('rgb(300 -5 0)')).toBe('rgb(255, 0, 0)');
    expect(text('rgba(0,0,0,0.001)')).toBe('rgba(0, 0, 0, 0)');
    expect(text('rgba(0,0,0,0.999)')).toBe('rgb(0, 0, 0)');
    expect(text('rgba(0,0,0,0.996)')).toBe('rgba(0, 0, 0, 0.996)');
    expect(text('#ff000080')).toBe('rgba(255, 0, 0, 0.5)');
    expect(text('rgb(50%, 10%, 0.2%)')).toBe('rgb(128, 26, 1)');
    expect(text('rgb(12.5,13.5,14.5)')).toBe('rgb(13, 14, 15)');
    expect(text('RGB(1 2 3 / 50%)')).toBe('rgba(1, 2, 3, 0.5)');
    // A percentage alpha is not quantized (Chromium 156): rgb(255 0 0 / 99.95%) keeps rgba().
    expect(text('rgb(255 0 0 / 99.95%)')).toBe('rgba(255, 0, 0, 1)');
    expect(text('rgba(255,0,0,0.998)')).toBe('rgba(255, 0, 0, 0.996)');
    expect(text('rgba(255,0,0,0.9981)')).toBe('rgb(255, 0, 0)');
    expect(text('rgb(none 2 3)')).toBe('rgb(0, 2, 3)');
  });

  it('reads hsl() with every hue unit and keeps real channels', () => {
    expect(text('hsl(120 50% 33%)')).toBe('rgb(42, 126, 42)'); // Chromium 156
    expect(text('hsl(10.5deg, 33.3%, 50.7%)')).toBe('rgb(171, 102, 87)'); // Chromium 156
    const green = parseColor('hsl(120, 50%, 50%)');
    expect(green).toEqual({ r: 63.75, g: 191.25, b: 63.75, alpha: 1 });
    for (const hue of [
      '120',
      '120deg',
      '133.33333333333334grad',
      '0.3333333333333333turn',
      `${(2 * Math.PI) / 3}rad`,
    ]) {
      const c = parseColor(`hsl(${hue} 50% 50%)`);
      expect(Math.abs(c.g - 191.25), hue).toBeLessThan(1e-9);
    }
    expect(parseColor('hsla(0, 100%, 50%, 0.5)')).toEqual({ r: 255, g: 0, b: 0, alpha: 128 / 255 });
    expect(parseColor('hsl(0 100% 50% / 37.5%)').alpha).toBe(0.375);
    expect(parseColor('hsl(-120 100% 50%)')).toEqual(parseColor('hsl(240 100% 50%)'));
  });

  it('knows all 148 named colors and transparent', () => {
    const names = namedColorNames();
    expect(names.length).toBe(148);
    expect(parseColor('rebeccapurple')).toEqual({ r: 0x66, g: 0x33, b: 0x99, alpha: 1 });
    expect(parseColor('  CornflowerBlue ')).toEqual({ r: 0x64, g: 0x95, b: 0xed, alpha: 1 });
    expect(parseColor('transparent')).toEqual({ r: 0, g: 0, b: 0, alpha: 0 });
    expect(parseColor('grey')).toEqual(parseColor('gray'));
  });

  it('throws SyntaxError quoting the text and the position', () => {
    expect(() => parseColor('#12')).toThrow(/parseColor: .* at position 3 in "#12"/);
    expect(() => parseColor('#12g')).toThrow(/position 3/);
    expect(() => parseColor('rgb(1, 2)')).toThrow(SyntaxError);
    expect(() => parseColor('rgb(1, 2 3)')).toThrow(/position 9/);
    expect(() => parseColor('rgb(1 2 3')).toThrow(/"\)"/);
    expect(() => parseColor('rgb(1%, 2, 3)')).toThrow(/all numbers or all percentages/);
    expect(() => parseColor('hsl(1, 2, 3%)')).toThrow(/a percentage/);
    expect(() => parseColor('notacolor')).toThrow(/at position 0 in "notacolor"/);
    expect(() => parseColor('lab(1 2 3)')).toThrow(SyntaxError);
    expect(tryParseColor('rgb(')).toBeUndefined();
    expect(tryParseColor('red')).toEqual({ r: 255, g: 0, b: 0, alpha: 1 });
  });
});

describe('hslToRgb', () => {
  it('matches the six primary and secondary hues', () => {
    expect(hslToRgb(0, 1, 0.5)).toEqual([255, 0, 0]);
    expect(hslToRgb(60, 1, 0.5)).toEqual([255, 255, 0]);
    expect(hslToRgb(120, 1, 0.5)).toEqual([0, 255, 0]);
    expect(hslToRgb(180, 1, 0.5)).toEqual([0, 255, 255]);
    expect(hslToRgb(240, 1, 0.5)).toEqual([0, 0, 255]);
    expect(hslToRgb(300, 1, 0.5)).toEqual([255, 0, 255]);
    expect(hslToRgb(77, 0, 0.25)).toEqual([63.75, 63.75, 63.75]);
  });
});

describe('mixColor (sRGB, premultiplied, as CSS transitions)', () => {
  const mix = (a: string, b: string, p: number): string =>
    formatColor(mixColor(parseColor(a), parseColor(b), p));

  it('reproduces values read from Chromium 156 animations', () => {
    // el.animate([{backgroundColor: a}, {backgroundColor: b}], 1000 ms, linear), paused at t.
    const a = 'rgba(255,0,0,0.5)';
    const b = 'rgba(0,0,255,1)';
    expect(mix(a, b, 0.001)).toBe('rgba(254, 0, 1, 0.5)');
    // An interpolated alpha just below 1 keeps the rgba() form with a quantized "1".
    expect(mix('rgb(255, 0, 0)', 'rgba(0, 0, 255, 0.5)', 0.001)).toBe('rgba(255, 0, 0, 1)');
    expect(mix(a, b, 0.1)).toBe('rgba(209, 0, 46, 0.553)');
    expect(mix(a, b, 0.333)).toBe('rgba(128, 0, 127, 0.667)');
    expect(mix(a, b, 0.5)).toBe('rgba(85, 0, 170, 0.753)');
    expect(mix(a, b, 0.777)).toBe('rgba(32, 0, 223, 0.89)');
    expect(mix('red', 'hsl(120 50% 50% / 0.5)', 0.25)).toBe('rgba(228, 27, 9, 0.875)');
    expect(mix('red', 'hsl(120 50% 50% / 0.5)', 0.5)).toBe('rgba(191, 64, 21, 0.753)');
    expect(mix('transparent', 'blue', 0.25)).toBe('rgba(0, 0, 255, 0.25)');
    expect(mix('rgba(0,0,0,0)', 'rgba(0,0,0,0)', 0.5)).toBe('rgba(0, 0, 0, 0)');
    expect(mix('rgb(0,0,0)', 'rgb(255,255,255)', 0.002)).toBe('rgb(1, 1, 1)');
    expect(mix('rgb(0,0,0)', 'rgb(255,255,255)', 0.498)).toBe('rgb(127, 127, 127)');
    expect(mix('rgb(0,0,0)', 'rgb(255,255,255)', 0.5)).toBe('rgb(128, 128, 128)');
    expect(mix('rgb(10.4,0,0)', 'rgb(11.4,0,0)', 0.45)).toBe('rgb(10, 0, 0)');
    expect(mix('rgb(10.4,0,0)', 'rgb(11.4,0,0)', 0.5)).toBe('rgb(11, 0, 0)');
    expect(mix('rgba(0,0,0,0)', 'rgba(0,0,0,1)', 0.002)).toBe('rgba(0, 0, 0, 0.004)');
  });

  it('clamps alpha before un-premultiplying when an easing overshoots (Chromium 156)', () => {
    // cubic-bezier(0.2,-2,0.5,1) at t = 0.05 gives p = -0.38826230446853780.
    expect(mix('rgba(100,100,100,1)', 'rgba(200,200,200,0.5)', -0.3882623044685378)).toBe(
      'rgb(100, 100, 100)',
    );
    expect(mix('rgba(100,100,100,0.2)', 'rgba(200,200,200,1)', 1.687399764168076)).toBe(
      'rgb(255, 255, 255)',
    );
    expect(mix('rgba(10,20,30,0)', 'rgba(200,100,50,0.3)', -0.2)).toBe('rgba(0, 0, 0, 0)');
  });

  it('returns the ends exactly and is symmetric', () => {
    const channel = fc.integer({ min: 0, max: 255 });
    const color = fc.record({
      r: channel,
      g: channel,
      b: channel,
      alpha: fc.integer({ min: 0, max: 255 }),
    });
    fc.assert(
      fc.property(color, color, fc.integer({ min: 0, max: 1000 }), (ca, cb, k) => {
        const p = k / 1000;
        const a = { ...ca, alpha: ca.alpha / 255 };
        const b = { ...cb, alpha: cb.alpha / 255 };
        if (a.alpha > 0) expect(mixColor(a, b, 0)).toEqual(a);
        if (b.alpha > 0) expect(mixColor(a, b, 1)).toEqual(b);
        const m1 = mixColor(a, b, p);
        const m2 = mixColor(b, a, 1 - p);
        for (const k of ['r', 'g', 'b', 'alpha'] as const) {
          expect(
            Math.abs(m1[k] - m2[k]),
            `${k}: ${m1[k]} vs ${m2[k]}, tolerance 1e-9`,
          ).toBeLessThan(1e-9);
        }
        expect(m1.alpha).toBeGreaterThanOrEqual(0);
        expect(m1.alpha).toBeLessThanOrEqual(1);
      }),
      { numRuns: 300 },
    );
  });
});

describe('OKLab', () => {
  it('maps white, black and red to the CSS Color 4 values', () => {
    const white = rgbToOklab(255, 255, 255);
    expect(Math.abs(white[0] - 1)).toBeLessThan(1e-7);
    expect(Math.abs(white[1])).toBeLessThan(1e-7);
    expect(Math.abs(white[2])).toBeLessThan(1e-7);
    expect(rgbToOklab(0, 0, 0)).toEqual([0, 0, 0]);
    const red = rgbToOklab(255, 0, 0);
    // CSS Color 4 §9.4 sample: red is oklab(62.796% 0.22486 0.12585).
    expect(Math.abs(red[0] - 0.62796)).toBeLessThan(1e-5);
    expect(Math.abs(red[1] - 0.22486)).toBeLessThan(1e-5);
    expect(Math.abs(red[2] - 0.12585)).toBeLessThan(1e-5);
  });

  it('round-trips sRGB within 1e-9 of a channel', () => {
    const channel = fc.double({ min: 0, max: 255, noNaN: true });
    fc.assert(
      fc.property(channel, channel, channel, (r, g, b) => {
        const [L, A, B] = rgbToOklab(r, g, b);
        const back = oklabToRgb(L, A, B);
        const err = Math.max(Math.abs(back[0] - r), Math.abs(back[1] - g), Math.abs(back[2] - b));
        expect(err, `round trip error ${err}, tolerance 1e-9`).toBeLessThan(1e-9);
      }),
      { numRuns: 300 },
    );
  });

  it('mixes red and blue at the same OKLab midpoint Chromium computes for color-mix()', () => {
    // Chromium 156: color-mix(in oklab, red, blue) = oklab(0.539974 0.0962086 -0.0928316).
    const m = mixColor(parseColor('red'), parseColor('blue'), 0.5, 'oklab');
    const [L, A, B] = rgbToOklab(m.r, m.g, m.b);
    expect(Math.abs(L - 0.539974)).toBeLessThan(2e-5);
    expect(Math.abs(A - 0.0962086)).toBeLessThan(2e-5);
    expect(Math.abs(B + 0.0928316)).toBeLessThan(2e-5);
  });

  it('writes colors losslessly: parsing colorToCss gives the same color', () => {
    const c = { r: 218, g: 0, b: 37, alpha: 0.8754901960784314 };
    expect(colorToCss(c)).toBe('rgb(218 0 37 / 87.54901960784314%)');
    expect(parseColor(colorToCss(c)).alpha).toBeCloseTo(c.alpha, 15);
    expect(colorToCss({ r: 1.5, g: -3, b: 300, alpha: 1 })).toBe('rgb(2, 0, 255)');
  });

  it('differs from sRGB in the middle and agrees at the ends', () => {
    const lerp = colorInterpolator('red', 'blue', 'oklab');
    expect(lerp(0)).toBe('rgb(255, 0, 0)');
    expect(lerp(1)).toBe('rgb(0, 0, 255)');
    expect(lerp(0.5)).not.toBe(colorInterpolator('red', 'blue')(0.5));
    expect(() => colorInterpolator('red', 'blue', 'lab' as 'srgb')).toThrow(RangeError);
  });
});
