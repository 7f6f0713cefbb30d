import fs from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { ease } from '../../src/easing/keywords';
import { piecewiseLinear } from '../../src/easing/linear';
import { parseEasing, tryParseEasing } from '../../src/easing/parse';
import { describeEasing } from '../../src/easing/registry';
import { serializeEasing } from '../../src/easing/serialize';
import { steps } from '../../src/easing/steps';

// Fixed seed and no shrinking marathon: a failing property reports at once and replays the same.
fc.configureGlobal({ seed: 20261213, endOnFailure: true });

const probe = JSON.parse(
  fs.readFileSync(new URL('./chromium-parse-probe.json', import.meta.url), 'utf8'),
) as { chromium: string; entries: { text: string; serialized: string | null }[] };

/**
 * Strings Chromium accepts that parseEasing rejects on purpose: units whose value depends on the
 * page (font metrics, viewport, container). Every other probe entry must match Chromium.
 */
const KNOWN_GAPS = /\d(ex|ch|lh|cap|ic|rlh|rex|vw|vh|svw|dvh|vmin|cqw)\b/;

/**
 * Trigonometric and other transcendental functions go through Math.sin etc. instead of the C
 * library Chromium links; the argument reduction is Blink's, but a result may still differ from
 * Chrome's in the last bits (tan(252deg): 12 ulps).
 */
