import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseEasing } from '../../src/easing/parse';
import type { BeforeFlagEasingFunction } from '../../src/easing/types';
import { computeTiming, createComputedTiming } from '../../src/timing/compute';
import {
  activeAfterBoundary,
  beforeActiveBoundary,
  CHROMIUM_PROGRESS_EPSILON,
  CHROMIUM_RULES,
  calculateActiveDuration,
  calculateActiveTime,
  calculateBeforeFlag,
  calculateCurrentIteration,
  calculateDirectedProgress,
  calculateEndTime,
  calculateOverallProgress,
  calculatePhase,
  calculateSimpleIterationProgress,
  isCurrentDirectionForwards,
  snapLocalTime,
  withinTolerance,
} from '../../src/timing/model';
import { normalizeTiming } from '../../src/timing/normalize';
import type { ComputedTiming, EffectTiming, NormalizedTiming } from '../../src/timing/types';
import wpt from '../fixtures/wpt-easing-vectors.json';
import { referenceSteps, referenceStepsFromText } from './reference-steps';

type Compat = 'chromium' | undefined;
const MODES: readonly Compat[] = [undefined, 'chromium'];

function at(
  input: EffectTiming,
  time: number | null,
  playbackRate = 1,
  compat?: Compat,
): ComputedTiming {
  return computeTiming(normalizeTiming(input), time, { playbackRate, compat });
}

/** progress / currentIteration / phase at one time, in both modes (they agree on these inputs). */
function expectAt(
  input: EffectTiming,
  time: number,
  expected: { progress: number | null; currentIteration: number | null; phase: string },
  playbackRate = 1,
): void {
  for (const compat of MODES) {
    const r = at(input, time, playbackRate, compat);
    const actual = { progress: r.progress, currentIteration: r.currentIteration, phase: r.phase };
    expect(
      actual,
      `${JSON.stringify(input)} at ${time}, rate ${playbackRate}, ${compat ?? 'spec'}`,
    ).toEqual(expected);
  }
}

