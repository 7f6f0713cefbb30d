import { describe, expect, it } from 'vitest';
import { easeIn } from '../../src/easing/keywords';
import { parseEasing } from '../../src/easing/parse';
import type { EasingFunction } from '../../src/easing/types';
import { normalizeTiming } from '../../src/timing/normalize';
import type { EffectTiming } from '../../src/timing/types';

/** Untyped input, as JavaScript callers can pass. */
function bad(input: Record<string, unknown>): EffectTiming {
  return input as EffectTiming;
}

describe('normalizeTiming: defaults and derived times', () => {
  it('fills every default of EffectTiming', () => {
    const t = normalizeTiming({});
    expect({ ...t, easing: undefined }).toEqual({
      delay: 0,
      endDelay: 0,
      duration: 0,
      iterations: 1,
      iterationStart: 0,
      direction: 'normal',
      fill: 'auto',
      easing: undefined,
      easingText: 'linear',
      activeDuration: 0,
      endTime: 0,
    });
    expect([t.easing(0), t.easing(0.25), t.easing(1)]).toEqual([0, 0.25, 1]);
  });

  it('keeps the values given and computes activeDuration and endTime', () => {
    const t = normalizeTiming({
      delay: 250,
      endDelay: -100,
      duration: 400,
      iterations: 2.5,
      iterationStart: 0.25,
      direction: 'alternate-reverse',
      fill: 'both',
    });
    expect([
      t.delay,
      t.endDelay,
      t.duration,
      t.iterations,
      t.iterationStart,
      t.direction,
      t.fill,
    ]).toEqual([250, -100, 400, 2.5, 0.25, 'alternate-reverse', 'both']);
    expect([t.activeDuration, t.endTime]).toEqual([1000, 1150]);
  });

  it('duration "auto" is 0; 0 × ∞ is 0; the end time is never negative', () => {
    expect(normalizeTiming({ duration: 'auto', iterations: 3 }).activeDuration).toBe(0);
    const inf = Number.POSITIVE_INFINITY;
    expect(normalizeTiming({ duration: 0, iterations: inf }).activeDuration).toBe(0);
    expect(normalizeTiming({ duration: inf, iterations: 0 }).activeDuration).toBe(0);
    expect(normalizeTiming({ duration: inf, iterations: 2 }).activeDuration).toBe(inf);
    expect(normalizeTiming({ duration: 100, iterations: inf, endDelay: -1e9 }).endTime).toBe(inf);
    expect(normalizeTiming({ duration: 100, delay: -500, endDelay: -10 }).endTime).toBe(0);
  });

  it("parses CSS text with parseEasing in the requested mode and keeps Chromium's text", () => {
    const text = 'cubic-bezier(0.1, 0.7, 0.3, 0.9)';
    const exact = parseEasing(text);
    const chromium = parseEasing(text, { compat: 'chromium' });
    const a = normalizeTiming({ easing: text });
    const b = normalizeTiming({ easing: text }, { compat: 'chromium' });
    const xs = [0, 0.1, 0.25, 0.5, 0.73, 0.9, 1];
    expect(xs.map((x) => a.easing(x))).toEqual(xs.map((x) => exact(x)));
    expect(xs.map((x) => b.easing(x))).toEqual(xs.map((x) => chromium(x)));
    expect([a.easingText, b.easingText]).toEqual([text, text]);
    expect(normalizeTiming({ easing: 'step-end' }).easingText).toBe('steps(1)');
    expect(normalizeTiming({ easing: 'EASE-in' }).easingText).toBe('ease-in');
    expect(normalizeTiming({ easing: 'linear(0, 0.25 75%, 1)' }).easingText).toBe(
      'linear(0 0%, 0.25 75%, 1 100%)',
    );
  });

  it('step easings keep the before flag', () => {
    const t = normalizeTiming({ easing: 'steps(2, jump-start)' });
    expect([
      t.easing(0.5, false),
      t.easing(0.5, true),
      t.easing(0, true),
      t.easing(0, false),
    ]).toEqual([1, 0.5, 0, 0.5]);
  });

  it('serializes an easing function casteljau built', () => {
    expect(normalizeTiming({ easing: easeIn }).easingText).toBe('ease-in');
    expect(normalizeTiming({ easing: parseEasing('steps(3, jump-none)') }).easingText).toBe(
      'steps(3, jump-none)',
    );
  });

  it('uses an easing function as it is and has no text for an unknown function', () => {
    const easing: EasingFunction = (x) => x * x;
    const t = normalizeTiming({ easing });
    expect(t.easing).toBe(easing);
    expect(t.easingText).toBeUndefined();
  });
});

