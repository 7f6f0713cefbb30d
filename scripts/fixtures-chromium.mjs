#!/usr/bin/env node
/**
 * Records what a real Chromium computes, for the conformance tests:
 *   test/fixtures/chromium-easing.json  easing outputs (in and outside [0, 1], before flag) and parse/serialize
 *   test/fixtures/chromium-timing.json  getComputedTiming() of random EffectTimings at every boundary
 *
 * Usage: npm run fixtures:chromium -- [--seed N] [--out DIR] [--scale F]
 * The same seed and the same Chromium give byte-identical files. See docs/fixtures.md.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import {
  allStepsTexts,
  DEGENERATE_CUBICS,
  denseInputs,
  encodeInfinities,
  farOutsideInputs,
  KEYWORDS,
  linearInputs,
  outsideInputs,
  PROBE_DURATION_MS,
  parseStrings,
  randomCubic,
  randomEdgeCubic,
  randomExtremeCubic,
  randomLinear,
  randomSuspectTiming,
  randomTimingCase,
  smoothInputs,
  stepInputs,
  stepOutsideInputs,
} from './lib/cases.mjs';
import { launch } from './lib/launch.mjs';
import { createRng } from './lib/prng.mjs';
import { openProbePage, probeBatch } from './lib/probe.mjs';

function parseArgs(argv) {
  const opts = { seed: 1, out: 'test/fixtures', scale: 1 };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const v = argv[i + 1];
    if (a === '--seed') opts.seed = Number(v);
    else if (a === '--out') opts.out = v;
    else if (a === '--scale') opts.scale = Number(v);
    else throw new Error(`fixtures-chromium: unknown argument ${a}`);
    i++;
  }
  if (!Number.isInteger(opts.seed))
    throw new Error(`fixtures-chromium: --seed must be an integer, got ${opts.seed}`);
  if (!(opts.scale > 0))
    throw new Error(`fixtures-chromium: --scale must be positive, got ${opts.scale}`);
  return opts;
}

const GENERATOR = 'scripts/fixtures-chromium.mjs';
const opts = parseArgs(process.argv.slice(2));
const rng = createRng(opts.seed);
const n = (count) => Math.max(1, Math.round(count * opts.scale));
const started = Date.now();
const log = (msg) => console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${msg}`);

/** One easing job: which probe, the text, the inputs asked for, and the before flag/via it records. */
const jobs = [];
const add = (method, easing, inputs, extra = []) => jobs.push({ method, easing, inputs, extra });

// --- easing outputs -------------------------------------------------------------------------
const stepTexts = allStepsTexts();
for (const k of KEYWORDS) {
  const steps = k.startsWith('step');
  const xs = steps ? stepInputs(rng, 1) : denseInputs(rng);
  add('progress', k, xs);
  add(
    'before',
    k,
    xs.filter((x) => x < 1),
  );
  add('custom', k, steps ? stepOutsideInputs(1) : outsideInputs(rng, 12), [8]);
  add('custom', k, farOutsideInputs(rng, 6), [128]);
}
for (const c of DEGENERATE_CUBICS) {
  add('progress', c, denseInputs(rng));
  add('custom', c, outsideInputs(rng, 12), [8]);
  add('custom', c, farOutsideInputs(rng, 6), [128]);
}
for (const s of stepTexts) {
  const count = Number(/\d+/.exec(s)?.[0]);
  const xs = stepInputs(rng, count);
  add('progress', s, xs);
  add(
    'before',
    s,
    xs.filter((x) => x < 1),
  );
  add('custom', s, stepOutsideInputs(count), [8]);
}
for (let i = 0; i < n(2500); i++) {
  const c = randomCubic(rng);
  add('progress', c, smoothInputs(rng, 10, 2));
  if (i < n(300)) add('custom', c, outsideInputs(rng, 6), [8]);
  if (i < n(40)) add('custom', c, farOutsideInputs(rng, 4), [128]);
}
for (let i = 0; i < n(500); i++) {
  const c = randomEdgeCubic(rng);
  add('progress', c, smoothInputs(rng, 10, 3));
  if (i < n(150)) add('custom', c, outsideInputs(rng, 6), [8]);
}
for (let i = 0; i < n(300); i++) {
  const c = randomExtremeCubic(rng);
  add('progress', c, smoothInputs(rng, 8, 3));
  if (i < n(60)) add('custom', c, outsideInputs(rng, 4), [8]);
}
for (let i = 0; i < n(500); i++) {
  const l = randomLinear(rng);
  const xs = linearInputs(rng, l);
  add('progress', l, xs);
  if (i < n(150))
    add(
      'before',
      l,
      xs.filter((x) => x < 1),
    );
  if (i < n(150)) add('custom', l, outsideInputs(rng, 6), [8]);
}