describe('computeTiming: the worked examples of the specification (duration 1000 ms)', () => {
  const d = 1000;
  it('an iteration boundary inside the active interval starts the next iteration', () => {
    expectAt({ duration: d, iterations: 2 }, 1000, {
      progress: 0,
      currentIteration: 1,
      phase: 'active',
    });
  });
  it('the end of the active interval shows the last iteration at progress 1', () => {
    expectAt({ duration: d, iterations: 2, fill: 'forwards' }, 2000, {
      progress: 1,
      currentIteration: 1,
      phase: 'after',
    });
    expectAt({ duration: d, iterations: 2, fill: 'none' }, 2000, {
      progress: null,
      currentIteration: null,
      phase: 'after',
    });
    expectAt({ duration: d, iterations: 2, fill: 'auto' }, 2000, {
      progress: null,
      currentIteration: null,
      phase: 'after',
    });
  });
  it('fractional iterations hold the fraction after the end; alternate reverses odd iterations', () => {
    expectAt({ duration: d, iterations: 2.5, fill: 'forwards' }, 3000, {
      progress: 0.5,
      currentIteration: 2,
      phase: 'after',
    });
    expectAt({ duration: d, iterations: 1.25, fill: 'forwards', direction: 'alternate' }, 9000, {
      progress: 0.75,
      currentIteration: 1,
      phase: 'after',
    });
  });
  it('iterationStart shifts the iteration boundaries', () => {
    expectAt({ duration: d, iterationStart: 0.5 }, 500, {
      progress: 0,
      currentIteration: 1,
      phase: 'active',
    });
    expectAt({ duration: d, iterationStart: 0.5, fill: 'forwards' }, 1000, {
      progress: 0.5,
      currentIteration: 1,
      phase: 'after',
    });
    expectAt({ duration: d, iterationStart: 0.5, fill: 'backwards', delay: 100 }, 0, {
      progress: 0.5,
      currentIteration: 0,
      phase: 'before',
    });
  });
  it('a zero duration is before, then after, never active', () => {
    const timing: EffectTiming = { duration: 0, iterations: 3, fill: 'both', delay: 100 };
    expectAt(timing, 99, { progress: 0, currentIteration: 0, phase: 'before' });
    expectAt(timing, 100, { progress: 1, currentIteration: 2, phase: 'after' });
    expectAt({ ...timing, direction: 'alternate' }, 100, {
      progress: 1,
      currentIteration: 2,
      phase: 'after',
    });
    expectAt({ ...timing, iterations: 2, direction: 'alternate' }, 100, {
      progress: 0,
      currentIteration: 1,
      phase: 'after',
    });
    // 'auto' is the keyframe effect's intrinsic duration, 0.
    expectAt({ duration: 'auto', fill: 'both' }, 0, {
      progress: 1,
      currentIteration: 0,
      phase: 'after',
    });
  });
  it('infinite iterations never reach the after phase', () => {
    expectAt({ duration: d, iterations: Number.POSITIVE_INFINITY }, 1e9, {
      progress: 0,
      currentIteration: 1e6,
      phase: 'active',
    });
    expectAt({ duration: d, iterations: Number.POSITIVE_INFINITY }, 1e9 + 250, {
      progress: 0.25,
      currentIteration: 1e6,
      phase: 'active',
    });
  });
  it('zero duration with infinite iterations: overall progress ∞, current iteration ∞', () => {
    const timing: EffectTiming = {
      duration: 0,
      iterations: Number.POSITIVE_INFINITY,
      fill: 'forwards',
    };
    expectAt(timing, 0, {
      progress: 1,
      currentIteration: Number.POSITIVE_INFINITY,
      phase: 'after',
    });
    expectAt({ ...timing, iterationStart: 0.25 }, 0, {
      progress: 0.25,
      currentIteration: Number.POSITIVE_INFINITY,
      phase: 'after',
    });
    expectAt({ ...timing, direction: 'alternate' }, 0, {
      progress: 1,
      currentIteration: Number.POSITIVE_INFINITY,
      phase: 'after',
    });
  });
  it('a negative delay starts part-way; a negative end delay cuts the effect short', () => {
    expectAt({ duration: d, delay: -500 }, 0, {
      progress: 0.5,
      currentIteration: 0,
      phase: 'active',
    });
    expectAt({ duration: d, endDelay: -500, fill: 'forwards' }, 500, {
      progress: 0.5,
      currentIteration: 0,
      phase: 'after',
    });
    expectAt({ duration: d, endDelay: -1500, fill: 'forwards' }, 0, {
      progress: 0,
      currentIteration: 0,
      phase: 'after',
    });
    const r = at({ duration: d, endDelay: -1500 }, 0);
    expect([r.activeDuration, r.endTime]).toEqual([1000, 0]);
  });
  it('a negative playback rate moves both boundaries to the other phase', () => {
    expectAt({ duration: d }, 0, { progress: null, currentIteration: null, phase: 'before' }, -1);
    expectAt(
      { duration: d, fill: 'backwards' },
      0,
      { progress: 0, currentIteration: 0, phase: 'before' },
      -1,
    );
    expectAt({ duration: d }, 1000, { progress: 1, currentIteration: 0, phase: 'active' }, -1);
    expectAt({ duration: d }, 0, { progress: 0, currentIteration: 0, phase: 'active' }, 1);
    expectAt({ duration: d }, 1000, { progress: null, currentIteration: null, phase: 'after' }, 1);
    // a rate of 0 counts as forwards
    expectAt({ duration: d }, 1000, { progress: null, currentIteration: null, phase: 'after' }, 0);
  });
  it('an unresolved local time is idle and not in effect', () => {
    for (const compat of MODES) {
      const r = at(
        { duration: d, delay: 20, endDelay: 30, iterations: 2, fill: 'both' },
        null,
        1,
        compat,
      );
      expect(r).toEqual({
        activeDuration: 2000,
        endTime: 2050,
        localTime: null,
        progress: null,
        currentIteration: null,
        phase: 'idle',
        activeTime: null,
        directedProgress: null,
        currentDirection: null,
        beforeFlag: false,
      });
    }
  });
});

