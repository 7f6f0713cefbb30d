/**
 * Live comparison of the easing engine with a freshly launched Chromium, on a new random set of
 * curves, steps(), linear() strings and parse strings each run. The seed comes from the clock
 * and is printed; rerun a failure with `CASTELJAU_SEED=<seed> npx vitest run test/browser/easing-live.test.ts`.
 *
 * - `compat: 'chromium'` equals Chromium bit for bit (±0 aside: the page reports −0 where
 *   Chromium computes it, and we accept either sign of zero).
 * - The default mode is within 1e-12 of the correctly rounded value (test/support/reference-bezier)
 *   where the curve is well conditioned, identical to Chromium for steps() and at every step
 *   boundary, and within 1e-12 of it for linear().
 * - Parsing accepts and rejects what Chromium does, and serializeEasing gives getTiming().easing.
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import {
  allStepsTexts,
  DEGENERATE_CUBICS,
  denseInputs,
  KEYWORDS,
  linearInputs,
  nextDouble,
  outsideInputs,
  PROBE_DURATION_MS,
  parseStrings,
  randomCubic,
  randomEdgeCubic,
  randomExtremeCubic,
  randomLinear,
  STEP_POSITIONS,
  smoothInputs,
  stepInputs,
  stepOutsideInputs,
  stepsText,
} from '../../scripts/lib/cases.mjs';
import { clockSeed, createRng } from '../../scripts/lib/prng.mjs';
import type { ProbeCall, ProbeResult } from '../../scripts/lib/probe.mjs';
import { openProbePage, probeBatch } from '../../scripts/lib/probe.mjs';
import {
  easingDerivative,
  parseEasing,
  serializeEasing,
  tryParseEasing,
} from '../../src/easing/index';
import { referenceCubicBezier } from '../support/reference-bezier';
import { describeBrowser, launchChromium } from './chromium';

const seed = process.env.CASTELJAU_SEED ? Number(process.env.CASTELJAU_SEED) : clockSeed();
const replay = `seed ${seed}; replay with CASTELJAU_SEED=${seed}`;

/** `extreme` cubics (|y| up to 1e12, x within 1e-9 of the ends) are only checked in compat mode. */
type Kind = 'cubic' | 'extreme' | 'steps' | 'linear' | 'keyword';
interface Probe {
  readonly kind: Kind;
  readonly easing: string;
  readonly before: boolean;
  readonly via: 'progress' | 'custom-property';
  readonly call: ProbeCall;
}
interface Sample extends Omit<Probe, 'call'> {
  readonly inputs: readonly number[];
  readonly outputs: readonly number[];
}

/** Equal as doubles, with 0 and −0 equal. */
const same = (a: number, b: number): boolean => a === b || (Number.isNaN(a) && Number.isNaN(b));

function buildProbes(): { probes: Probe[]; parseTexts: string[] } {
  const rng = createRng(seed);
  const probes: Probe[] = [];
  const add = (kind: Kind, easing: string, inputs: number[], before = false): void => {
    probes.push({
      kind,
      easing,
      before,
      via: 'progress',
      call: [before ? 'before' : 'progress', easing, inputs],
    });
  };
  const addOutside = (kind: Kind, easing: string, inputs: number[]): void => {
    probes.push({
      kind,
      easing,
      before: false,
      via: 'custom-property',
      call: ['custom', easing, inputs, 8],
    });
  };
  for (let i = 0; i < 300; i++) {
    const c = i < 250 ? randomCubic(rng) : randomEdgeCubic(rng);
    add('cubic', c, smoothInputs(rng, 8, 2));
    if (i % 5 === 0) addOutside('cubic', c, outsideInputs(rng, 4));
  }
  for (let i = 0; i < 4; i++) add('cubic', rng.pick(DEGENERATE_CUBICS), denseInputs(rng));
  for (let i = 0; i < 30; i++) {
    const c = randomExtremeCubic(rng);
    add('extreme', c, smoothInputs(rng, 6, 2));
    if (i % 3 === 0) addOutside('extreme', c, outsideInputs(rng, 4));
  }
  const stepTexts = allStepsTexts();
  for (let i = 0; i < 30; i++) {
    const text = i < 15 ? rng.pick(stepTexts) : stepsText(rng.int(2, 60), rng.pick(STEP_POSITIONS));
    const count = Number(/\d+/.exec(text)?.[0]);
    const xs = stepInputs(rng, count);
    add('steps', text, xs);
    add(
      'steps',
      text,
      xs.filter((x) => x < 1),
      true,
    );
    addOutside('steps', text, stepOutsideInputs(count));
  }
  for (let i = 0; i < 80; i++) {
    const text = randomLinear(rng);
    const xs = linearInputs(rng, text);
    add('linear', text, xs);
    if (i % 2 === 0)
      add(
        'linear',
        text,
        xs.filter((x) => x < 1),
        true,
      );
    if (i % 4 === 0) addOutside('linear', text, outsideInputs(rng, 4));
  }
  for (const k of KEYWORDS) {
    const xs = k.startsWith('step') ? stepInputs(rng, 1) : smoothInputs(rng, 8, 2);
    add('keyword', k, xs);
    add(
      'keyword',
      k,
      xs.filter((x) => x < 1),
      true,
    );
  }
  const all = parseStrings(rng, 200);
  const parseTexts = all.filter(() => rng.chance(0.5));
  return { probes, parseTexts };
}

