/**
 * cubic-bezier easing: casteljau's exact and chromium solvers against the JS peers.
 *
 *   npx tsx bench/easing.bench.ts            (or: npm run bench -- easing)
 *
 * Three questions, every contender on the same pre-generated inputs, in one process:
 *   (a) one hot curve (`ease`), 10^6 random x in (0, 1): ns per call;
 *   (b) 1000 random curves (x1, x2 ~ U[0,1], y1, y2 ~ U[-2,3]) × 1000 random x: ns per call;
 *   (c) construction of a curve: ns per factory call (1000 curves per round).
 * Plus the max |error in y| of each contender against the correctly rounded reference
 * (test/support/reference-bezier.ts) on a subset of (a) and (b). The "floor" is the bare
 * polynomial y(t) evaluated at t = x, which no solver can beat. Ratios are to bezier-easing
 * 3.2.0 in the same run (the machine is shared, so only ratios within one run mean anything).
 */

import { cubicBezier as animeCubicBezier } from 'animejs';
import BezierEasing from 'bezier-easing';
import BezierEasing2 from 'bezier-easing-2';
import { gsap } from 'gsap';
import { CustomEase } from 'gsap/CustomEase';
import { cubicBezier as motionCubicBezier } from 'motion';
import { cubicBezier as popmotionCubicBezier } from 'popmotion';
import { cubicBezier, unregisteredCubicBezier } from '../src/easing/cubic-bezier';
import { parseEasing } from '../src/easing/parse';
import { referenceCubicBezier } from '../test/support/reference-bezier';
import { rerunWithFlags } from './rerun';

// Each round starts with a full GC (`gc()`), so that one question's garbage does not land in the
// next. V8 sweeps the freed pages after it on a background thread, and process CPU time (what
// the rounds are timed by) charged that sweep to the loop timed next: the hot curve, ≈ 2 ms of
// sweeping over its 10^6 calls, +2–4 ns a call for every contender (ours 13–18 ns instead of
// 10.7). With --no-concurrent-sweeping the sweep is done inside the untimed gc() call.
rerunWithFlags(['--expose-gc', '--no-concurrent-sweeping']);

gsap.registerPlugin(CustomEase);

type Easing = (x: number) => number;
type Factory = (x1: number, y1: number, x2: number, y2: number) => Easing;

let gsapId = 0;
const floorFactory: Factory = (x1, y1, x2, y2) => {
  const c = 3 * y1;
  const b = 3 * y2 - 6 * y1;
  const a = 1 + 3 * y1 - 3 * y2;
  void x1;
  void x2;
  return (t) => ((a * t + b) * t + c) * t;
};

const contenders: { name: string; make: Factory; exact: boolean }[] = [
  { name: 'bezier-easing 3.2.0', make: (a, b, c, d) => BezierEasing(a, b, c, d), exact: true },
  { name: 'casteljau (default)', make: (a, b, c, d) => cubicBezier(a, b, c, d), exact: true },
  {
    name: 'casteljau (default, no registry)',
    make: (a, b, c, d) => unregisteredCubicBezier(a, b, c, d),
    exact: true,
  },
  {
    name: 'casteljau chromium',
    make: (a, b, c, d) => cubicBezier(a, b, c, d, { compat: 'chromium' }),
    exact: false,
  },
  { name: 'bezier-easing 2.1.0', make: (a, b, c, d) => BezierEasing2(a, b, c, d), exact: false },
  { name: 'motion', make: (a, b, c, d) => motionCubicBezier(a, b, c, d), exact: false },
  { name: 'popmotion', make: (a, b, c, d) => popmotionCubicBezier(a, b, c, d), exact: false },
  { name: 'anime.js 4', make: (a, b, c, d) => animeCubicBezier(a, b, c, d), exact: false },
  {
    name: 'GSAP CustomEase',
    make: (a, b, c, d) => {
      const ease = CustomEase.create(`c${gsapId++ % 4096}`, `${a},${b},${c},${d}`);
      return (x: number) => ease(x);
    },
    exact: false,
  },
  { name: 'floor: y(t) at t = x', make: floorFactory, exact: false },
];

// ------------------------------------------------------------------ inputs (seeded)
let seed = 20261213;
const random = (): number => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const N = 1_000_000;
const xs = new Float64Array(N);
for (let i = 0; i < N; i++) xs[i] = random() || 0.5;
const CURVES = 1000;
const curves = new Float64Array(4 * CURVES);
for (let i = 0; i < CURVES; i++) {
  curves[4 * i] = random();
  curves[4 * i + 1] = -2 + 5 * random();
  curves[4 * i + 2] = random();
  curves[4 * i + 3] = -2 + 5 * random();
}
const HOT: [number, number, number, number] = [0.25, 0.1, 0.25, 1];