describe('computeTiming: infinite durations', () => {
  const inf = Number.POSITIVE_INFINITY;
  it('an infinite iteration duration stays in its first iteration at iterationStart', () => {
    expectAt({ duration: inf }, 5000, { progress: 0, currentIteration: 0, phase: 'active' });
    expectAt({ duration: inf, iterationStart: 2.5 }, 5000, {
      progress: 0.5,
      currentIteration: 2,
      phase: 'active',
    });
    const r = at({ duration: inf, delay: 5 }, 0);
    expect([r.activeDuration, r.endTime]).toEqual([inf, inf]);
  });
  it('0 × ∞ is 0: no iterations of an infinite duration', () => {
    const r = at({ duration: inf, iterations: 0, delay: 100, endDelay: 50, fill: 'forwards' }, 200);
    expect([r.activeDuration, r.endTime, r.phase, r.progress, r.currentIteration]).toEqual([
      0,
      150,
      'after',
      0,
      0,
    ]);
  });
  it('at the end of an infinite active duration (local time +∞) every iteration has elapsed', () => {
    for (const compat of MODES) {
      const forever = at({ duration: 1000, iterations: inf, fill: 'forwards' }, inf, 1, compat);
      expect([forever.phase, forever.progress, forever.currentIteration]).toEqual([
        'after',
        1,
        inf,
      ]);
      const long = at(
        { duration: inf, iterations: 3, iterationStart: 0.5, fill: 'forwards' },
        inf,
        1,
        compat,
      );
      expect([long.phase, long.progress, long.currentIteration]).toEqual(['after', 0.5, 3]);
      const both = at({ duration: inf, iterations: inf, fill: 'forwards' }, inf, 1, compat);
      expect([both.phase, both.progress, both.currentIteration]).toEqual(['after', 1, inf]);
      const minus = at({ duration: 1000, fill: 'backwards' }, Number.NEGATIVE_INFINITY, 1, compat);
      expect([minus.phase, minus.progress, minus.currentIteration]).toEqual(['before', 0, 0]);
    }
  });
  it('rejects a NaN playback rate and an unknown compat', () => {
    const t = normalizeTiming({ duration: 1 });
    expect(() => computeTiming(t, 0, { playbackRate: Number.NaN })).toThrow(
      new RangeError('computeTiming: options.playbackRate must be a number, got NaN'),
    );
    expect(() => computeTiming(t, 0, { compat: 'gecko' as 'chromium' })).toThrow(
      new RangeError('computeTiming: options.compat must be "chromium" or undefined, got "gecko"'),
    );
  });
  it('rejects a NaN local time', () => {
    expect(() => at({ duration: 1 }, Number.NaN)).toThrow(
      new RangeError('computeTiming: localTime must be a number or null, got NaN'),
    );
  });
});