describe('normalizeTiming: rejects what Chromium rejects, with a TypeError naming the field', () => {
  const cases: [Record<string, unknown>, string][] = [
    [
      { delay: Number.POSITIVE_INFINITY },
      'delay must be a finite number of milliseconds, got Infinity',
    ],
    [{ delay: Number.NaN }, 'delay must be a finite number of milliseconds, got NaN'],
    [{ delay: '5' }, 'delay must be a finite number of milliseconds, got "5"'],
    [
      { endDelay: Number.NEGATIVE_INFINITY },
      'endDelay must be a finite number of milliseconds, got -Infinity',
    ],
    [{ duration: -1 }, 'duration must be a number ≥ 0 (Infinity allowed) or "auto", got -1'],
    [
      { duration: Number.NaN },
      'duration must be a number ≥ 0 (Infinity allowed) or "auto", got NaN',
    ],
    [
      { duration: 'Auto' },
      'duration must be a number ≥ 0 (Infinity allowed) or "auto", got "Auto"',
    ],
    [
      { duration: Number.NEGATIVE_INFINITY },
      'duration must be a number ≥ 0 (Infinity allowed) or "auto", got -Infinity',
    ],
    [{ iterations: -1 }, 'iterations must be a number ≥ 0 (Infinity allowed), got -1'],
    [{ iterations: Number.NaN }, 'iterations must be a number ≥ 0 (Infinity allowed), got NaN'],
    [{ iterationStart: -0.5 }, 'iterationStart must be a finite number ≥ 0, got -0.5'],
    [
      { iterationStart: Number.POSITIVE_INFINITY },
      'iterationStart must be a finite number ≥ 0, got Infinity',
    ],
    [{ iterationStart: Number.NaN }, 'iterationStart must be a finite number ≥ 0, got NaN'],
    [
      { direction: 'backwards' },
      'direction must be one of "normal", "reverse", "alternate", "alternate-reverse", got "backwards"',
    ],
    [
      { fill: 'forward' },
      'fill must be one of "none", "forwards", "backwards", "both", "auto", got "forward"',
    ],
    [{ easing: 5 }, 'easing must be a CSS easing function or an easing function, got 5'],
    [{ easing: null }, 'easing must be a CSS easing function or an easing function, got null'],
    [{ iterations: null }, 'iterations must be a number ≥ 0 (Infinity allowed), got null'],
    [{ iterationStart: null }, 'iterationStart must be a finite number ≥ 0, got null'],
    [{ duration: null }, 'duration must be a number ≥ 0 (Infinity allowed) or "auto", got null'],
    [{ delay: null }, 'delay must be a finite number of milliseconds, got null'],
  ];
  for (const [input, message] of cases) {
    it(`${JSON.stringify(input, (_k, v) => (typeof v === 'number' && !Number.isFinite(v) ? String(v) : v))}`, () => {
      expect(() => normalizeTiming(bad(input))).toThrow(
        new TypeError(`normalizeTiming: ${message}`),
      );
    });
  }

  it('rejects unparseable easing text with a TypeError quoting it, the SyntaxError as cause', () => {
    for (const text of [
      '',
      'bogus',
      'cubic-bezier(2, 0, 1, 1)',
      'steps(0)',
      'linear(1)',
      'ease, linear',
    ]) {
      let caught: unknown;
      try {
        normalizeTiming({ easing: text });
      } catch (error) {
        caught = error;
      }
      expect(caught, text).toBeInstanceOf(TypeError);
      const error = caught as TypeError;
      expect(
        error.message.startsWith(
          `normalizeTiming: easing must be a CSS easing function or an easing function, got ${JSON.stringify(text)}: `,
        ),
      ).toBe(true);
      expect(error.cause).toBeInstanceOf(SyntaxError);
    }
  });

  it('rejects an unknown compat mode', () => {
    expect(() => normalizeTiming({}, { compat: 'webkit' as 'chromium' })).toThrow(
      new RangeError(
        'normalizeTiming: options.compat must be "chromium" or undefined, got "webkit"',
      ),
    );
  });

  it('rejects a non-object', () => {
    expect(() => normalizeTiming(null as unknown as EffectTiming)).toThrow(
      new TypeError('normalizeTiming: input must be an EffectTiming object, got null'),
    );
  });

  it('accepts the edges: -0 and ∞ durations, 0 and ∞ iterations, negative delays', () => {
    const inf = Number.POSITIVE_INFINITY;
    expect(() =>
      normalizeTiming({ duration: -0, iterations: 0, delay: -5, endDelay: -5 }),
    ).not.toThrow();
    expect(() =>
      normalizeTiming({ duration: inf, iterations: inf, iterationStart: 0 }),
    ).not.toThrow();
  });

  it('checks in Chromium order: bindings (alphabetical members) first, then TimingInput::Update', () => {
    const first = (input: Record<string, unknown>): string => {
      try {
        normalizeTiming(bad(input));
      } catch (error) {
        return (error as Error).message.split(':')[1]?.trim().split(' ')[0] ?? '';
      }
      return 'none';
    };
    // the bindings convert delay, direction, endDelay, fill, iterationStart (finite) in that order
    expect(first({ iterations: -1, delay: Number.NaN })).toBe('delay');
    expect(first({ fill: 'x', direction: 'y' })).toBe('direction');
    expect(first({ duration: -1, endDelay: Number.NaN })).toBe('endDelay');
    expect(first({ iterationStart: -1, fill: 'x' })).toBe('fill');
    // then iterationStart ≥ 0, iterations, duration, easing
    expect(first({ easing: 5, duration: -1, iterations: -1, iterationStart: -1 })).toBe(
      'iterationStart',
    );
    expect(first({ easing: 5, duration: -1, iterations: -1 })).toBe('iterations');
    expect(first({ easing: 5, duration: -1 })).toBe('duration');
  });
});