// --- parse / serialize ----------------------------------------------------------------------
const wpt = JSON.parse(readFileSync('test/fixtures/wpt-easing-vectors.json', 'utf8'));
const wptStrings = [
  ...wpt.valid.map((v) => v.input),
  ...wpt.invalid,
  ...wpt.invalid_detail.map((v) => v.input),
];
const parseTexts = [...new Set([...parseStrings(rng, n(1500)), ...wptStrings])];

// --- timing ---------------------------------------------------------------------------------
const suspectTimings = [];
for (let i = 0; i < n(400); i++) suspectTimings.push(randomSuspectTiming(rng));
const timingCases = [];
for (let i = 0; i < n(1700); i++) timingCases.push(randomTimingCase(rng));

// --- run ------------------------------------------------------------------------------------
const browser = await launch();
const version = browser.version();
log(
  `Chromium ${version}, seed ${opts.seed}: ${jobs.length} easing probes, ${parseTexts.length} parse strings, ${timingCases.length} timing cases`,
);
const page = await openProbePage(browser, PROBE_DURATION_MS);

const checks = {
  clampedToMax: 0,
  inputMismatch: 0,
  inputs: 0,
  mismatchExamples: [],
  negativeRate: 0,
  negativeRateDiff: [],
  rejected: [],
  beforeDisagree: [],
  customVsProgress: 0,
  customVsProgressDiff: [],
};
const samples = [];
const BATCH = 100;
for (let i = 0; i < jobs.length; i += BATCH) {
  const batch = jobs.slice(i, i + BATCH);
  const results = await probeBatch(
    page,
    batch.map((j) => [j.method, j.easing, j.inputs, ...j.extra]),
  );
  batch.forEach((job, k) => {
    const r = results[k];
    if (!r) {
      checks.rejected.push(job.easing);
      return;
    }
    // Keep the input Chromium actually used (read through an identity easing), once each.
    const seen = new Set();
    const inputs = [];
    const outputs = [];
    r.inputs.forEach((x, m) => {
      checks.inputs++;
      if (!Object.is(x, job.inputs[m]) && !(x === 0 && job.inputs[m] === 0)) {
        checks.inputMismatch++;
        if (checks.mismatchExamples.length < 2000)
          checks.mismatchExamples.push([job.method, job.inputs[m], x]);
      }
      if (seen.has(x)) return;
      // A registered <number> holds finite values only: an infinite easing output reads back
      // as ±DBL_MAX, indistinguishable from a true DBL_MAX, so such inputs are left out.
      if (job.method === 'custom' && Math.abs(r.outputs[m]) === Number.MAX_VALUE) {
        checks.clampedToMax++;
        return;
      }
      seen.add(x);
      inputs.push(x);
      outputs.push(r.outputs[m]);
    });
    samples.push({
      easing: job.easing,
      inputs,
      outputs,
      before: job.method === 'before',
      via: job.method === 'custom' ? 'custom-property' : 'progress',
    });
  });
}
log(
  `easing outputs: ${samples.length} samples (${checks.clampedToMax} infinite custom-property outputs left out); ${checks.inputMismatch} of ${checks.inputs} inputs landed off the requested value (kept as measured)`,
);

// Cross-checks recorded in `method`: the two before-flag routes agree, and the custom-property
// route keeps full double precision.
{
  // The before flag through a second route (after phase of a reverse iteration) must agree;
  // the after phase at playbackRate -1 in a forwards iteration must give the flag-free value.
  const beforeSamples = samples.filter((s) => s.before);
  const inner = (s) => s.inputs.filter((x) => x > 0 && x < 1);
  const alt = await probeBatch(
    page,
    beforeSamples.map((s) => ['beforeAfterPhase', s.easing, inner(s)]),
  );
  const neg = await probeBatch(
    page,
    beforeSamples.map((s) => ['afterPhaseNegativeRate', s.easing, inner(s)]),
  );
  beforeSamples.forEach((s, k) => {
    const plain = samples.find((p) => p.easing === s.easing && p.via === 'progress' && !p.before);
    alt[k].inputs.forEach((x, m) => {
      const at = s.inputs.indexOf(x);
      if (at >= 0 && !Object.is(s.outputs[at], alt[k].outputs[m])) {
        checks.beforeDisagree.push({
          easing: s.easing,
          x,
          beforePhase: s.outputs[at],
          reverseAfterPhase: alt[k].outputs[m],
        });
      }
    });
    neg[k].inputs.forEach((x, m) => {
      const at = plain ? plain.inputs.indexOf(x) : -1;
      if (!plain || at < 0) return;
      checks.negativeRate++;
      if (!Object.is(plain.outputs[at], neg[k].outputs[m])) {
        checks.negativeRateDiff.push({
          easing: s.easing,
          x,
          active: plain.outputs[at],
          negativeRate: neg[k].outputs[m],
        });
      }
    });
  });
  const some = samples.filter((s) => s.via === 'progress' && !s.before).slice(0, 400);
  const viaCustom = await probeBatch(
    page,
    some.map((s) => ['custom', s.easing, s.inputs, 8]),
  );
  some.forEach((s, k) => {
    viaCustom[k].inputs.forEach((x, m) => {
      const at = s.inputs.indexOf(x);
      if (at < 0) return;
      checks.customVsProgress++;
      if (
        !Object.is(viaCustom[k].outputs[m], s.outputs[at]) &&
        !(viaCustom[k].outputs[m] === 0 && s.outputs[at] === 0)
      ) {
        checks.customVsProgressDiff.push({
          easing: s.easing,
          x,
          progress: s.outputs[at],
          custom: viaCustom[k].outputs[m],
        });
      }
    });
  });
  log(
    `before flag: ${checks.beforeDisagree.length} disagreements between the before-phase and the reverse after-phase routes`,
  );
  log(
    `after phase at playbackRate -1: ${checks.negativeRateDiff.length} of ${checks.negativeRate} differ from the flag-free value`,
  );
  log(
    `custom property vs progress on ${checks.customVsProgress} in-range inputs: ${checks.customVsProgressDiff.length} differ`,
  );
}