// ------------------------------------------------------------------ timed loops
// Each contender gets its own copy of each loop (new Function), so call sites stay monomorphic.
// The copy's source starts with a comment naming the contender: V8 caches `new Function` by its
// source text, and copies with the same text share one feedback vector, i.e. one call site for
// every contender (megamorphic, never inlined: the floor measured 7 ns instead of 1).
type HotLoop = (f: Easing, xs: Float64Array) => number;
type ManyLoop = (fs: Easing[], xs: Float64Array) => number;
type BuildLoop = (make: Factory, curves: Float64Array, out: Easing[]) => number;
const hotLoop = (tag: string): HotLoop =>
  new Function(
    'f',
    'xs',
    `// ${tag}\nlet s = 0; for (let i = 0; i < xs.length; i++) s += f(xs[i]); return s;`,
  ) as HotLoop;
const manyLoop = (tag: string): ManyLoop =>
  new Function(
    'fs',
    'xs',
    `// ${tag}\nlet s = 0; for (let c = 0; c < fs.length; c++) { const f = fs[c]; const o = c * 1000; for (let i = 0; i < 1000; i++) s += f(xs[o + i]); } return s;`,
  ) as ManyLoop;
const buildLoop = (tag: string): BuildLoop =>
  new Function(
    'make',
    'curves',
    'out',
    `// ${tag}\nfor (let i = 0; i < out.length; i++) out[i] = make(curves[4 * i], curves[4 * i + 1], curves[4 * i + 2], curves[4 * i + 3]); return out.length;`,
  ) as BuildLoop;

/**
 * CPU time of this process in ms (user + system). The machine is shared, so wall-clock time
 * would count the time other processes hold the core; CPU time does not (cache and SMT
 * contention still show as noise, hence several rounds and the median).
 */
type FirstLoop = (make: Factory, curves: Float64Array, out: Easing[]) => number;
const firstLoop = (tag: string): FirstLoop =>
  new Function(
    'make',
    'curves',
    'out',
    `// ${tag}\nlet s = 0; for (let i = 0; i < out.length; i++) { const f = make(curves[4 * i], curves[4 * i + 1], curves[4 * i + 2], curves[4 * i + 3]); out[i] = f; s += f(0.37); } return s;`,
  ) as FirstLoop;

const now = (): number => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const gc = (globalThis as { gc?: () => void }).gc;

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)] as number;
}

// ------------------------------------------------------------------ accuracy
const hotRef = referenceCubicBezier(...HOT);
const HOT_CHECK = 20_000;
const hotExpected = new Float64Array(HOT_CHECK);
for (let i = 0; i < HOT_CHECK; i++) hotExpected[i] = hotRef(xs[i] as number);
const MANY_CHECK_CURVES = 200;
const MANY_CHECK_XS = 100;
const manyExpected = new Float64Array(MANY_CHECK_CURVES * MANY_CHECK_XS);
for (let c = 0; c < MANY_CHECK_CURVES; c++) {
  const ref = referenceCubicBezier(
    curves[4 * c] as number,
    curves[4 * c + 1] as number,
    curves[4 * c + 2] as number,
    curves[4 * c + 3] as number,
  );
  for (let i = 0; i < MANY_CHECK_XS; i++) {
    manyExpected[c * MANY_CHECK_XS + i] = ref(xs[c * 1000 + i] as number);
  }
}

interface Row {
  name: string;
  hot: number;
  many: number;
  build: number;
  first: number;
  errHot: number;
  errMany: number;
}
const rows: Row[] = [];
const ROUNDS = Number(process.env.ROUNDS ?? 7);
/** `ONLY=motion,floor` runs the contenders whose names start with one of these (and the base). */
const ONLY = process.env.ONLY?.split(',');
/** Constructions per round: 10 × 1000 curves (GSAP's CustomEase, ~50 µs each, gets 1 × 1000). */
const BUILD_REPEAT = 10;

/** Everything one contender needs for its timed rounds, prepared (and checked) in advance. */
interface Prepared {
  name: string;
  make: Factory;
  hotF: Easing;
  fs: Easing[];
  hot: HotLoop;
  many: ManyLoop;
  build: BuildLoop;
  first: FirstLoop;
  built: Easing[];
  repeat: number;
  errHot: number;
  errMany: number;
  tHot: number[];
  tMany: number[];
  tBuild: number[];
  tFirst: number[];
}

