/**
 * Conformance with Chromium's `effect.getComputedTiming()`, recorded by
 * scripts/fixtures-chromium.mjs into test/fixtures/chromium-timing.json.
 *
 * - `compat: "chromium"` must equal every sample exactly (Object.is on numbers, null where null).
 * - The spec mode must equal them too, except at the documented tolerance cases, each of which
 *   is recognised from the inputs alone (not from the outputs) and then checked explicitly.
 *
 * Both modes use the Chromium-mode easing (normalizeTiming with compat "chromium"), so that
 * what is compared is the timing model.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { computeTiming } from '../../src/timing/compute';
import {
  calculateCurrentIteration,
  calculateDirectedProgress,
  calculateOverallProgress,
  calculateSimpleIterationProgress,
  calculateTransformedProgress,
  isCurrentDirectionForwards,
  type ModelRules,
} from '../../src/timing/model';
import { normalizeTiming } from '../../src/timing/normalize';
import type { ComputedTiming, EffectTiming, NormalizedTiming } from '../../src/timing/types';

interface Sample {
  readonly time: number;
  readonly activeDuration: number;
  readonly endTime: number;
  readonly localTime: number | null;
  readonly progress: number | null;
  readonly currentIteration: number | null;
}
interface Case {
  readonly timing: EffectTiming & { readonly easing: string };
  readonly playbackRate: number;
  readonly samples: readonly Sample[];
}

const revive = (_key: string, value: unknown): unknown =>
  value === 'Infinity'
    ? Number.POSITIVE_INFINITY
    : value === '-Infinity'
      ? Number.NEGATIVE_INFINITY
      : value;
const fixture = JSON.parse(
  readFileSync(new URL('../fixtures/chromium-timing.json', import.meta.url), 'utf8'),
  revive,
) as { chromium: string; cases: readonly Case[] };

const FIELDS = ['activeDuration', 'endTime', 'localTime', 'progress', 'currentIteration'] as const;

/** Object.is, except that 0 and −0 are equal: JSON (the fixture format) cannot carry −0. */
function same(a: number | null, b: number | null): boolean {
  return Object.is(a, b) || (a === 0 && b === 0);
}

function differing(actual: ComputedTiming, expected: Sample): (typeof FIELDS)[number][] {
  return FIELDS.filter((f) => !same(actual[f], expected[f]));
}

function normalized(c: Case): NormalizedTiming {
  return normalizeTiming(c.timing, { compat: 'chromium' });
}

/** Chromium's 1 µs TimeTolerance in ms. */
const TOLERANCE_MS = 0.001;

/** The spec's rules plus Chromium's time tolerance alone. */
const TIME_TOLERANCE_ONLY: ModelRules = {
  timeTolerance: TOLERANCE_MS,
  progressEpsilon: 0,
  chromium: false,
};

/** Steps 4–8 from a spec-mode result's phase and active time, under TIME_TOLERANCE_ONLY. */
function withTimeToleranceOnly(
  timing: NormalizedTiming,
  r: ComputedTiming,
): [number | null, number | null] {
  if (r.phase === 'idle' || r.activeTime === null || r.activeTime === undefined)
    return [null, null];
  const rules = TIME_TOLERANCE_ONLY;
  const { iterations, iterationStart } = timing;
  const op = calculateOverallProgress(
    r.phase,
    r.activeTime,
    timing.duration,
    iterations,
    iterationStart,
    rules,
  );
  const sip = calculateSimpleIterationProgress(
    op,
    r.phase,
    r.activeTime,
    timing.activeDuration,
    iterations,
    iterationStart,
    rules,
  );
  const ci = calculateCurrentIteration(r.phase, iterations, op, sip, rules);
  // A sample can carry two documented differences at once: a sub-microsecond iteration that
  // also reaches an infinite iteration in alternate-reverse takes Chromium's direction rule.
  const infiniteReverse =
    ci === Number.POSITIVE_INFINITY && timing.direction === 'alternate-reverse';
  const forwards = isCurrentDirectionForwards(
    ci,
    timing.direction,
    infiniteReverse ? { ...rules, chromium: true } : rules,
  );
  const dp = calculateDirectedProgress(sip, forwards);
  return [calculateTransformedProgress(r.phase, dp, forwards, timing.easing, rules), ci];
}

/** The documented reasons why the exact procedure may differ from Chromium at one sample. */
type Reason =
  | 'boundary-snap'
  | 'sub-microsecond-iteration'
  | 'infinite-iteration-alternate-reverse';

function boundaries(timing: NormalizedTiming): [number, number] {
  return [
    Math.max(Math.min(timing.delay, timing.endTime), 0),
    Math.max(Math.min(timing.delay + timing.activeDuration, timing.endTime), 0),
  ];
}

