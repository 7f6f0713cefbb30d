/**
 * Chromium's own outputs (test/fixtures/chromium-easing.json, recorded by
 * scripts/fixtures-chromium.mjs from a real Chromium): parsing and serialization equal
 * Chromium's on every `parse` entry, and steps()/linear()/keyword samples equal Chromium's
 * outputs bit for bit in `compat: 'chromium'` mode. The default mode is identical for steps()
 * (same arithmetic, including the before flag and inputs outside [0, 1]); for linear() it jumps
 * at exactly the same inputs (same segment choice) and interpolates in progress units instead of
 * Chromium's percent arithmetic, within 2^-44 relative (steep extrapolations amplify the
 * last-bit differences of the stored inputs).
 */
import fs from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseEasing, tryParseEasing } from '../../src/easing/parse';
import { serializeEasing } from '../../src/easing/serialize';

const revive = (_key: string, value: unknown) =>
  value === 'Infinity'
    ? Number.POSITIVE_INFINITY
    : value === '-Infinity'
      ? Number.NEGATIVE_INFINITY
      : value;
const fixture = JSON.parse(
  fs.readFileSync(new URL('../fixtures/chromium-easing.json', import.meta.url), 'utf8'),
  revive,
) as {
  chromium: string;
  samples: { easing: string; inputs: number[]; outputs: number[]; before: boolean; via: string }[];
  parse: { text: string; serialized: string | null }[];
};

const isCubic = (text: string) => /^\s*cubic-bezier\(/i.test(text);

describe(`Chromium ${fixture.chromium} fixtures`, () => {
  it(`parse + serialize equal Chromium on all ${fixture.parse.length} parse entries`, () => {
    const mismatches: string[] = [];
    for (const { text, serialized } of fixture.parse) {
      const easing = tryParseEasing(text);
      const ours = easing === undefined ? null : serializeEasing(easing);
      if (ours !== serialized)
        mismatches.push(`${JSON.stringify(text)}: ours ${ours}, Chromium ${serialized}`);
    }
    expect(mismatches).toEqual([]);
  });

  const samples = fixture.samples.filter((s) => !isCubic(s.easing));
  it(`steps/linear/keyword samples are bit-identical in chromium mode (${samples.length} easings)`, () => {
    const mismatches: string[] = [];
    let count = 0;
    for (const s of samples) {
      const easing = parseEasing(s.easing, { compat: 'chromium' });
      s.inputs.forEach((x, k) => {
        count++;
        const y = easing(x, s.before);
        if (!Object.is(y, s.outputs[k]) && !(y === 0 && s.outputs[k] === 0)) {
          mismatches.push(
            `${s.easing} at ${x}${s.before ? ' (before)' : ''}: ours ${y}, Chromium ${s.outputs[k]}`,
          );
        }
      });
    }
    expect(mismatches.slice(0, 20)).toEqual([]);
    expect(count).toBeGreaterThan(1000);
  });

  it('the default mode equals Chromium for steps() and keywords other than ease*, and linear() to 2^-44', () => {
    const mismatches: string[] = [];
    for (const s of samples) {
      // The one intended difference: for jump-both at 2^31 − 1 steps Chromium keeps
      // jumps = count (its int overflow guard); the default mode keeps the spec's count + 1.
      if (/^steps\(2147483647, jump-both\)$/.test(s.easing)) continue;
      const easing = parseEasing(s.easing);
      const linearFunction = /^\s*linear\(/i.test(s.easing);
      const bezierKeyword = /^\s*ease/i.test(s.easing);
      s.inputs.forEach((x, k) => {
        const y = easing(x, s.before);
        const expected = s.outputs[k] as number;
        const tolerance = linearFunction
          ? 2 ** -44 * Math.max(1, Math.abs(expected)) // steep extrapolations amplify the ulp-level input differences
          : bezierKeyword
            ? 1e-6 // Chromium's solver stops at |Δx| < 1e-7; ours is exact
            : 0;
        if (!(Math.abs(y - expected) <= tolerance)) {
          mismatches.push(
            `${s.easing} at ${x}${s.before ? ' (before)' : ''}: ours ${y}, Chromium ${expected}, tolerance ${tolerance}`,
          );
        }
      });
    }
    expect(mismatches.slice(0, 20)).toEqual([]);
  });
});