describe('computeTiming: the before flag reaches the easing', () => {
  // A probe easing that records its arguments.
  function probe(): { easing: BeforeFlagEasingFunction; calls: [number, boolean | undefined][] } {
    const calls: [number, boolean | undefined][] = [];
    const easing: BeforeFlagEasingFunction = (x, before) => {
      calls.push([x, before]);
      return x;
    };
    return { easing, calls };
  }
  it('forwards in the before phase, reverse in the after phase, else false', () => {
    const cases: [EffectTiming, number, number, [number, boolean]][] = [
      [{ duration: 100, delay: 10, fill: 'both' }, 0, 1, [0, true]],
      [{ duration: 128, delay: 16, fill: 'both' }, 48, 1, [0.25, false]],
      [{ duration: 100, delay: 10, fill: 'both' }, 200, 1, [1, false]],
      [{ duration: 100, delay: 10, fill: 'both', direction: 'reverse' }, 0, 1, [1, false]],
      [{ duration: 100, delay: 10, fill: 'both', direction: 'reverse' }, 200, 1, [0, true]],
      // the rate's sign acts through the phase: at the start boundary, backwards is 'before'
      [{ duration: 100, delay: 10, fill: 'both' }, 10, -1, [0, true]],
      [{ duration: 100, delay: 10, fill: 'both' }, 10, 1, [0, false]],
      [{ duration: 100, delay: 10, fill: 'both', direction: 'reverse' }, 110, 1, [0, true]],
      [{ duration: 100, delay: 10, fill: 'both', direction: 'reverse' }, 110, -1, [0, false]],
    ];
    for (const [input, time, rate, expected] of cases) {
      for (const compat of MODES) {
        const { easing, calls } = probe();
        const r = computeTiming(normalizeTiming({ ...input, easing }), time, {
          playbackRate: rate,
          compat,
        });
        expect(calls, `${JSON.stringify(input)} at ${time} rate ${rate}`).toEqual([expected]);
        expect(r.beforeFlag).toBe(expected[1]);
      }
    }
  });
  it('steps(1, jump-start) at the start: 0 before, 1 once active', () => {
    const easing = referenceSteps(1, 'jump-start');
    expectAt({ duration: 100, fill: 'both', easing }, -1, {
      progress: 0,
      currentIteration: 0,
      phase: 'before',
    });
    expectAt({ duration: 100, fill: 'both', easing }, 0, {
      progress: 1,
      currentIteration: 0,
      phase: 'active',
    });
    expectAt(
      { duration: 100, fill: 'both', easing },
      0,
      { progress: 0, currentIteration: 0, phase: 'before' },
      -1,
    );
  });
});

describe('computeTiming: WPT timing-model vectors (transformed-progress.html)', () => {
  for (const test of wpt.timing_model) {
    it(test.description, () => {
      const { easing, ...rest } = test.effect as EffectTiming & { easing: string };
      const timing = normalizeTiming({ ...rest, easing: referenceStepsFromText(easing) });
      for (const compat of MODES) {
        for (const { currentTime, progress } of test.conditions) {
          const r = computeTiming(timing, currentTime, { compat });
          expect(r.progress, `${compat ?? 'spec'} at ${currentTime}`).toBe(progress);
        }
      }
    });
  }
});

describe('computeTiming: WPT timing-model vectors through normalizeTiming and parseEasing', () => {
  it('gives every expected progress with the easing given as CSS text', () => {
    for (const test of wpt.timing_model) {
      for (const compat of MODES) {
        const timing = normalizeTiming(test.effect as EffectTiming, { compat });
        for (const { currentTime, progress } of test.conditions) {
          const r = computeTiming(timing, currentTime, { compat });
          expect(r.progress, `${test.description}, ${compat ?? 'spec'} at ${currentTime}`).toBe(
            progress,
          );
        }
      }
    }
  });
});

describe('computeTiming: out parameter', () => {
  it('writes every field into out and returns it, equal to a fresh result', () => {
    const timing = normalizeTiming({
      duration: 400,
      delay: 40,
      iterations: 3,
      direction: 'alternate',
      fill: 'both',
    });
    const out = createComputedTiming();
    for (const compat of MODES) {
      for (const time of [null, -10, 0, 40, 100, 440, 900, 1240, 5000]) {
        const returned = computeTiming(timing, time, { compat }, out);
        expect(returned).toBe(out);
        expect(out).toEqual(computeTiming(timing, time, { compat }));
        expect(Object.keys(out)).toEqual(Object.keys(createComputedTiming()));
      }
    }
  });
});

// ——— property tests ———