const parse = [];
for (let i = 0; i < parseTexts.length; i += 200) {
  const texts = parseTexts.slice(i, i + 200);
  const res = await probeBatch(
    page,
    texts.map((t) => ['parse', t]),
  );
  texts.forEach((text, k) => {
    parse.push({ text, serialized: res[k] });
  });
}
log(
  `parse: ${parse.length} strings, ${parse.filter((p) => p.serialized === null).length} rejected`,
);

const cases = [];
for (let i = 0; i < timingCases.length; i += 100) {
  const batch = timingCases.slice(i, i + 100);
  const res = await probeBatch(
    page,
    batch.map((c) => ['timing', c.timing, c.playbackRate, c.times]),
  );
  batch.forEach((c, k) => {
    if (res[k].error)
      throw new Error(`Chromium rejected timing ${JSON.stringify(c.timing)}: ${res[k].error}`);
    cases.push({ timing: c.timing, playbackRate: c.playbackRate, samples: res[k].samples });
  });
}
log(`timing: ${cases.length} cases, ${cases.reduce((s, c) => s + c.samples.length, 0)} samples`);
const validation = [];
{
  const res = await probeBatch(
    page,
    suspectTimings.map((t) => ['validate', t]),
  );
  suspectTimings.forEach((timing, k) => {
    validation.push({ timing, error: res[k] ? res[k].name : null });
  });
  log(
    `validation: ${validation.length} suspect timings, ${validation.filter((v) => v.error).length} rejected`,
  );
}

// The exactness claim behind the timing grid: times on k * 1000/512 ms (and on the finer
// 1000/2^20 ms) survive Chromium's ms -> s -> ms conversion and give progress t / d exactly;
// decimal times such as k * 0.1 ms do not.
const exact = {};
{
  const grid = [];
  const fine = [];
  const decimal = [];
  const m = rng.int(512, 4096);
  const gridDuration = (m * 1000) / 512;
  for (let i = 0; i < 4000; i++) {
    grid.push((rng.int(0, m - 1) * 1000) / 512);
    fine.push((rng.int(0, m * 2048 - 1) * 1000) / 2 ** 20);
    decimal.push(rng.int(0, 9999) * 0.1);
  }
  const [g, f, d] = await probeBatch(page, [
    ['exactness', grid, gridDuration],
    ['exactness', fine, gridDuration],
    ['exactness', decimal, 1234.5],
  ]);
  Object.assign(exact, { grid: g, fine: f, decimal: d, gridDuration });
  log(
    `exactness: grid ${JSON.stringify(g)}, fine ${JSON.stringify(f)}, decimal ${JSON.stringify(d)}`,
  );
}
await browser.close();

