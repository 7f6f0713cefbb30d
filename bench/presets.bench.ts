/**
 * Presets: ns per call of casteljau's formula presets beside d3-ease and tween.js on the same
 * inputs, plus what the CSS export tools cost per call.
 *
 *   npx tsx bench/presets.bench.ts            (or: npm run bench -- presets)
 *
 * Questions:
 *  1. Does building every shape from its "in" curve (out(x) = 1 − f(1 − x) …) cost anything per
 *     call against d3-ease's hand-written forms and tween.js's Easing table?
 *  2. What do spring(), toLinear() and fitCubicBezier() cost (build-time tools, not per frame)?
 *  3. How many points does toLinear need against uniform sampling at the same accuracy? (Each
 *     text is first checked, as parseEasing reads it, at 100 001 inputs.)
 * 4096 seeded inputs in [0, 1]; each contender is first checked against ours (|Δ| ≤ 1e-12, or
 * the stated difference for tween.js's unnormalised expo); 3 warm-up rounds, then 7 rounds, the
 * median is reported. The machine is shared: only ratios within one run mean anything.
 */
import { Easing } from '@tweenjs/tween.js';
import * as d3 from 'd3-ease';
import { backOut } from '../presets/back';
import { bounceOut } from '../presets/bounce';
import { elasticOut } from '../presets/elastic';
import { fitCubicBezier } from '../presets/fit-cubic-bezier';
import { cubicInOut, cubicOut, expoOut, quadIn, sineInOut } from '../presets/penner';
import { spring } from '../presets/spring';
import { toLinear } from '../presets/to-linear';
import { parseEasing } from '../src/easing/index';

let seed = 20261213;
const random = (): number => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const inputs = Float64Array.from({ length: 4096 }, random);
const gc = (globalThis as { gc?: () => void }).gc;

type Loop = (f: (x: number) => number, xs: Float64Array) => number;
/**
 * A fresh copy of the timing loop per contender, so each gets its own monomorphic call site
 * (one shared loop would turn megamorphic after the first few easings and time the dispatch).
 */
const freshLoop = (): Loop =>
  new Function(
    'f',
    'xs',
    'let s = 0; for (let r = 0; r < 64; r++) for (let i = 0; i < xs.length; i++) s += f(xs[i]); return s;',
  ) as Loop;

/** Median ns per call of f over `inputs`: 7 rounds of 64 passes. */
function perCall(f: (x: number) => number): number {
  const loop = freshLoop();
  let sink = 0;
  for (let w = 0; w < 3; w++) sink += loop(f, inputs);
  const times: number[] = [];
  for (let r = 0; r < 7; r++) {
    gc?.();
    const t0 = performance.now();
    sink += loop(f, inputs);
    times.push(((performance.now() - t0) * 1e6) / (64 * inputs.length));
  }
  if (Number.isNaN(sink)) throw new Error('NaN checksum');
  times.sort((a, b) => a - b);
  return times[3] ?? Number.NaN;
}

/** Median CPU ms (user + system) of one call of `body`: less sensitive to the shared machine. */
function cpuPerRun(body: () => unknown, rounds = 7): number {
  body();
  const times: number[] = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = process.cpuUsage();
    body();
    const t = process.cpuUsage(t0);
    times.push((t.user + t.system) / 1000);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(rounds / 2)] ?? Number.NaN;
}

/** Median ms of one call of `body`. */
function perRun(body: () => unknown, rounds = 7): number {
  body();
  const times: number[] = [];
  for (let r = 0; r < rounds; r++) {
    const t0 = performance.now();
    body();
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(rounds / 2)] ?? Number.NaN;
}

function check(
  name: string,
  ours: (x: number) => number,
  theirs: (x: number) => number,
  tol: number,
) {
  for (const x of inputs) {
    if (!(Math.abs(ours(x) - theirs(x)) <= tol)) throw new Error(`${name} disagrees at ${x}`);
  }
}

