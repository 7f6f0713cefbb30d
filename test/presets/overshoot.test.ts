import * as d3 from 'd3-ease';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { back, backIn, backInOut, backOut, backOutIn } from '../../presets/back';
import { bounceIn, bounceInOut, bounceOut, bounceOutIn } from '../../presets/bounce';
import { elastic, elasticIn, elasticInOut, elasticOut, elasticOutIn } from '../../presets/elastic';
import type { EasingFunction } from '../../src/easing/index';
import { registeredDerivative } from '../../src/easing/registry';
import { expectClose, grid } from './close';

const d3Same: [string, EasingFunction, (x: number) => number][] = [
  ['backIn', backIn, d3.easeBackIn],
  ['backOut', backOut, d3.easeBackOut],
  ['backInOut', backInOut, d3.easeBackInOut],
  ['back(3)', back(3), d3.easeBackIn.overshoot(3)],
  ["back(0.5, 'out')", back(0.5, 'out'), d3.easeBackOut.overshoot(0.5)],
  ["back(2.5, 'in-out')", back(2.5, 'in-out'), d3.easeBackInOut.overshoot(2.5)],
  ['elasticIn', elasticIn, d3.easeElasticIn],
  ['elasticOut', elasticOut, d3.easeElasticOut],
  ['elasticInOut', elasticInOut, d3.easeElasticInOut],
  [
    'elastic({ amplitude: 1.5, period: 0.45 })',
    elastic({ amplitude: 1.5, period: 0.45 }),
    d3.easeElasticIn.amplitude(1.5).period(0.45),
  ],
  [
    "elastic({ amplitude: 2, period: 0.2 }, 'out')",
    elastic({ amplitude: 2, period: 0.2 }, 'out'),
    d3.easeElasticOut.amplitude(2).period(0.2),
  ],
  [
    "elastic({ period: 0.6 }, 'in-out')",
    elastic({ period: 0.6 }, 'in-out'),
    d3.easeElasticInOut.period(0.6),
  ],
  ['bounceIn', bounceIn, d3.easeBounceIn],
  ['bounceOut', bounceOut, d3.easeBounceOut],
  ['bounceInOut', bounceInOut, d3.easeBounceInOut],
];

/** Inputs k/2³⁰, for which 1 − x, 2x and 2 − 2x are exact, so identities hold to rounding. */
const dyadic = fc.integer({ min: 0, max: 2 ** 30 }).map((k) => k / 2 ** 30);

const families: [string, EasingFunction, EasingFunction, EasingFunction, EasingFunction][] = [
  ['back', backIn, backOut, backInOut, backOutIn],
  ['elastic', elasticIn, elasticOut, elasticInOut, elasticOutIn],
  ['bounce', bounceIn, bounceOut, bounceInOut, bounceOutIn],
  ['back(2.2)', back(2.2), back(2.2, 'out'), back(2.2, 'in-out'), back(2.2, 'out-in')],
  [
    'elastic(1.3, 0.4)',
    elastic({ amplitude: 1.3, period: 0.4 }),
    elastic({ amplitude: 1.3, period: 0.4 }, 'out'),
    elastic({ amplitude: 1.3, period: 0.4 }, 'in-out'),
    elastic({ amplitude: 1.3, period: 0.4 }, 'out-in'),
  ],
];

describe('back, elastic, bounce', () => {
  it.each(d3Same)('%s agrees with d3-ease within 1e-12 at 10^4 inputs', (_, ours, theirs) => {
    for (const x of grid(9999)) expectClose(ours(x), theirs(x), 1e-12, `x=${x}`);
  });

  it.each(families)('%s: exact ends and identities', (name, fIn, fOut, fInOut, fOutIn) => {
    for (const f of [fIn, fOut, fInOut, fOutIn]) {
      expect(f(0), `${name}(0)`).toBe(0);
      expect(f(1), `${name}(1)`).toBe(1);
    }
    expect(fInOut(0.5)).toBe(0.5);
    expect(fOutIn(0.5)).toBe(0.5);
    fc.assert(
      fc.property(dyadic, (x) => {
        expectClose(fOut(x), 1 - fIn(1 - x), 1e-15, `${name} out(${x})`);
        if (Math.abs(x - 0.5) > 1e-9) {
          expectClose(fInOut(1 - x), 1 - fInOut(x), 2e-16, `${name} inOut(1 − ${x})`);
          expectClose(fOutIn(1 - x), 1 - fOutIn(x), 2e-16, `${name} outIn(1 − ${x})`);
        }
      }),
      { numRuns: 300 },
    );
  });

  it.each(families)('%s: registered derivatives match a central difference', (name, ...fs) => {
    const kinks = [0, 1, 0.5, 4 / 11, 8 / 11, 10 / 11, 7 / 11, 3 / 11, 1 / 11];
    for (const f of fs) {
      const df = registeredDerivative(f);
      expect(df, `${name} derivative`).toBeTypeOf('function');
      if (!df) continue;
      for (const x of grid(97)) {
        if (
          kinks.some(
            (k) =>
              Math.abs(x - k) < 1e-3 ||
              Math.abs(x - k / 2) < 1e-3 ||
              Math.abs(x - 0.5 - k / 2) < 1e-3,
          )
        )
          continue;
        const h = 1e-6;
        const fd = (f(x + h) - f(x - h)) / (2 * h);
        expectClose(df(x), fd, 1e-5 * Math.max(1, Math.abs(fd)), `${name}'(${x})`);
      }
    }
  });

  it('golden values: back dips 10 %, elastic and bounce shapes', () => {
    const s = 1.70158;
    const xMin = (2 * s) / (3 * (s + 1));
    expectClose(backIn(xMin), -0.1, 5e-6, 'backIn minimum');
    expectClose(backOut(1 - xMin), 1.1, 5e-6, 'backOut maximum');
    expectClose(backIn(0.5), 0.25 * (0.5 * 2.70158 - 1.70158), 1e-16, 'backIn(0.5)');
    expectClose(back(0)(0.5), 0.125, 1e-16, 'back(0) is cubicIn');
    expectClose(bounceOut(4 / 11), 1, 1e-15, 'bounceOut touches 1 at 4/11');
    expectClose(bounceOut(6 / 11), 0.75, 1e-15, 'first bounce apex');
    expectClose(bounceOut(9 / 11), 15 / 16, 1e-15, 'second bounce apex');
    // elasticOut(x) = 1 − E(1 − x)·sin((x + p/4)·2π/p); at x = p/2 the sine is −1.
    const x = 0.15;
    const expected = 1 + (2 ** (-10 * x) - 1 / 1024) / (1 - 1 / 1024);
    expectClose(elasticOut(x), expected, 1e-15, 'elasticOut at its first crest');
  });

  it('validates parameters, never clamps', () => {
    expect(() => back(Number.NaN)).toThrow('back: overshoot must be a finite number, got NaN');
    expect(() => back(Number.POSITIVE_INFINITY)).toThrow(RangeError);
    expect(() => elastic({ amplitude: 0.5 })).toThrow(
      'elastic: amplitude must be a finite number ≥ 1, got 0.5',
    );
    expect(() => elastic({ period: 0 })).toThrow(
      'elastic: period must be a finite number greater than 0, got 0',
    );
    expect(() => elastic({ period: -0.3 })).toThrow(RangeError);
    // @ts-expect-error: not a number
    expect(() => elastic({ amplitude: '2' })).toThrow(TypeError);
    // @ts-expect-error: not a variant
    expect(() => back(1, 'sideways')).toThrow(TypeError);
  });
});