/** Dyadic ms values (multiples of 1000/512 ms): exact in ms and in Chromium's seconds. */
const TICK = 1000 / 512;
const dyadic = (min: number, max: number) => fc.integer({ min, max }).map((k) => k * TICK);
const directions = ['normal', 'reverse', 'alternate', 'alternate-reverse'] as const;
const fills = ['none', 'forwards', 'backwards', 'both', 'auto'] as const;

const arbTiming: fc.Arbitrary<EffectTiming> = fc.record({
  delay: dyadic(-600, 600),
  endDelay: dyadic(-600, 600),
  duration: fc.oneof(
    dyadic(0, 800),
    fc.constant<'auto'>('auto'),
    fc.constant(Number.POSITIVE_INFINITY),
  ),
  iterations: fc.oneof(
    fc.integer({ min: 0, max: 5 }),
    fc.integer({ min: 0, max: 40 }).map((k) => k / 8),
    fc.constant(Number.POSITIVE_INFINITY),
  ),
  iterationStart: fc.integer({ min: 0, max: 24 }).map((k) => k / 8),
  direction: fc.constantFrom(...directions),
  fill: fc.constantFrom(...fills),
});
const arbTime = fc.oneof(dyadic(-3000, 6000), fc.constant(0));
const arbRate = fc.constantFrom(1, -1, 2, -0.5, 0);

function boundaries(t: NormalizedTiming): [number, number] {
  const ba = Math.max(Math.min(t.delay, t.endTime), 0);
  const aa = Math.max(Math.min(t.delay + t.activeDuration, t.endTime), 0);
  return [ba, aa];
}