const rows: [string, (x: number) => number, [string, (x: number) => number, number][]][] = [
  [
    'quadIn',
    quadIn,
    [
      ['d3', d3.easeQuadIn, 1e-12],
      ['tween.js', Easing.Quadratic.In, 1e-12],
    ],
  ],
  [
    'cubicOut',
    cubicOut,
    [
      ['d3', d3.easeCubicOut, 1e-12],
      ['tween.js', Easing.Cubic.Out, 1e-12],
    ],
  ],
  [
    'cubicInOut',
    cubicInOut,
    [
      ['d3', d3.easeCubicInOut, 1e-12],
      ['tween.js', Easing.Cubic.InOut, 1e-12],
    ],
  ],
  [
    'sineInOut',
    sineInOut,
    [
      ['d3', d3.easeSinInOut, 1e-12],
      ['tween.js', Easing.Sinusoidal.InOut, 1e-12],
    ],
  ],
  // tween.js uses Penner's unnormalised 1 − 2^(−10x): up to 2⁻¹⁰ away from ours.
  [
    'expoOut',
    expoOut,
    [
      ['d3', d3.easeExpOut, 1e-12],
      ['tween.js', Easing.Exponential.Out, 1e-3],
    ],
  ],
  [
    'backOut',
    backOut,
    [
      ['d3', d3.easeBackOut, 1e-12],
      ['tween.js', Easing.Back.Out, 1e-12],
    ],
  ],
  // tween.js's elastic is a different curve (period 0.4, no normalisation): timed only.
  [
    'elasticOut',
    elasticOut,
    [
      ['d3', d3.easeElasticOut, 1e-12],
      ['tween.js', Easing.Elastic.Out, Number.POSITIVE_INFINITY],
    ],
  ],
  [
    'bounceOut',
    bounceOut,
    [
      ['d3', d3.easeBounceOut, 1e-12],
      ['tween.js', Easing.Bounce.Out, 1e-12],
    ],
  ],
];

console.log('ns per call (median of 7 rounds of 262144 calls); ratio = peer / casteljau\n');
console.log('preset        casteljau   d3-ease (ratio)    tween.js (ratio)');
for (const [name, ours, peers] of rows) {
  for (const [peer, f, tol] of peers) check(`${name} vs ${peer}`, ours, f, tol);
  const t = perCall(ours);
  const cells = peers.map(([, f]) => {
    const p = perCall(f);
    return `${p.toFixed(2).padStart(7)} (${(p / t).toFixed(2)})`;
  });
  console.log(`${name.padEnd(12)} ${t.toFixed(2).padStart(9)}   ${cells.join('    ')}`);
}

const s = spring({ stiffness: 170, damping: 26 });
console.log('\nbuild-time tools, ms per call (median of 7)');
console.log(
  `spring({ stiffness: 170, damping: 26 })     ${perRun(() => spring({ stiffness: 170, damping: 26 })).toFixed(3)}`,
);
console.log(`spring easing, ns per call                  ${perCall(s.easing).toFixed(2)}`);
console.log(
  `fitCubicBezier(sineInOut)                   ${perRun(() => fitCubicBezier(sineInOut), 3).toFixed(1)}`,
);

/**
 * The fewest evenly spaced on-curve samples whose polyline is within `accuracy` (checked at 20 001
 * inputs): the naive export toLinear is compared with. Doubling, then bisection on the count.
 */
function uniformPoints(f: (x: number) => number, accuracy: number): number {
  const within = (n: number) => {
    for (let i = 0; i <= 20000; i++) {
      const x = i / 20000;
      const k = Math.min(n - 1, Math.floor(x * n));
      const y = f(k / n) + (f((k + 1) / n) - f(k / n)) * (x * n - k);
      if (!(Math.abs(y - f(x)) <= accuracy)) return false;
    }
    return true;
  };
  let good = 1;
  while (!within(good)) good *= 2;
  let bad = good / 2;
  while (good - bad > 1) {
    const mid = Math.floor((good + bad) / 2);
    if (within(mid)) good = mid;
    else bad = mid;
  }
  return good + 1;
}

console.log(
  '\ntoLinear: points against uniform sampling at the same accuracy; wall and CPU ms per export (medians of 7)',
);
console.log('easing        accuracy   points   uniform   ratio      ms  cpu ms');
for (const [name, f, accuracy] of [
  ['bounceOut', bounceOut, 0.001],
  ['elasticOut', elasticOut, 0.001],
  ['backOut', backOut, 0.001],
  ['expoOut', expoOut, 0.001],
  ['bounceOut', bounceOut, 0.01],
  ['elasticOut', elasticOut, 1e-4],
] as const) {
  const text = toLinear(f, { accuracy }) ?? '';
  // Checked first: the text as parsed is within accuracy at 100 001 inputs.
  const parsed = parseEasing(text);
  for (let i = 0; i <= 100000; i++) {
    if (!(Math.abs(parsed(i / 100000) - f(i / 100000)) <= accuracy)) {
      throw new Error(`toLinear(${name}) misses ${accuracy} at ${i / 100000}`);
    }
  }
  const points = text.split(',').length;
  const uniform = uniformPoints(f, accuracy);
  const ms = perRun(() => toLinear(f, { accuracy }));
  const cpu = cpuPerRun(() => toLinear(f, { accuracy }));
  console.log(
    `${name.padEnd(12)} ${String(accuracy).padStart(9)} ${String(points).padStart(8)} ${String(uniform).padStart(9)} ${(points / uniform).toFixed(3).padStart(7)} ${ms.toFixed(2).padStart(7)} ${cpu.toFixed(2).padStart(7)}`,
  );
}
