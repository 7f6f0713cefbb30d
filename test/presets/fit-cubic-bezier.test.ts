import { describe, expect, it } from 'vitest';
import { bounceOut } from '../../presets/bounce';
import { presetCatalog } from '../../presets/catalog';
import { elasticOut } from '../../presets/elastic';
import { fitCubicBezier } from '../../presets/fit-cubic-bezier';
import { quadIn, sineIn } from '../../presets/penner';
import { cubicBezier } from '../../src/easing/index';
import { maxDeviation } from './close';

describe('fitCubicBezier', () => {
  it('recovers a cubic-bezier given as the easing', () => {
    const fit = fitCubicBezier(cubicBezier(0.3, 0.1, 0.2, 1), { accuracy: 0.002 });
    expect(fit).toBeDefined();
    if (!fit) return;
    expect(fit.maxError).toBeLessThan(0.002);
  });

  it('quadIn is a cubic-bezier exactly: (⅓, 0, ⅔, ⅓), up to the 3-decimal rounding', () => {
    const fit = fitCubicBezier(quadIn, { accuracy: 0.001 });
    expect(fit?.maxError).toBeLessThan(0.001);
  });

  it.each(
    presetCatalog
      .filter((e) => e.kind === 'cubic-bezier')
      .map((e) => [e.standsFor ?? '', e] as const),
  )(
    '%s: at least as close as its easings.net stand-in, and maxError is the true error',
    (name, standin) => {
      const formula = presetCatalog.find((e) => e.name === name)?.easing;
      expect(formula).toBeTypeOf('function');
      if (!formula) return;
      const fit = fitCubicBezier(formula, { accuracy: 1 });
      expect(fit).toBeDefined();
      if (!fit) return;
      expect(fit.maxError, `${fit.text} vs ${standin.formula}`).toBeLessThanOrEqual(
        standin.maxError ?? 0,
      );
      // The reported error is that of the printed, rounded values.
      const printed = cubicBezier(fit.x1, fit.y1, fit.x2, fit.y2);
      expect(fit.text).toBe(`cubic-bezier(${fit.x1}, ${fit.y1}, ${fit.x2}, ${fit.y2})`);
      const { error } = maxDeviation(printed, formula, 100000);
      expect(
        Math.abs(error - fit.maxError),
        `measured ${error}, reported ${fit.maxError}`,
      ).toBeLessThan(1e-6);
    },
  );

  it('undefined when no cubic-bezier comes within accuracy', () => {
    expect(fitCubicBezier(bounceOut)).toBeUndefined();
    expect(fitCubicBezier(elasticOut, { accuracy: 0.05 })).toBeUndefined();
    const sine = fitCubicBezier(sineIn, { accuracy: 0.001 });
    expect(sine).toBeDefined();
  });

  it('validates its arguments', () => {
    expect(() => fitCubicBezier(sineIn, { accuracy: -1 })).toThrow(
      'fitCubicBezier: accuracy must be a finite number greater than 0, got -1',
    );
    // @ts-expect-error: not a function
    expect(() => fitCubicBezier(null)).toThrow(TypeError);
  });
});