/** The four numbers of `cubic-bezier(...)` text, or undefined for any other easing. */
function cubicParams(text: string): readonly [number, number, number, number] | undefined {
  const m = /^cubic-bezier\(([^,]+),([^,]+),([^,]+),([^,]+)\)$/.exec(text);
  if (!m) return undefined;
  return [Number(m[1]), Number(m[2]), Number(m[3]), Number(m[4])];
}
const KEYWORD_CURVES: Record<string, readonly [number, number, number, number]> = {
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};

/** Formats the first few failures of a check for the assertion message. */
function report(what: string, failures: readonly string[]): string {
  return `${what}: ${failures.length} mismatches (${replay})\n${failures.slice(0, 12).join('\n')}`;
}

describeBrowser('easing engine against live Chromium', () => {
  let browser: Browser;
  let page: Page;
  let samples: Sample[] = [];
  let parsed: { text: string; serialized: string | null }[] = [];

  beforeAll(async () => {
    console.log(`easing-live: ${replay}`);
    browser = await launchChromium();
    page = await openProbePage(browser, PROBE_DURATION_MS);
    const { probes, parseTexts } = buildProbes();
    const results = (await probeBatch(
      page,
      probes.map((p) => p.call),
    )) as (ProbeResult | null)[];
    samples = probes.flatMap((p, i) => {
      const r = results[i];
      if (!r) throw new Error(`Chromium rejected ${p.easing} (${replay})`);
      return [{ kind: p.kind, easing: p.easing, before: p.before, via: p.via, ...r }];
    });
    const serialized = (await probeBatch(
      page,
      parseTexts.map((t): ProbeCall => ['parse', t]),
    )) as (string | null)[];
    parsed = parseTexts.map((text, i) => ({ text, serialized: serialized[i] ?? null }));
  });

  afterAll(async () => {
    await browser?.close();
  });

  it('reads a real, non-trivial set from the browser', () => {
    const inputs = samples.reduce((n, s) => n + s.inputs.length, 0);
    expect(inputs, replay).toBeGreaterThan(5000);
    expect(
      parsed.some((p) => p.serialized === null),
      replay,
    ).toBe(true);
    expect(
      parsed.some((p) => p.serialized !== null),
      replay,
    ).toBe(true);
  });

  it("compat: 'chromium' equals Chromium bit for bit on every sample", () => {
    const failures: string[] = [];
    for (const s of samples) {
      const f = parseEasing(s.easing, { compat: 'chromium' });
      s.inputs.forEach((x, i) => {
        const ours = f(x, s.before);
        const theirs = s.outputs[i] as number;
        // A registered <number> is finite: an infinite output reads back as ±DBL_MAX.
        const clamped =
          s.via === 'custom-property' &&
          Math.abs(theirs) === Number.MAX_VALUE &&
          Math.abs(ours) >= Number.MAX_VALUE &&
          Math.sign(ours) === Math.sign(theirs);
        if (!same(ours, theirs) && !clamped) {
          failures.push(
            `${s.easing} at ${x} (before ${s.before}, ${s.via}): ours ${ours}, Chromium ${theirs}`,
          );
        }
      });
    }
    expect(failures, report('compat chromium', failures)).toEqual([]);
  });

  it('the default mode is within 1e-12 of the exact value on well-conditioned cubic inputs', () => {
    const failures: string[] = [];
    let checked = 0;
    for (const s of samples) {
      const params =
        s.kind === 'keyword'
          ? KEYWORD_CURVES[s.easing]
          : s.kind === 'cubic'
            ? cubicParams(s.easing)
            : undefined;
      if (!params || s.via !== 'progress') continue;
      const ours = parseEasing(s.easing);
      const slope = easingDerivative(ours);
      const exact = referenceCubicBezier(...params);
      for (const x of s.inputs) {
        // Well conditioned: |dy/dx| <= 1e3, so a one-ulp change of x moves y by < 1e-12.
        if (!(Math.abs(slope(x)) <= 1e3)) continue;
        checked++;
        const got = ours(x);
        const want = exact(x);
        const err = Math.abs(got - want);
        if (!(err <= 1e-12)) {
          failures.push(
            `${s.easing} at ${x}: ours ${got}, exact ${want}, |error| ${err}, tolerance 1e-12`,
          );
        }
      }
    }
    expect(checked, replay).toBeGreaterThan(2000);
    expect(failures, report('default cubic vs exact', failures)).toEqual([]);
  });

  it('the default mode equals Chromium for steps() and the step keywords, before flag included', () => {
    // The one documented exception (src/easing/steps.ts): for jump-both at 2^31 − 1 steps
    // Chromium's int overflow guard keeps jumps = count, the default mode uses count + 1.
    const failures: string[] = [];
    for (const s of samples) {
      if (s.kind !== 'steps' && !s.easing.startsWith('step-')) continue;
      if (/^steps\(2147483647, jump-both\)$/.test(s.easing)) continue;
      const f = parseEasing(s.easing);
      s.inputs.forEach((x, i) => {
        const ours = f(x, s.before);
        const theirs = s.outputs[i] as number;
        if (!same(ours, theirs)) {
          failures.push(
            `${s.easing} at ${x} (before ${s.before}, ${s.via}): ours ${ours}, Chromium ${theirs}`,
          );
        }
      });
    }
    expect(failures, report('default steps', failures)).toEqual([]);
  });

  it('the default mode is within 1e-12 of Chromium for linear() and outside [0, 1] for cubics', () => {
    // At a jump of linear() (two stops at one position) the value is ill-conditioned in x:
    // Chromium compares 100·x with the percentage, which moves the jump by up to an ulp
    // (0.049999999999999996 · 100 = 5). There a match within 4 ulps of x is accepted, and
    // counted so the test shows how often it happened.
    const failures: string[] = [];
    let shifted = 0;
    for (const s of samples) {
      const cubicOutside = s.kind === 'cubic' && s.via === 'custom-property';
      if (s.kind !== 'linear' && !cubicOutside) continue;
      const f = parseEasing(s.easing);
      s.inputs.forEach((x, i) => {
        const theirs = s.outputs[i] as number;
        const tol = 1e-12 * Math.max(1, Math.abs(theirs));
        const close = (v: number): boolean => Math.abs(v - theirs) <= tol;
        const ours = f(x, s.before);
        if (close(ours)) return;
        if (s.kind === 'linear') {
          for (let k = -4; k <= 4; k++) {
            if (close(f(nextDouble(x, k), s.before))) {
              shifted++;
              return;
            }
          }
        }
        failures.push(
          `${s.easing} at ${x} (${s.via}): ours ${ours}, Chromium ${theirs}, tolerance ${tol}`,
        );
      });
    }
    if (shifted > 0)
      console.log(`easing-live: ${shifted} linear() inputs matched within 4 ulps of a jump`);
    expect(failures, report('default linear()/outside', failures)).toEqual([]);
  });

  it('accepts and rejects exactly the strings Chromium does, in both modes', () => {
    const failures: string[] = [];
    for (const { text, serialized } of parsed) {
      for (const options of [undefined, { compat: 'chromium' as const }]) {
        const ours = tryParseEasing(text, options);
        if ((ours === undefined) !== (serialized === null)) {
          failures.push(
            `${JSON.stringify(text)} (${options ? 'chromium' : 'default'}): ours ${ours ? 'accepts' : 'rejects'}, Chromium ${serialized === null ? 'rejects' : `gives ${serialized}`}`,
          );
        }
      }
    }
    expect(failures, report('acceptance', failures)).toEqual([]);
  });

  it('serializeEasing gives effect.getTiming().easing', () => {
    const failures: string[] = [];
    let checked = 0;
    for (const { text, serialized } of parsed) {
      if (serialized === null) continue;
      const ours = tryParseEasing(text);
      if (!ours) continue; // reported by the acceptance test
      checked++;
      const got = serializeEasing(ours);
      if (got !== serialized) {
        failures.push(
          `${JSON.stringify(text)}: ours ${JSON.stringify(got)}, Chromium ${JSON.stringify(serialized)}`,
        );
      }
    }
    expect(checked, replay).toBeGreaterThan(50);
    expect(failures, report('serialization', failures)).toEqual([]);
  });
});
