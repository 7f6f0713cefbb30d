import { describe, expect, it } from 'vitest';
import { presetCatalog } from '../../presets/catalog';
import * as standins from '../../presets/css-standins';
import type { EasingFunction } from '../../src/easing/index';
import { serializeEasing } from '../../src/easing/index';
import { maxDeviation } from './close';

const byName = new Map(presetCatalog.map((e) => [e.name, e]));
const entries = presetCatalog.filter((e) => e.kind === 'cubic-bezier');

describe('cubic-bezier stand-ins', () => {
  it('every stand-in export is in the catalog, and only those', () => {
    expect(entries.map((e) => e.name).sort()).toEqual(Object.keys(standins).sort());
  });

  it('each entry names its curve in CSS and the formula it imitates by its name', () => {
    for (const entry of entries) {
      expect(entry.formula, entry.name).toBe(serializeEasing(entry.easing));
      // easeInOutQuad imitates quadInOut, easeOutBack backOut …
      const [, shape, family] = /^ease(In|Out|InOut)([A-Z][a-z]+)$/.exec(entry.name) ?? [];
      expect(entry.standsFor, entry.name).toBe(`${family?.toLowerCase()}${shape}`);
    }
    expect(byName.get('easeInOutBack')?.formula).toBe('cubic-bezier(0.68, -0.6, 0.32, 1.6)');
  });

  it.each(entries.map((e) => [e.name, e] as const))(
    '%s: the documented max error is the measured one (3 significant digits)',
    (name, entry) => {
      const formula = byName.get(entry.standsFor ?? '')?.easing as EasingFunction;
      expect(formula, `${name} stands for ${entry.standsFor}`).toBeTypeOf('function');
      const { error } = maxDeviation(entry.easing, formula, 200000);
      const documented = entry.maxError ?? Number.NaN;
      expect(
        Math.abs(error - documented),
        `${name}: measured ${error}, documented ${documented}`,
      ).toBeLessThan(documented * 1e-3);
      expect(entry.easing(0)).toBe(0);
      expect(entry.easing(1)).toBe(1);
    },
  );

  it('the stand-in is not the formula: errors are real (above 0.001) for most', () => {
    expect(entries.filter((e) => (e.maxError ?? 0) > 0.001).length).toBe(entries.length);
  });
});
