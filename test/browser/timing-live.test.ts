/**
 * Live comparison of the timing model with a freshly launched Chromium: a new set of random
 * EffectTimings and playback rates each run, sampled at, just before and just after every phase
 * and iteration boundary (times on dyadic seconds, so both sides compute exactly; see
 * docs/fixtures.md). `computeTiming(normalizeTiming(t, { compat: 'chromium' }), time,
 * { playbackRate, compat: 'chromium' })` must equal `effect.getComputedTiming()` field by field.
 *
 * The seed comes from the clock and is printed; rerun a failure with
 * `CASTELJAU_SEED=<seed> npx vitest run test/browser/timing-live.test.ts`.
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import type { TimingCase } from '../../scripts/lib/cases.mjs';
import {
  PROBE_DURATION_MS,
  randomSuspectTiming,
  randomTimingCase,
} from '../../scripts/lib/cases.mjs';
import { clockSeed, createRng } from '../../scripts/lib/prng.mjs';
import type { ProbeCall, TimingReading } from '../../scripts/lib/probe.mjs';
import { openProbePage, probeBatch } from '../../scripts/lib/probe.mjs';
import type { EffectTiming } from '../../src/timing/index';
import { computeTiming, normalizeTiming } from '../../src/timing/index';
import { describeBrowser, launchChromium } from './chromium';

const seed = process.env.CASTELJAU_SEED ? Number(process.env.CASTELJAU_SEED) : clockSeed();
const replay = `seed ${seed}; replay with CASTELJAU_SEED=${seed}`;
const CASES = 400;
const FIELDS = ['activeDuration', 'endTime', 'localTime', 'progress', 'currentIteration'] as const;

/** Equal as doubles or both null, with 0 and −0 equal. */
const same = (a: number | null, b: number | null): boolean => a === b;

describeBrowser('timing model against live Chromium', () => {
  let browser: Browser;
  let page: Page;
  let cases: { c: TimingCase; samples: readonly TimingReading[] }[] = [];
  let validation: { timing: Record<string, unknown>; error: string | null }[] = [];

  beforeAll(async () => {
    console.log(`timing-live: ${replay}`);
    browser = await launchChromium();
    page = await openProbePage(browser, PROBE_DURATION_MS);
    const rng = createRng(seed);
    const generated: TimingCase[] = [];
    for (let i = 0; i < CASES; i++) generated.push(randomTimingCase(rng));
    const results = (await probeBatch(
      page,
      generated.map((c): ProbeCall => ['timing', { ...c.timing }, c.playbackRate, c.times]),
    )) as ({ samples: TimingReading[] } | { error: string })[];
    // Type-correct suspect timings only (numbers where EffectTiming has numbers): numeric
    // strings and null are Web IDL conversions that the TypeScript types already exclude.
    const numeric = ['delay', 'endDelay', 'iterations', 'iterationStart'];
    const suspects: Record<string, unknown>[] = [];
    while (suspects.length < 200) {
      const t = randomSuspectTiming(rng);
      if (numeric.every((k) => typeof t[k] === 'number')) suspects.push(t);
    }
    const verdicts = (await probeBatch(
      page,
      suspects.map((t): ProbeCall => ['validate', t]),
    )) as ({ name: string } | null)[];
    validation = suspects.map((timing, i) => ({ timing, error: verdicts[i]?.name ?? null }));
    cases = generated.map((c, i) => {
      const r = results[i];
      if (!r || 'error' in r) {
        throw new Error(`Chromium rejected ${JSON.stringify(c.timing)}: ${r?.error} (${replay})`);
      }
      return { c, samples: r.samples };
    });
  });

  afterAll(async () => {
    await browser?.close();
  });

  it('reads a real set of computed timings from the browser', () => {
    const all = cases.flatMap((k) => k.samples);
    expect(all.length, replay).toBeGreaterThan(CASES * 8);
    expect(
      all.some((s) => s.progress === null),
      replay,
    ).toBe(true);
    expect(
      all.some((s) => s.progress !== null && s.progress > 0 && s.progress < 1),
      replay,
    ).toBe(true);
  });

  it("compat: 'chromium' equals getComputedTiming() on every sample", () => {
    const failures: string[] = [];
    let checked = 0;
    for (const { c, samples } of cases) {
      const timing = normalizeTiming(c.timing, { compat: 'chromium' });
      for (const s of samples) {
        const ours = computeTiming(timing, s.time, {
          playbackRate: c.playbackRate,
          compat: 'chromium',
        });
        checked++;
        const bad = FIELDS.filter((f) => !same(ours[f], s[f]));
        if (bad.length > 0) {
          failures.push(
            `${JSON.stringify(c.timing)} rate ${c.playbackRate} at ${s.time} ms: ` +
              bad.map((f) => `${f} ours ${ours[f]}, Chromium ${s[f]}`).join('; '),
          );
        }
      }
    }
    expect(checked, replay).toBeGreaterThan(CASES * 8);
    expect(
      failures,
      `${failures.length} of ${checked} samples differ (${replay})\n${failures.slice(0, 12).join('\n')}`,
    ).toEqual([]);
  });

  it('normalizeTiming rejects (TypeError) exactly the timings el.animate rejects', () => {
    const failures: string[] = [];
    for (const { timing, error } of validation) {
      let ours: string | null = null;
      try {
        normalizeTiming(timing as EffectTiming, { compat: 'chromium' });
      } catch (e) {
        ours = e instanceof Error ? e.name : String(e);
      }
      if (ours !== error) {
        const shown = JSON.stringify(timing, (_k, v) =>
          typeof v === 'number' && !Number.isFinite(v) ? String(v) : v,
        );
        failures.push(`${shown}: ours ${ours ?? 'accepts'}, Chromium ${error ?? 'accepts'}`);
      }
    }
    expect(
      validation.some((v) => v.error === null),
      replay,
    ).toBe(true);
    expect(
      validation.some((v) => v.error !== null),
      replay,
    ).toBe(true);
    expect(
      failures,
      `${failures.length} of ${validation.length} verdicts differ (${replay})\n${failures.slice(0, 12).join('\n')}`,
    ).toEqual([]);
  });
});
