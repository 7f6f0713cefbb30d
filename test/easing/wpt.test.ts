/**
 * Conformance with the web-platform-tests vectors in test/fixtures/wpt-easing-vectors.json that
 * concern steps(), linear(), the keywords and parsing/serialization (cubic-bezier accuracy and
 * the Solve/Slope unit vectors are cubic-bezier.test.ts's business). Where this WPT copy and
 * Chromium 156 disagree, the test says so and follows Chromium (see test/easing/
 * chromium-parse-probe.json for what Chromium itself returned).
 */
import fs from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseEasing, tryParseEasing } from '../../src/easing/parse';
import { serializeEasing } from '../../src/easing/serialize';

interface OutputVector {
  easing: string;
  inner_easing?: string;
  input: number;
  intermediate?: number;
  expected: number;
  tolerance: number;
  before_flag?: boolean;
  equivalent_to?: string;
  superseded?: boolean;
  file: string;
}
interface ValidVector {
  input: string;
  serialized: string;
  context: string;
  superseded?: boolean;
}
interface EngineVector {
  easing: string;
  input: number;
  expected: number;
  tolerance: number;
  function: string;
  before_flag?: boolean;
}
const wpt = JSON.parse(
  fs.readFileSync(new URL('../fixtures/wpt-easing-vectors.json', import.meta.url), 'utf8'),
) as {
  output: OutputVector[];
  valid: ValidVector[];
  invalid: string[];
  invalid_detail: { input: string; context: string }[];
  crash_safety: { input: string }[];
  engine_unit_vectors: EngineVector[];
};
const chromium = new Map<string, string | null>(
  (
    JSON.parse(
      fs.readFileSync(new URL('./chromium-parse-probe.json', import.meta.url), 'utf8'),
    ) as { entries: { text: string; serialized: string | null }[] }
  ).entries.map((e) => [e.text, e.serialized]),
);

/** WPT expectations Chromium 156 does not meet; we follow Chromium. */
const CHROMIUM_DIFFERS: Record<string, string> = {
  // WPT: calc() x values are clamped at computed time. Chromium checks x ∈ [0, 1] on the
  // calc() result at parse time and rejects the string.
  'cubic-bezier(calc(-2), calc(0.7 / 2), calc(1.5), calc(0))': 'rejected by Chromium',
  // WPT: the count is clamped to 2 at computed time. Chromium resolves calc(1) at parse time
  // and rejects jump-none with fewer than 2 steps.
  'steps(calc(1), jump-none)': 'rejected by Chromium',
  // A comma-separated list is the CSS property's grammar; a Web Animations easing is one
  // function, and WPT's own easing-tests.js lists 'ease-in-out, ease-out' as invalid.
  'linear, ease, linear': 'a list, not one easing',
};

const live = (v: { superseded?: boolean }) => v.superseded !== true;

describe('WPT output vectors', () => {
  const vectors = wpt.output.filter(live).filter((v) => !v.easing.startsWith('cubic-bezier'));
  it(`has the vectors (${vectors.length})`, () => {
    expect(vectors.length).toBeGreaterThan(150);
  });
  for (const v of vectors) {
    const name = `${v.inner_easing ? `${v.inner_easing} then ` : ''}${v.easing}${v.before_flag ? ' (before)' : ''} at ${v.input}`;
    it(name, () => {
      let x = v.input;
      if (v.inner_easing !== undefined) {
        x = parseEasing(v.inner_easing)(v.input);
        if (v.intermediate !== undefined) {
          expect(Math.abs(x - v.intermediate), `inner ${x} vs ${v.intermediate}`).toBeLessThan(
            1e-9,
          );
        }
      }
      const y = parseEasing(v.easing)(x, v.before_flag === true);
      expect(
        Math.abs(y - v.expected),
        `actual ${y}, expected ${v.expected}, tolerance ${v.tolerance}`,
      ).toBeLessThanOrEqual(v.tolerance + 1e-12);
      if (v.equivalent_to !== undefined) {
        const z = parseEasing(v.equivalent_to)(x, v.before_flag === true);
        expect(Math.abs(y - z), `${y} vs equivalent ${z}`).toBeLessThanOrEqual(1e-12);
      }
    });
  }
});

describe('WPT valid strings', () => {
  for (const v of wpt.valid.filter(live)) {
    const differs = CHROMIUM_DIFFERS[v.input];
    it(`${v.context}: ${JSON.stringify(v.input)}`, () => {
      if (differs !== undefined) {
        expect(chromium.get(v.input), 'the probe shows Chromium rejecting it').toBeNull();
        expect(() => parseEasing(v.input)).toThrow(SyntaxError);
        return;
      }
      const easing = parseEasing(v.input);
      // The specified value keeps the author's text (the CSS property's business); what we
      // owe is the computed / getTiming() serialization.
      if (v.context === 'specified') return;
      const expected =
        v.input.startsWith('linear(') && /\.\d{6}%/.test(v.serialized)
          ? // WPT prints 6 decimals; Chromium's getTiming().easing prints every input with
            // NumberToStringECMAScript (w3c/csswg-drafts#9288). Follow Chromium.
            chromium.get(v.input)
          : v.serialized;
      expect(serializeEasing(easing)).toBe(expected);
    });
  }
  it('the 6-decimal linear() case really is Chromium’s full-precision text', () => {
    expect(
      serializeEasing(
        parseEasing('linear(0, 1.3, 1, 0.92, 1, 0.99, 1, 1.004, 0.998, 1 100% 100%)'),
      ),
    ).toBe(
      'linear(0 0%, 1.3 11.11111111111111%, 1 22.22222222222222%, 0.92 33.33333333333333%, 1 44.44444444444444%, 0.99 55.55555555555556%, 1 66.66666666666667%, 1.004 77.77777777777779%, 0.998 88.88888888888889%, 1 100%, 1 100%)',
    );
  });
});

describe('WPT invalid strings', () => {
  const all = new Set([...wpt.invalid, ...wpt.invalid_detail.map((v) => v.input)]);
  for (const text of all) {
    it(JSON.stringify(text), () => {
      expect(() => parseEasing(text)).toThrow(SyntaxError);
      expect(tryParseEasing(text)).toBeUndefined();
    });
  }
});

describe('WPT crash-safety inputs', () => {
  for (const { input } of wpt.crash_safety) {
    it(JSON.stringify(input), () => {
      const easing = tryParseEasing(input);
      expect(easing === undefined ? null : serializeEasing(easing)).toBe(chromium.get(input));
      if (easing !== undefined) {
        for (const x of [-1, 0, 0.5, 1, 2]) expect(Number.isFinite(easing(x))).toBe(true);
      }
    });
  }
});

describe('Blink unit-test vectors (timing_function_test.cc)', () => {
  const vectors = wpt.engine_unit_vectors.filter(
    (v) => !v.function.startsWith('Solve') && !v.function.startsWith('Slope'),
  );
  for (const v of vectors) {
    it(`${v.easing}${v.before_flag ? ' (before)' : ''} at ${v.input}`, () => {
      for (const compat of [undefined, 'chromium'] as const) {
        const y = parseEasing(v.easing, { compat })(v.input, v.before_flag === true);
        expect(
          Math.abs(y - v.expected),
          `${compat ?? 'default'}: actual ${y}, expected ${v.expected}, tolerance ${v.tolerance}`,
        ).toBeLessThanOrEqual(v.tolerance);
      }
    });
  }
});