const TRANSCENDENTAL = /\b(sin|cos|tan|asin|acos|atan|atan2|exp|log|pow|sqrt|hypot)\(/i;

/** The same text with every number equal to within 64 units in the last place (1.4e-14 relative). */
function closeNumbers(a: string, b: string): boolean {
  const pattern = /-?\d+(\.\d+)?(e[+-]?\d+)?/gi;
  const na = a.match(pattern) ?? [];
  const nb = b.match(pattern) ?? [];
  if (a.replace(pattern, '#') !== b.replace(pattern, '#') || na.length !== nb.length) return false;
  return na.every((x, k) => {
    const u = Number(x);
    const v = Number(nb[k]);
    return Math.abs(u - v) <= 64 * Number.EPSILON * Math.max(Math.abs(u), Math.abs(v));
  });
}

describe(`parseEasing against Chromium (${probe.chromium})`, () => {
  it('accepts and serializes every probed string as Chromium does', () => {
    const mismatches: string[] = [];
    let checked = 0;
    for (const { text, serialized } of probe.entries) {
      if (serialized === 'crash' || KNOWN_GAPS.test(text)) continue;
      checked++;
      const easing = tryParseEasing(text);
      const ours = easing === undefined ? null : serializeEasing(easing);
      if (ours === serialized) continue;
      if (
        ours !== null &&
        serialized !== null &&
        TRANSCENDENTAL.test(text) &&
        closeNumbers(ours, serialized)
      ) {
        continue;
      }
      mismatches.push(`${JSON.stringify(text)}: ours ${ours}, Chromium ${serialized}`);
    }
    expect(mismatches).toEqual([]);
    expect(checked).toBeGreaterThan(1300);
  });

  it('rejects the known gaps and the inputs that crash Chromium’s renderer', () => {
    const gaps = probe.entries.filter((e) => e.serialized === 'crash' || KNOWN_GAPS.test(e.text));
    expect(gaps.length).toBeGreaterThan(15);
    for (const { text } of gaps) expect(() => parseEasing(text), text).toThrow(SyntaxError);
  });
});

describe('parseEasing', () => {
  it('builds the functions the text names', () => {
    expect(parseEasing('ease')).toBe(ease);
    const c = parseEasing('cubic-bezier(0.1, 0.7, 1.0, 0.1)');
    const ref = cubicBezier(0.1, 0.7, 1, 0.1);
    for (const x of [0, 0.3, 0.8, 1, 1.5]) expect(c(x)).toBe(ref(x));
    const s = parseEasing('steps(4, jump-both)');
    const sref = steps(4, 'jump-both');
    for (const x of [0, 0.25, 0.5, 1]) {
      expect(s(x)).toBe(sref(x));
      expect(s(x, true)).toBe(sref(x, true));
    }
    const l = parseEasing('linear(0, 0.25 75%, 1)');
    const lref = piecewiseLinear([0, { output: 0.25, input: 0.75 }, 1]);
    for (const x of [-0.5, 0, 0.3, 0.75, 0.9, 1, 2]) expect(l(x)).toBe(lref(x));
  });

  it('applies Chromium’s computed-value rules to math functions', () => {
    expect(describeEasing(parseEasing('steps(calc(5 / 2), start)'))).toEqual({
      type: 'steps',
      count: 3,
      position: 'start',
    });
    expect(describeEasing(parseEasing('steps(calc(-10))'))).toMatchObject({ count: 1 });
    expect(describeEasing(parseEasing('steps(calc(infinity))'))).toMatchObject({
      count: 2147483647,
    });
    expect(describeEasing(parseEasing('steps(calc(1em / 16px), jump-none)'))).toMatchObject({
      count: 2,
    });
    expect(
      describeEasing(parseEasing('cubic-bezier(0.5, calc(NaN), 0.5, calc(-infinity))')),
    ).toEqual({
      type: 'cubic-bezier',
      x1: 0.5,
      y1: 0,
      x2: 0.5,
      y2: -Number.MAX_VALUE,
    });
    expect(describeEasing(parseEasing('cubic-bezier(0.5, 1e39, 0.5, 1)'))).toMatchObject({
      y1: 3.4028234663852886e38,
    });
    expect(serializeEasing(parseEasing('steps(calc(1s / 1ms))'))).toBe('steps(1000)');
    expect(serializeEasing(parseEasing('steps(round(up, calc(10 / 4)))'))).toBe('steps(3)');
  });

  it('throws SyntaxError quoting the text and the position of the fault', () => {
    expect(() => parseEasing('steps(0)')).toThrow(
      new SyntaxError('parseEasing: steps() needs a positive integer at position 6 in "steps(0)"'),
    );
    expect(() => parseEasing('cubic-bezier(0.1, 0, 4, 0.4)')).toThrow(
      new SyntaxError(
        'parseEasing: cubic-bezier() x2 must be in [0, 1], got 4 at position 21 in "cubic-bezier(0.1, 0, 4, 0.4)"',
      ),
    );
    expect(() => parseEasing('ease out')).toThrow(
      new SyntaxError('parseEasing: unexpected text after the easing at position 5 in "ease out"'),
    );
    expect(() => parseEasing('')).toThrow(
      new SyntaxError('parseEasing: empty easing at position 0 in ""'),
    );
    expect(() => parseEasing('steps(calc(1 +2))')).toThrow(
      /at position 13 in "steps\(calc\(1 \+2\)\)"$/,
    );
    expect(() => parseEasing('linear(0)')).toThrow(/linear\(\) needs at least 2 stops/);
    expect(() => parseEasing(`steps(${'calc('.repeat(200)}1`)).toThrow(/nest deeper than 100/);
  });

  it('does not mistake Object.prototype keys for units, constants or names', () => {
    for (const text of [
      'steps(calc(1constructor))',
      'steps(calc(constructor))',
      'steps(calc(__proto__ * 2))',
      'steps(toString(1))',
      'steps(2, constructor)',
      'hasOwnProperty',
      'linear(0, valueOf(1))',
    ]) {
      expect(() => parseEasing(text), text).toThrow(SyntaxError);
    }
  });

  it('tokenizes escapes, newlines, NUL and comments as CSS Syntax does, with original offsets', () => {
    // A hex escape swallows one whitespace after it, and CRLF counts as one.
    expect(serializeEasing(parseEasing('Ease\\2D\r\nin-out'))).toBe('ease-in-out');
    expect(serializeEasing(parseEasing('st\\65 ps(2)'))).toBe('steps(2)');
    // An escape at the end of input is U+FFFD, so no keyword.
    expect(() => parseEasing('ease\\')).toThrow(/unknown easing "ease\ufffd" at position 0/);
    // NUL is U+FFFD and keeps the offsets; CR, LF and FF are whitespace at their own offsets.
    expect(() => parseEasing('ease\0')).toThrow(/unknown easing "ease\ufffd" at position 0/);
    expect(() => parseEasing('steps(2)\0')).toThrow(/after the easing at position 8 in/);
    expect(() => parseEasing('steps(2,\r\n\f\rbad)')).toThrow(
      /expected a <step-position> at position 12 in/,
    );
    // A quote starts no easing token: the parser stops at it.
    expect(() => parseEasing('steps(2, "end")')).toThrow(/<step-position> at position 9 in/);
    expect(() => parseEasing('ease "x')).toThrow(/after the easing at position 5 in/);
  });

  it('calc() + and - need whitespace on both sides; comments are not whitespace', () => {
    expect(serializeEasing(parseEasing('steps(calc(1 /**/+ 1))'))).toBe('steps(2)');
    expect(serializeEasing(parseEasing('steps(calc(1/**/ - -1))'))).toBe('steps(2)');
    expect(() => parseEasing('steps(calc(1 +/**/1))')).toThrow(/on both sides.* at position 13 in/);
    expect(() => parseEasing('steps(calc(1/**/+ 1))')).toThrow(/on both sides.* at position 16 in/);
    // A type error in the right operand points at the whitespace after the operator.
    expect(() => parseEasing('steps(calc(1 + 1px))')).toThrow(
      /cannot add a number and a length at position 14 in/,
    );
    expect(() => parseEasing('steps(calc(1 +/**/ 1px))')).toThrow(/length at position 18 in/);
  });

  it('positions survive CRLF preprocessing', () => {
    expect(() => parseEasing('\r\n\r\nbad')).toThrow(/at position 4 in/);
  });

  it('tryParseEasing returns undefined instead of throwing', () => {
    expect(tryParseEasing('nope')).toBeUndefined();
    expect(tryParseEasing(42 as unknown as string)).toBeUndefined();
    expect(tryParseEasing('ease-in')).toBeDefined();
  });

  it('gives one function per text and mode, and keeps no failures', () => {
    const text = 'cubic-bezier(0.2, 0.7, 0.4, 1)';
    const a = parseEasing(text);
    expect(parseEasing(text)).toBe(a);
    expect(tryParseEasing(text)).toBe(a);
    const chromium = parseEasing(text, { compat: 'chromium' });
    expect(chromium).not.toBe(a);
    expect(parseEasing(text, { compat: 'chromium' })).toBe(chromium);
    // Equal easings written differently are different texts, and still describe one easing.
    const b = parseEasing('CUBIC-BEZIER(.2, .7, .4, 1)');
    expect(b).not.toBe(a);
    expect(describeEasing(b)).toEqual(describeEasing(a));
    expect(b(0.3)).toBe(a(0.3));
    // A failure is thrown again (with its message) every time.
    for (let i = 0; i < 2; i++) expect(() => parseEasing('steps(0)')).toThrow(SyntaxError);
    // Past its limit the cache starts over; every answer stays right.
    for (let n = 1; n <= 200; n++) {
      const f = parseEasing(`steps(${n})`);
      expect(f(0.999)).toBe(Math.floor(0.999 * n) / n);
    }
    const again = parseEasing(text);
    expect(again(0.3)).toBe(a(0.3));
    expect(describeEasing(again)).toEqual(describeEasing(a));
  });

  it('rejects non-strings and bad options with TypeError/RangeError', () => {
    expect(() => parseEasing(42 as unknown as string)).toThrow(
      new TypeError('parseEasing: text must be a string, got 42'),
    );
    expect(() => parseEasing('ease', { compat: 'webkit' as 'chromium' })).toThrow(RangeError);
  });

  it('chromium mode builds Chromium’s functions', () => {
    const c = parseEasing('cubic-bezier(0.3, 0.1, 0.6, 1.2)', { compat: 'chromium' });
    const ref = cubicBezier(0.3, 0.1, 0.6, 1.2, { compat: 'chromium' });
    for (const x of [0.01, 0.3, 0.7, 0.99]) expect(c(x)).toBe(ref(x));
    const l = parseEasing('linear(0, 1.3, 1, 0.92, 1)', { compat: 'chromium' });
    const lref = piecewiseLinear([0, 1.3, 1, 0.92, 1], { compat: 'chromium' });
    for (const x of [0.1, 0.3, 0.55, 0.9]) expect(l(x)).toBe(lref(x));
  });

  it('round-trips: parse(serialize(parse(s))) describes the same easing', () => {
    const num = fc.double({ min: -5, max: 5, noNaN: true });
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    const easing = fc.oneof(
      fc.constantFrom(
        'linear',
        'ease',
        'ease-in',
        'ease-out',
        'ease-in-out',
        'step-start',
        'step-end',
      ),
      fc.tuple(unit, num, unit, num).map(([a, b, c, d]) => `cubic-bezier(${a}, ${b}, ${c}, ${d})`),
      fc
        .tuple(
          fc.integer({ min: 2, max: 1e6 }),
          fc.constantFrom('', ', start', ', end', ', jump-none', ', jump-both', ', jump-start'),
        )
        .map(([n, p]) => `steps(${n}${p})`),
      fc
        .array(fc.tuple(num, fc.option(fc.double({ min: -50, max: 150, noNaN: true }))), {
          minLength: 2,
          maxLength: 8,
        })
        .map(
          (stops) =>
            `linear(${stops.map(([o, p]) => (p === null ? `${o}` : `${o} ${p}%`)).join(', ')})`,
        ),
    );
    fc.assert(
      fc.property(easing, (text) => {
        const a = parseEasing(text);
        const s = serializeEasing(a);
        const b = parseEasing(s);
        expect(serializeEasing(b)).toBe(s);
        // step-start/step-end come back as steps(1, …), which Chromium prints them as.
        if (!text.startsWith('step-')) expect(describeEasing(b)).toEqual(describeEasing(a));
        for (const x of [-0.5, 0, 0.25, 0.5, 1, 1.5]) expect(b(x)).toBe(a(x));
      }),
      { numRuns: 1000 },
    );
  });
});
