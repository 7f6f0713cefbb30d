import { describe, expect, it } from 'vitest';
import { bounceOut } from '../../presets/bounce';
import { findPreset, presetCatalog } from '../../presets/catalog';
import { fitCommand, linearCommand, listCommand } from '../../presets/cli';
import * as presets from '../../presets/index';
import { toLinear } from '../../presets/to-linear';
import { parseEasing } from '../../src/easing/index';
import { registeredDerivative } from '../../src/easing/registry';
import { maxDeviation, readLinear } from './close';

describe('catalog', () => {
  it('lists every preset export once, by its exported function', () => {
    const exported = presets as unknown as Record<string, unknown>;
    for (const entry of presetCatalog) {
      if (entry.kind === 'spring') continue;
      expect(exported[entry.name], entry.name).toBe(entry.easing);
    }
    // The spring entry is spring() with its defaults.
    const s = presets.spring();
    expect(findPreset('spring')?.duration).toBe(s.duration);
    expect(findPreset('spring')?.easing(0.3)).toBe(s.easing(0.3));
    // Every formula preset and the spring carry their exact derivative (the stand-ins are
    // cubicBezier's, whose derivative the easing engine supplies).
    for (const entry of presetCatalog.filter((e) => e.kind !== 'cubic-bezier')) {
      expect(registeredDerivative(entry.easing), `${entry.name}'`).toBeTypeOf('function');
    }
    const names = presetCatalog.map((e) => e.name);
    expect(new Set(names).size).toBe(names.length);
    expect(findPreset('spring')?.kind).toBe('spring');
    expect(findPreset('nope')).toBeUndefined();
  });

  it('covers every family and shape', () => {
    for (const family of [
      'quad',
      'cubic',
      'quart',
      'quint',
      'sine',
      'expo',
      'circ',
      'back',
      'elastic',
      'bounce',
    ]) {
      for (const shape of ['In', 'Out', 'InOut', 'OutIn'])
        expect(findPreset(family + shape), family + shape).toBeDefined();
    }
  });
});

describe('CLI handlers', () => {
  it('linear: a preset name, within the accuracy, and parseable CSS', () => {
    const text = linearCommand(['bounceOut', '--accuracy', '0.01']);
    expect(text).toBe(toLinear(bounceOut, { accuracy: 0.01 }));
    expect(() => parseEasing(text)).not.toThrow();
    const { error } = maxDeviation(readLinear(text).at, bounceOut, 20000);
    expect(error).toBeLessThanOrEqual(0.01);
    expect(linearCommand(['bounceOut', '--accuracy=0.01'])).toBe(text);
  });

  it('linear: any CSS easing text', () => {
    const text = linearCommand(['cubic-bezier(0.3,', '0.1,', '0.2,', '1)']);
    const easing = parseEasing('cubic-bezier(0.3, 0.1, 0.2, 1)');
    expect(maxDeviation(readLinear(text).at, easing, 20000).error).toBeLessThanOrEqual(0.001);
  });

  it('linear: errors name the problem', () => {
    expect(() => linearCommand([])).toThrow(
      'casteljau linear: expected a preset name or a CSS easing',
    );
    expect(() => linearCommand(['nope'])).toThrow(SyntaxError);
    expect(() => linearCommand(['quadIn', '--accuracy', 'x'])).toThrow(
      'casteljau linear: --accuracy must be a number > 0, got "x"',
    );
    expect(() => linearCommand(['steps(4)'])).toThrow('cannot be certified');
  });

  it('fit: prints the cubic-bezier and its error, or says why not', () => {
    const out = fitCommand(['quadInOut']);
    expect(out).toMatch(/^cubic-bezier\([-0-9., ]+\) \/\* max error [0-9.e-]+ \*\/$/);
    expect(() => fitCommand(['bounceOut'])).toThrow(/no cubic-bezier\(\) within 0.01 of bounceOut/);
  });

  it('list: one line per preset with kind and formula', () => {
    const lines = listCommand().split('\n');
    expect(lines).toHaveLength(presetCatalog.length);
    expect(lines[0]).toMatch(/^quadIn\s+formula\s+x²$/);
    expect(lines.find((l) => l.startsWith('easeInOutBack'))).toContain(
      '≈ backInOut, max error 0.05532',
    );
  });
});