// --- write ----------------------------------------------------------------------------------
const method =
  `Progress samples: el.animate([{opacity: 0}, {opacity: 1}], {duration: 2^30 s = ${PROBE_DURATION_MS} ms, easing, fill: 'both'}), ` +
  'pause(), currentTime = x * duration, effect.getComputedTiming().progress. Chromium keeps times as double seconds ' +
  '(currentTime / 1000), so for a dyadic x the input progress is exactly x; each recorded input is the progress a ' +
  "'linear' animation reports at the same time, i.e. the input Chromium really used (inputs within 1 us of either end " +
  'snap to the end and are recorded as 0 or 1). before: true samples come from the before phase going forwards ' +
  "(delay = duration, fill: 'backwards', iterationStart = x, currentTime = 0); the after phase of a reverse iteration " +
  "(direction: 'reverse', iterations = 1 - x, fill: 'forwards') sets the flag too and gave the same outputs " +
  `(${checks.beforeDisagree.length} disagreements), while the after phase at playbackRate -1 in a forwards iteration ` +
  `does not set it (${checks.negativeRate - checks.negativeRateDiff.length} of ${checks.negativeRate} equal the flag-free outputs). ` +
  "custom-property samples: CSS.registerProperty('--v', '<number>'), el.animate([{'--v': 0, easing}, {'--v': 1}], " +
  "{duration, fill: 'both', easing: 'linear(lo, lo + span)'}) with span 8 or 128 and lo = 0.5 - span/2, so the keyframe " +
  "easing sees lo + span * p exactly; read el.computedStyleMap().get('--v').value, the input read the same way from " +
  `an identity animation of '--w'. That route keeps full double precision: it equalled the progress route on ` +
  `${checks.customVsProgress - checks.customVsProgressDiff.length} of ${checks.customVsProgress} in-range inputs. ` +
  `An infinite output reads back as +-DBL_MAX there; those inputs (${checks.clampedToMax}) are left out. ` +
  '-0 is written as 0. parse: effect.getTiming().easing after el.animate(keyframes, {duration: 1000, easing: text}), ' +
  'null when el.animate throws.';

/** NaN fields as the string "NaN" (used in `validation` only; JSON has no NaN). */
function encodeNaN(timing) {
  const out = {};
  for (const [k, v] of Object.entries(timing)) out[k] = Number.isNaN(v) ? 'NaN' : v;
  return out;
}

/** JSON with one array element per line (readable diffs, compact size). */
function writeJson(file, head, arrays) {
  const parts = [];
  for (const [k, v] of Object.entries(head))
    parts.push(`${JSON.stringify(k)}: ${JSON.stringify(v)}`);
  for (const [k, items] of Object.entries(arrays)) {
    parts.push(
      `${JSON.stringify(k)}: [\n${items.map((it) => JSON.stringify(encodeInfinities(it))).join(',\n')}\n]`,
    );
  }
  const text = `{\n${parts.join(',\n')}\n}\n`;
  writeFileSync(file, text);
  log(`wrote ${file} (${(text.length / 1e6).toFixed(2)} MB)`);
}

writeJson(
  join(opts.out, 'chromium-easing.json'),
  { chromium: version, seed: opts.seed, generator: GENERATOR, method },
  { samples, parse },
);
writeJson(
  join(opts.out, 'chromium-timing.json'),
  {
    chromium: version,
    seed: opts.seed,
    generator: GENERATOR,
    method:
      'el.animate([{opacity: 0}, {opacity: 1}], timing), pause(), playbackRate = r, then for each time: currentTime = time, ' +
      'effect.getComputedTiming(). Times are integer multiples of 1000/2^20 ms (dyadic seconds, exact in Chromium), ' +
      'mostly on the 1000/512 ms grid; some are 1 or 2 units (0.95 us, 1.9 us) from a boundary, inside and outside ' +
      "Chromium's 1 us tolerance. validation: timing dictionaries with suspect values given to el.animate; error is " +
      "the name of what it threw (TypeError) or null when accepted; NaN is written as the string 'NaN'. Check: of " +
      `${exact.grid.of} random times k * 1000/512 ms, ${exact.grid.readBack} read back exactly from currentTime and ` +
      `${exact.grid.progress} gave progress === time / duration (duration ${exact.gridDuration} ms); on the 1000/2^20 ms grid ` +
      `${exact.fine.readBack} and ${exact.fine.progress} of ${exact.fine.of}; for decimal times k * 0.1 ms with duration 1234.5 ms ` +
      `only ${exact.decimal.readBack} and ${exact.decimal.progress} of ${exact.decimal.of}.`,
  },
  { cases, validation: validation.map((v) => ({ ...v, timing: encodeNaN(v.timing) })) },
);
if (checks.rejected.length)
  console.warn(`rejected easings (no samples): ${checks.rejected.join(' | ')}`);
if (checks.beforeDisagree.length)
  console.warn('before-flag disagreements:', checks.beforeDisagree.slice(0, 10));
if (checks.negativeRateDiff.length)
  console.warn('negative rate:', checks.negativeRateDiff.slice(0, 10));
if (process.env.FIXTURES_DEBUG)
  console.warn('input mismatches:', JSON.stringify(checks.mismatchExamples));
if (checks.customVsProgressDiff.length)
  console.warn('custom vs progress:', checks.customVsProgressDiff.slice(0, 10));
log('done');