function reasonFor(timing: NormalizedTiming, time: number, rate: number): Reason | undefined {
  const [ba, aa] = boundaries(timing);
  const near = (b: number) => time !== b && Math.abs(time - b) <= TOLERANCE_MS;
  if (near(ba) || near(aa)) return 'boundary-snap';
  if (timing.duration > 0 && timing.duration <= TOLERANCE_MS) return 'sub-microsecond-iteration';
  const afterPhase = time > aa || (rate >= 0 && time === aa);
  if (
    timing.direction === 'alternate-reverse' &&
    timing.iterations === Number.POSITIVE_INFINITY &&
    afterPhase &&
    (timing.fill === 'forwards' || timing.fill === 'both')
  ) {
    return 'infinite-iteration-alternate-reverse';
  }
  return undefined;
}

describe(`Chromium ${fixture.chromium} getComputedTiming() fixtures`, () => {
  it('has cases', () => {
    expect(fixture.cases.length).toBeGreaterThan(100);
  });

  it('compat "chromium" equals every sample exactly', () => {
    const failures: string[] = [];
    let count = 0;
    for (const c of fixture.cases) {
      const timing = normalized(c);
      for (const s of c.samples) {
        count++;
        const r = computeTiming(timing, s.time, {
          playbackRate: c.playbackRate,
          compat: 'chromium',
        });
        const bad = differing(r, s);
        if (bad.length > 0 && failures.length < 20) {
          failures.push(
            `${JSON.stringify(c.timing)} rate ${c.playbackRate} t=${s.time}: ${bad
              .map((f) => `${f} ${String(r[f])} ≠ ${String(s[f])}`)
              .join(', ')}`,
          );
        }
      }
    }
    expect(failures, `${failures.length} of ${count} samples differ`).toEqual([]);
  });

  it('the spec mode equals every sample except at the documented tolerance cases', () => {
    const unexplained: string[] = [];
    const seen: Record<Reason, number> = {
      'boundary-snap': 0,
      'sub-microsecond-iteration': 0,
      'infinite-iteration-alternate-reverse': 0,
    };
    for (const c of fixture.cases) {
      const timing = normalized(c);
      for (const s of c.samples) {
        const r = computeTiming(timing, s.time, { playbackRate: c.playbackRate });
        const bad = differing(r, s);
        if (bad.length === 0) continue;
        const reason = reasonFor(timing, s.time, c.playbackRate);
        if (reason === undefined) {
          if (unexplained.length < 20) {
            unexplained.push(
              `${JSON.stringify(c.timing)} rate ${c.playbackRate} t=${s.time}: ${bad
                .map((f) => `${f} ${String(r[f])} ≠ ${String(s[f])}`)
                .join(', ')}`,
            );
          }
          continue;
        }
        seen[reason]++;
        if (reason === 'boundary-snap') {
          // Chromium reports the boundary itself as the local time; the exact procedure keeps
          // the given time, and only the fields that follow from the phase may differ.
          // (it may snap twice: onto the start, then onto an end less than 1 µs after it).
          const [ba, aa] = boundaries(timing);
          expect([ba, aa], `t=${s.time}`).toContain(s.localTime);
          expect(r.localTime).toBe(s.time);
          expect([r.activeDuration, r.endTime]).toEqual([s.activeDuration, s.endTime]);
        } else if (reason === 'sub-microsecond-iteration') {
          // The exact procedure with only Chromium's time tolerance added (an iteration of at
          // most 1 µs has zero length) gives Chromium's progress and current iteration.
          expect(
            bad.every((f) => f === 'progress' || f === 'currentIteration'),
            bad.join(),
          ).toBe(true);
          const [progress, iteration] = withTimeToleranceOnly(timing, r);
          expect([progress, iteration], `t=${s.time}`).toEqual([s.progress, s.currentIteration]);
        } else {
          // Chromium counts ∞ as even, so alternate-reverse plays the last iteration reversed.
          expect([r.currentIteration, s.currentIteration]).toEqual([
            Number.POSITIVE_INFINITY,
            Number.POSITIVE_INFINITY,
          ]);
          expect(r.currentDirection).toBe('forwards');
          const reversed = computeTiming(timing, s.time, {
            playbackRate: c.playbackRate,
            compat: 'chromium',
          });
          expect(reversed.currentDirection).toBe('reverse');
          expect(reversed.progress).toBe(s.progress);
        }
      }
    }
    expect(unexplained).toEqual([]);
    // every documented difference actually occurs in the recorded set
    expect(seen['boundary-snap']).toBeGreaterThan(0);
    expect(seen['sub-microsecond-iteration']).toBeGreaterThan(0);
    expect(seen['infinite-iteration-alternate-reverse']).toBeGreaterThan(0);
  });
});