function prepare(contender: (typeof contenders)[number]): Prepared {
  const hotF = contender.make(...HOT);
  const fs: Easing[] = [];
  for (let c = 0; c < CURVES; c++) {
    fs.push(
      contender.make(
        curves[4 * c] as number,
        curves[4 * c + 1] as number,
        curves[4 * c + 2] as number,
        curves[4 * c + 3] as number,
      ),
    );
  }
  // Correctness first (every contender must give right-ish values, or its timing is void).
  let errHot = 0;
  for (let i = 0; i < HOT_CHECK; i++) {
    errHot = Math.max(errHot, Math.abs(hotF(xs[i] as number) - (hotExpected[i] as number)));
  }
  let errMany = 0;
  for (let c = 0; c < MANY_CHECK_CURVES; c++) {
    const f = fs[c] as Easing;
    for (let i = 0; i < MANY_CHECK_XS; i++) {
      const e = Math.abs(
        f(xs[c * 1000 + i] as number) - (manyExpected[c * MANY_CHECK_XS + i] as number),
      );
      errMany = Math.max(errMany, e);
    }
  }
  if (!(errHot < 0.1) && contender.make !== floorFactory) {
    throw new Error(`${contender.name}: wrong values (max error ${errHot} on the hot curve)`);
  }
  // The solvers that claim double precision must show it here, or the timing is not comparable.
  if (contender.exact && !(errHot <= 1e-13 && errMany <= 1e-13)) {
    throw new Error(`${contender.name}: max errors ${errHot} / ${errMany} exceed 1e-13`);
  }
  const p: Prepared = {
    name: contender.name,
    make: contender.make,
    hotF,
    fs,
    hot: hotLoop(contender.name),
    many: manyLoop(contender.name),
    build: buildLoop(contender.name),
    first: firstLoop(contender.name),
    built: new Array(CURVES).fill(floorFactory(0, 0, 1, 1)),
    repeat: contender.name.startsWith('GSAP') ? 1 : BUILD_REPEAT,
    errHot,
    errMany,
    tHot: [],
    tMany: [],
    tBuild: [],
    tFirst: [],
  };
  // Warm-up. Construction needs tens of thousands of calls before it settles (the first rounds
  // after 200 were 5–30× the steady state, so a 15-round median sometimes landed on them).
  // Many short calls, not one long one: a long call runs in on-stack-replacement code, and the
  // loop's regular optimised code (what every later call runs) was then compiled at some round
  // or other, so most rounds measured OSR code (12–13 ns for ours, 10 ns once compiled).
  for (let k = 0; k < 40; k++) p.hot(hotF, xs.subarray(0, 5000));
  for (let k = 0; k < 40; k++) p.many(fs.slice(0, 5), xs);
  for (let k = 0; k < 5 * p.repeat; k++) p.build(p.make, curves, p.built);
  for (let k = 0; k < 5 * p.repeat; k++) p.first(p.make, curves, p.built);
  return p;
}

let sink = 0;
/** One timed round of every question for one contender. */
function round(p: Prepared): void {
  gc?.();
  let t = now();
  sink += p.hot(p.hotF, xs);
  p.tHot.push(((now() - t) * 1e6) / N);
  t = now();
  sink += p.many(p.fs, xs);
  p.tMany.push(((now() - t) * 1e6) / N);
  t = now();
  for (let k = 0; k < p.repeat; k++) sink += p.build(p.make, curves, p.built);
  p.tBuild.push(((now() - t) * 1e6) / (CURVES * p.repeat));
  t = now();
  for (let k = 0; k < p.repeat; k++) sink += p.first(p.make, curves, p.built);
  p.tFirst.push(((now() - t) * 1e6) / (CURVES * p.repeat));
}

const chosen = contenders.filter(
  (c, i) => !ONLY || i === 0 || ONLY.some((prefix) => c.name.startsWith(prefix)),
);
/**
 * Each contender's rounds back to back, one contender after another. (Round by round across
 * contenders was tried twice on 13 Dec, so that a slow spell of the shared machine would fall on
 * all alike. Before the sweep fix above it made the loops slower, bezier-easing's (a) 104 ns
 * with GSAP's construction rounds in between; after it, GSAP's construction read 146–178 µs
 * instead of 34, and a slow spell still moved the ratios, as it slows ours more than the peers'.)
 */
for (const contender of chosen) {
  // Nothing of one contender outlives its rounds (its curves would weigh on the next one's GC).
  const p = prepare(contender);
  for (let r = 0; r < ROUNDS; r++) round(p);
  rows.push({
    name: p.name,
    hot: median(p.tHot),
    many: median(p.tMany),
    build: median(p.tBuild),
    first: median(p.tFirst),
    errHot: p.errHot,
    errMany: p.errMany,
  });
}
if (Number.isNaN(sink)) console.log('(sink NaN)');