describe('computeTiming: laws', () => {
  it('with linear easing the progress is in [0, 1] and null exactly when not in effect', () => {
    fc.assert(
      fc.property(
        arbTiming,
        arbTime,
        arbRate,
        fc.constantFrom<Compat>(undefined, 'chromium'),
        (input, time, rate, compat) => {
          const r = at(input, time, rate, compat);
          if (r.activeTime === null) return r.progress === null && r.currentIteration === null;
          return (
            r.progress !== null && r.progress >= 0 && r.progress <= 1 && r.currentIteration !== null
          );
        },
      ),
      { numRuns: 3000 },
    );
  });

  it('the phases partition the time line at the two boundaries, by the sign of the rate', () => {
    fc.assert(
      fc.property(arbTiming, arbTime, arbRate, (input, time, rate) => {
        const timing = normalizeTiming(input);
        const [ba, aa] = boundaries(timing);
        const backwards = rate < 0;
        const expected =
          time < ba || (backwards && time === ba)
            ? 'before'
            : time > aa || (!backwards && time === aa)
              ? 'after'
              : 'active';
        return computeTiming(timing, time, { playbackRate: rate }).phase === expected;
      }),
      { numRuns: 3000 },
    );
  });

  it('the sign of the playback rate matters only exactly on a boundary', () => {
    fc.assert(
      fc.property(
        arbTiming,
        arbTime,
        fc.constantFrom<Compat>(undefined, 'chromium'),
        (input, time, compat) => {
          const timing = normalizeTiming(input, { compat });
          const [ba, aa] = boundaries(timing);
          // chromium: a boundary is everything within 1 µs of it
          const margin = compat === 'chromium' ? 0.001 : 0;
          if (Math.abs(time - ba) <= margin || Math.abs(time - aa) <= margin) return true;
          const forwards = computeTiming(timing, time, { playbackRate: 1, compat });
          const backwards = computeTiming(timing, time, { playbackRate: -1, compat });
          expect(backwards).toEqual(forwards);
          return true;
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('phases never go backwards as the local time increases', () => {
    const order = { before: 0, active: 1, after: 2, idle: -1 };
    fc.assert(
      fc.property(arbTiming, arbTime, arbTime, arbRate, (input, a, b, rate) => {
        const timing = normalizeTiming(input);
        const [lo, hi] = a <= b ? [a, b] : [b, a];
        const pa = computeTiming(timing, lo, { playbackRate: rate }).phase;
        const pb = computeTiming(timing, hi, { playbackRate: rate }).phase;
        return order[pa] <= order[pb];
      }),
      { numRuns: 2000 },
    );
  });

  it('reverse is 1 − normal; alternate is normal on even iterations and reverse on odd ones', () => {
    fc.assert(
      fc.property(arbTiming, arbTime, arbRate, (input, time, rate) => {
        const base = { ...input, direction: 'normal' as const };
        const normal = at(base, time, rate);
        const reverse = at({ ...base, direction: 'reverse' }, time, rate);
        const alternate = at({ ...base, direction: 'alternate' }, time, rate);
        const alternateReverse = at({ ...base, direction: 'alternate-reverse' }, time, rate);
        if (normal.progress === null || normal.currentIteration === null) {
          return (
            reverse.progress === null &&
            alternate.progress === null &&
            alternateReverse.progress === null
          );
        }
        const ci = normal.currentIteration;
        const even = ci === Number.POSITIVE_INFINITY || ci % 2 === 0;
        return (
          reverse.progress === 1 - normal.progress &&
          reverse.currentIteration === ci &&
          alternate.progress === (even ? normal.progress : 1 - normal.progress) &&
          alternateReverse.progress ===
            (ci === Number.POSITIVE_INFINITY || !even ? normal.progress : 1 - normal.progress)
        );
      }),
      { numRuns: 3000 },
    );
  });

  it('iterationStart shift law: starting s iterations in equals running s·duration longer', () => {
    fc.assert(
      fc.property(
        // power-of-two multiples of the tick keep time / duration exact
        fc.integer({ min: 0, max: 9 }).map((k) => 2 ** k * TICK),
        fc.integer({ min: 0, max: 32 }).map((k) => k / 8),
        dyadic(0, 4000),
        fc.constantFrom(...directions),
        (duration, s, time, direction) => {
          const iterations = Number.POSITIVE_INFINITY;
          const shifted = at({ duration, iterations, iterationStart: s, direction }, time);
          const plain = at({ duration, iterations, direction }, time + s * duration);
          return (
            shifted.progress === plain.progress &&
            shifted.currentIteration === plain.currentIteration
          );
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('on dyadic inputs the chromium mode equals the spec mode, except for ∞ iterations in alternate-reverse', () => {
    fc.assert(
      fc.property(arbTiming, arbTime, arbRate, (input, time, rate) => {
        const spec = at(input, time, rate);
        const chromium = at(input, time, rate, 'chromium');
        if (
          spec.currentIteration === Number.POSITIVE_INFINITY &&
          input.direction === 'alternate-reverse'
        ) {
          return chromium.progress === 1 - (spec.progress ?? Number.NaN);
        }
        expect(chromium).toEqual(spec);
        return true;
      }),
      { numRuns: 3000 },
    );
  });
});

// Every Chromium value below was also read from Chromium 156 itself (pause(); playbackRate = r;
// currentTime = t; effect.getComputedTiming()) and agreed field for field.
describe('computeTiming: chromium tolerances, each against the exact procedure', () => {
  it('a local time within 1 µs of the end of the active interval snaps onto it', () => {
    const input: EffectTiming = { duration: 1000, fill: 'forwards' };
    const spec = at(input, 999.9995);
    const chromium = at(input, 999.9995, 1, 'chromium');
    expect([spec.phase, spec.localTime, spec.currentIteration]).toEqual(['active', 999.9995, 0]);
    expect(spec.progress).toBeCloseTo(0.9999995, 15);
    expect([
      chromium.phase,
      chromium.localTime,
      chromium.progress,
      chromium.currentIteration,
    ]).toEqual(['after', 1000, 1, 0]);
    // 2 µs away there is no snap
    expect(at(input, 999.998, 1, 'chromium').phase).toBe('active');
  });
  it('a local time within 1 µs of the start snaps onto it (and backwards that is the before phase)', () => {
    const input: EffectTiming = { duration: 1000, delay: 100 };
    expect(at(input, 100.0005, -1).phase).toBe('active');
    const chromium = at(input, 100.0005, -1, 'chromium');
    expect([chromium.phase, chromium.localTime, chromium.progress]).toEqual(['before', 100, null]);
    expect(at(input, 99.9995, 1).phase).toBe('before');
    expect([
      at(input, 99.9995, 1, 'chromium').phase,
      at(input, 99.9995, 1, 'chromium').progress,
    ]).toEqual(['active', 0]);
  });
  it('an iteration duration of at most 1 µs counts as zero', () => {
    const input: EffectTiming = { duration: 0.0005, iterations: 10000, fill: 'both' };
    // spec: 0.0005 ms is a real duration; 2.50025 ms in is half way through iteration 5000
    const spec = at(input, 2.50025);
    expect([spec.phase, spec.currentIteration]).toEqual(['active', 5000]);
    expect(Math.abs((spec.progress ?? Number.NaN) - 0.5)).toBeLessThan(1e-9);
    // chromium: a zero-length iteration, so the overall progress is the iteration count
    const chromium = at(input, 2.50025, 1, 'chromium');
    expect([chromium.phase, chromium.progress, chromium.currentIteration]).toEqual([
      'active',
      0,
      10000,
    ]);
    // and in the before phase it is 0
    expect(at({ ...input, delay: 10 }, 5, 1, 'chromium').currentIteration).toBe(0);
  });
  it('a simple iteration progress within 2·ε of 0 at the end counts as 0, so it shows 1', () => {
    const iterations = 2 + 2 * Number.EPSILON; // 2.0000000000000004
    const input: EffectTiming = { duration: 1000, iterations, fill: 'forwards' };
    const spec = at(input, 5000);
    const chromium = at(input, 5000, 1, 'chromium');
    expect(spec.currentIteration).toBe(2);
    expect(spec.progress).toBeGreaterThan(0);
    expect(spec.progress).toBeLessThanOrEqual(2 * Number.EPSILON);
    expect([chromium.progress, chromium.currentIteration]).toEqual([1, 1]);
  });
  it('in the after phase a directed progress within 2·ε of 1 snaps to 1 before the easing (crbug 949373)', () => {
    const easing = referenceSteps(2, 'end');
    const input: EffectTiming = {
      duration: 1000,
      iterations: 1 - Number.EPSILON,
      fill: 'forwards',
      easing,
    };
    const spec = at(input, 2000);
    const chromium = at(input, 2000, 1, 'chromium');
    expect(spec.directedProgress).toBe(1 - Number.EPSILON);
    expect(spec.progress).toBe(0.5);
    expect(chromium.progress).toBe(1);
  });
  it('an infinite current iteration is even in Chromium, so alternate-reverse plays it in reverse', () => {
    const input: EffectTiming = {
      duration: 0,
      iterations: Number.POSITIVE_INFINITY,
      direction: 'alternate-reverse',
      fill: 'forwards',
    };
    const spec = at(input, 0);
    const chromium = at(input, 0, 1, 'chromium');
    expect([spec.currentIteration, spec.currentDirection, spec.progress]).toEqual([
      Number.POSITIVE_INFINITY,
      'forwards',
      1,
    ]);
    expect([chromium.currentIteration, chromium.currentDirection, chromium.progress]).toEqual([
      Number.POSITIVE_INFINITY,
      'reverse',
      0,
    ]);
  });
  it('times are kept in seconds: the reported times are (t / 1000) × 1000', () => {
    const t = 0.123;
    const expected = (t / 1000) * 1000; // 0.12300000000000001
    expect(expected).not.toBe(t);
    expect(at({ duration: 1000, delay: 5 }, t, 1, 'chromium').localTime).toBe(expected);
    expect(at({ duration: 1000, delay: 5 }, t).localTime).toBe(t);
    // active duration: ((0.3 / 1000) × 3) × 1000 = 0.9 in Chromium, 0.3 × 3 = 0.8999999999999999 exactly
    expect(at({ duration: 0.3, iterations: 3 }, 0, 1, 'chromium').activeDuration).toBe(0.9);
    expect(at({ duration: 0.3, iterations: 3 }, 0).activeDuration).toBe(0.8999999999999999);
    // and the progress: (0.123 / 1000) / (0.3 / 1000) against 0.123 / 0.3
    expect(at({ duration: 0.3, iterations: 3 }, 0.123, 1, 'chromium').progress).toBe(
      0.123 / 1000 / (0.3 / 1000),
    );
    expect(0.123 / 1000 / (0.3 / 1000)).toBe(0.4100000000000001);
    expect(at({ duration: 0.3, iterations: 3 }, 0.123).progress).toBe(0.41000000000000003);
  });
});

describe('the examples of docs/timing.md', () => {
  it('opening example', () => {
    const timing = normalizeTiming({
      duration: 1000,
      iterations: 2,
      direction: 'alternate',
      fill: 'both',
      easing: 'ease-out',
    });
    expect(computeTiming(timing, 1250).progress).toBe(parseEasing('ease-out')(0.75));
    expect(computeTiming(timing, 1250).currentIteration).toBe(1);
    expect(computeTiming(timing, 5000).phase).toBe('after');
  });
  it('computeTiming example', () => {
    const t = normalizeTiming({ duration: 1000, fill: 'backwards' });
    expect(computeTiming(t, 0, { playbackRate: -1 }).phase).toBe('before');
    expect(computeTiming(t, 0).phase).toBe('active');
  });
  it('step examples', () => {
    expect(calculateActiveDuration(0, Number.POSITIVE_INFINITY)).toBe(0);
    expect(calculateEndTime(0, 1000, -2000)).toBe(0);
    expect(snapLocalTime(999.9995, 0, 1000, false, 0.001)).toBe(1000);
    expect(snapLocalTime(999.9995, 0, 1000, false, 0)).toBe(999.9995);
    expect(calculatePhase(0, 0, 1000, true)).toBe('before');
    expect(calculateSimpleIterationProgress(2, 'after', 2000, 2000, 2, 0)).toBe(1);
    expect(calculateCurrentIteration('after', 2, 2, 1)).toBe(1);
    expect(isCurrentDirectionForwards(1, 'alternate')).toBe(false);
    expect(calculateDirectedProgress(0.25, false)).toBe(0.75);
    expect(beforeActiveBoundary(-500, 1000)).toBe(0);
    expect(activeAfterBoundary(0, 1000, 500)).toBe(500);
    expect(calculatePhase(0, 0, 1000, false)).toBe('active');
    expect(calculateActiveTime('after', 5000, 0, 1000, 'both')).toBe(1000);
    expect(calculateOverallProgress('after', 0, 0, 3, 0)).toBe(3);
    expect(isCurrentDirectionForwards(Number.POSITIVE_INFINITY, 'alternate-reverse')).toBe(true);
    expect(
      isCurrentDirectionForwards(Number.POSITIVE_INFINITY, 'alternate-reverse', CHROMIUM_RULES),
    ).toBe(false);
    expect(CHROMIUM_PROGRESS_EPSILON).toBe(4.440892098500626e-16);
    expect([calculateBeforeFlag('before', true), calculateBeforeFlag('after', false)]).toEqual([
      true,
      true,
    ]);
    expect([calculateBeforeFlag('after', true), calculateBeforeFlag('before', false)]).toEqual([
      false,
      false,
    ]);
    expect([
      withinTolerance(Number.POSITIVE_INFINITY, Number.POSITIVE_INFINITY, 0),
      withinTolerance(1, 1.5, 0.4),
    ]).toEqual([true, false]);
  });
});