const base = rows[0] as Row;
const f1 = (v: number): string => (v >= 100 ? v.toFixed(0) : v.toFixed(1));
const fe = (v: number): string => (v === 0 ? '0' : v.toExponential(1));
const fr = (v: number, b: number): string => (v / b).toFixed(2);
console.log(
  `node ${process.version} ${process.execArgv.join(' ')}, ${ROUNDS} rounds, median ns per call, ${process.env.BENCH_PINNED === undefined ? 'not pinned' : `pinned to CPU ${process.env.BENCH_PINNED}`}`,
);
console.log(
  '| contender | (a) hot curve ns | ratio | (b) 1000 curves ns | ratio | (c) construct ns | ratio | (c′) construct + 1st call ns | ratio | max err (a) | max err (b) |',
);
console.log('|---|---|---|---|---|---|---|---|---|---|---|');
for (const r of rows) {
  console.log(
    `| ${r.name} | ${f1(r.hot)} | ${fr(r.hot, base.hot)} | ${f1(r.many)} | ${fr(r.many, base.many)} | ${f1(r.build)} | ${fr(r.build, base.build)} | ${f1(r.first)} | ${fr(r.first, base.first)} | ${fe(r.errHot)} | ${fe(r.errMany)} |`,
  );
}

// ------------------------------------------------------------------ (d) parseEasing
// casteljau alone (no peer parses CSS easing text): a new text each call (the real parse, a
// miss in the shared-easing cache) and one text over and over (a hit), each followed by one
// call of the easing, as a tween runtime does with a timing dictionary's `easing` string.
const TEXTS = 4096;
const fresh = Array.from(
  { length: TEXTS },
  (_, i) => `cubic-bezier(${(i % 97) / 97}, ${i / TEXTS}, ${(i % 89) / 89}, 1.${i})`,
);
const kinds = [
  'ease-out',
  'cubic-bezier(0.2, 0, 0, 1)',
  'steps(4, jump-end)',
  'linear(0, 0.25 25%, 1)',
];
const parseRows: string[] = [];
for (const [label, texts] of [
  ['new text each call (cubic-bezier)', fresh],
  ...kinds.map((k) => [`same text: ${k}`, new Array<string>(TEXTS).fill(k)] as const),
] as const) {
  const loop = new Function(
    'parse',
    'texts',
    `// ${label}\nlet s = 0; for (let i = 0; i < texts.length; i++) s += parse(texts[i])(0.37); return s;`,
  ) as (parse: (text: string) => Easing, texts: readonly string[]) => number;
  loop(parseEasing, texts);
  const times: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    const t = now();
    if (Number.isNaN(loop(parseEasing, texts))) console.log('(NaN)');
    times.push(((now() - t) * 1e6) / texts.length);
  }
  parseRows.push(`| ${label} | ${f1(median(times))} |`);
}
console.log('\n| (d) parseEasing + one call | ns |\n|---|---|');
for (const row of parseRows) console.log(row);

// ------------------------------------------------------------------ (e) the CSS keywords
// The (a) loop over each cubic keyword, for bezier-easing 3.2.0 and casteljau's two modes:
// ease-in and ease-out have a flat end (x2 = 1, x1 = 0), where t(x) behaves like √x.
const KEYWORDS: [string, [number, number, number, number]][] = [
  ['ease', [0.25, 0.1, 0.25, 1]],
  ['ease-in', [0.42, 0, 1, 1]],
  ['ease-out', [0, 0, 0.58, 1]],
  ['ease-in-out', [0.42, 0, 0.58, 1]],
];
const keywordContenders = [0, 1, 3].map((i) => contenders[i] as (typeof contenders)[number]);
const keywordRows: string[] = [];
for (const [keyword, k] of KEYWORDS) {
  const cells: string[] = [];
  for (const contender of keywordContenders) {
    const f = contender.make(...k);
    const loop = hotLoop(`${contender.name} ${keyword}`);
    for (let i = 0; i < 40; i++) loop(f, xs.subarray(0, 5000));
    const times: number[] = [];
    for (let r = 0; r < ROUNDS; r++) {
      const t = now();
      sink += loop(f, xs);
      times.push(((now() - t) * 1e6) / N);
    }
    cells.push(f1(median(times)));
  }
  keywordRows.push(`| ${keyword} | ${cells.join(' | ')} |`);
}
console.log(
  `\n| (e) keyword, ns per call | ${keywordContenders.map((c) => c.name).join(' | ')} |\n|---|---|---|---|`,
);
for (const row of keywordRows) console.log(row);
