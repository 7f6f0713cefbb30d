/**
 * Allocation and cost per frame when a scheduler's tweens use different easings (casteljau
 * only; a diagnostic beside bench/tween.bench.ts, whose contenders all share one function).
 *
 *   npm run bench -- tween-easings      (re-runs itself with --expose-gc and a 64–256 MB
 *                                        semi-space, so that no scavenge runs in a window)
 *
 * A JS call that V8 does not inline takes its double argument and returns its double result
 * boxed, each in a fresh 16-byte HeapNumber. With one easing the sampling loop's easing call
 * inlines it; a call site that has seen functions of several function literals is megamorphic
 * and is never inlined, so every tween eased by a non-integer-valued curve would allocate per
 * frame. Each case runs in its own child process (no case inherits another's call-site
 * feedback) and then all of them in one process, one after another (an app that mixes curves).
 *
 * Per case and N: bytes per tween per frame over a window of frames taken after a full GC and
 * settle frames (a full GC can drop optimised code; the frames before it is re-optimised run
 * unoptimised and box their numbers: the JIT, not the steady state), "gc" when the heap
 * shrank inside the window (a scavenge ran; the figure would be meaningless); ns per tween per
 * frame (best of 5 rounds); every object checked against 100·easing(progress).
 */
import { spawnSync } from 'node:child_process';
import {
  cubicBezier,
  ease,
  easeIn,
  easeInOut,
  easeOut,
  linear,
  parseEasing,
  steps,
} from '../src/easing/index';
import { Scheduler } from '../src/tween/index';
import { rerunWithFlags } from './rerun';

rerunWithFlags(['--expose-gc', '--min-semi-space-size=64', '--max-semi-space-size=256']);

type Ease = (x: number, before?: boolean) => number;
type EasingInput = Ease | string;
const quad: Ease = (x) => (x < 0.5 ? 2 * x * x : 1 - ((-2 * x + 2) * (-2 * x + 2)) / 2);

const CASES: Record<string, () => EasingInput[]> = {
  'one function (as bench/tween)': () => [quad],
  'one function, targets `{ x: 0 }`': () => [quad],
  'one cubic-bezier': () => [cubicBezier(0.3, 0.1, 0.3, 1)],
  'two cubic-beziers': () => [cubicBezier(0.3, 0.1, 0.3, 1), cubicBezier(0.4, 0, 0.2, 1)],
  'cubic-bezier + steps + function': () => [cubicBezier(0.3, 0.1, 0.3, 1), steps(5), quad],
  'the CSS keywords mixed': () => [linear, ease, easeIn, easeOut, easeInOut],
  // At 10^5 the frames sample progress ≈ 0.03: ease-out's flat start, its out-of-line path.
  'ease-out alone': () => [easeOut],
  'parseEasing strings mixed': () => [
    'ease-out',
    'cubic-bezier(0.1, 0.7, 1, 0.1)',
    'steps(4, jump-end)',
    'linear(0, 0.25 75%, 1)',
    'ease-in-out',
  ],
};
const NS = [1_000, 10_000, 100_000];
const DURATION = 100_000;
const DT = 1000 / 60;

interface Figures {
  bytes: string;
  ns: number;
  error: number;
}

const gc = (globalThis as { gc?: () => void }).gc;
if (!gc) throw new Error('run with --expose-gc (npm run bench does)');
const collect = gc;

/** One scheduler for the whole process (as an app has one), time only moves forwards. */
const scheduler = new Scheduler();
let time = 0;
scheduler.tick(time);

/**
 * N targets of a fresh class whose `x` holds a double from the start (as bench/tween.bench.ts),
 * or with `literal` the object literals `{ x: 0 }`: those share V8's hidden class `{x}` with
 * the keyframes literal `{ x: [0, 100] }`, whose array makes `x` a field of any value in every
 * `{x}` object; each double written into it is then a fresh HeapNumber.
 */
function makeTargets(n: number, literal: boolean): { x: number }[] {
  if (literal) return Array.from({ length: n }, () => ({ x: 0 }));
  const Target = class {
    x = 0.5;
  };
  return Array.from({ length: n }, () => {
    const o = new Target();
    o.x = 0;
    return o;
  });
}

function measure(inputs: EasingInput[], n: number, literalTargets = false): Figures {
  const easings = inputs.map((e) => (typeof e === 'string' ? parseEasing(e) : e));
  const objects = makeTargets(n, literalTargets);
  const tweens = objects.map((o, i) =>
    scheduler.animate(
      o,
      { x: [0, 100] },
      { duration: DURATION, easing: inputs[i % inputs.length] as EasingInput },
    ),
  );
  time += DT;
  const t0 = time; // the tweens start on this tick
  scheduler.tick(time);
  const frame = () => {
    time += DT;
    scheduler.tick(time);
  };
  // Warm-up: 2·10^6 tween-frames (at least 30 frames), inside the tweens' 100 s (6000 frames).
  const warm = Math.max(30, Math.min(2000, Math.ceil(2e6 / n)));
  for (let f = 0; f < warm; f++) frame();
  const perRound = Math.max(5, Math.min(600, Math.round(3e6 / n)));
  let best = Number.POSITIVE_INFINITY;
  for (let round = 0; round < 5; round++) {
    const r0 = performance.now();
    for (let f = 0; f < perRound; f++) frame();
    best = Math.min(best, (performance.now() - r0) / perRound);
  }
  collect();
  for (let f = 0, settle = Math.max(20, Math.ceil(2e5 / n)); f < settle; f++) frame();
  // At most 5·10^5 tween-frames (16 MB at 32 B each), inside the 64 MB semi-space.
  const frames = Math.max(5, Math.min(200, Math.round(5e5 / n)));
  const h0 = process.memoryUsage().heapUsed;
  for (let f = 0; f < frames; f++) frame();
  const h1 = process.memoryUsage().heapUsed;
  const perTween = (h1 - h0) / frames / n;
  const bytes = h1 < h0 ? 'gc' : perTween.toFixed(2);
  const progress = (time - t0) / DURATION;
  let error = 0;
  objects.forEach((o, i) => {
    const e = easings[i % easings.length] as Ease;
    error = Math.max(error, Math.abs(o.x - 100 * e(progress, false)));
  });
  for (const t of tweens) t.cancel();
  return { bytes, ns: (best * 1e6) / n, error };
}

function runCase(name: string): Figures[] {
  const make = CASES[name];
  if (!make) throw new Error(`unknown case ${name}`);
  return NS.map((n) => measure(make(), n, name.includes('{ x: 0 }')));
}

const only = process.env.TWEEN_EASINGS_CASE;
if (only !== undefined) {
  console.log(JSON.stringify(runCase(only)));
  process.exit(0);
}

const names = Object.keys(CASES);
const own = names.map((name) => {
  const run = spawnSync(process.execPath, [...process.execArgv, process.argv[1] as string], {
    env: { ...process.env, TWEEN_EASINGS_CASE: name },
    encoding: 'utf8',
  });
  if (run.status !== 0) throw new Error(`case ${name} failed:\n${run.stderr}`);
  return JSON.parse(run.stdout.trim()) as Figures[];
});
const shared = names.map(runCase);

const cell = (f: Figures) => `${f.bytes} B, ${f.ns.toFixed(1)} ns`;
console.log(
  `node ${process.version}, ${new Date(performance.timeOrigin).toISOString()}, ${process.env.BENCH_PINNED === undefined ? 'not pinned' : `pinned to CPU ${process.env.BENCH_PINNED}`}`,
);
console.log(
  'Bytes allocated per tween per frame and ns per tween per frame, N = 10^3 / 10^4 / 10^5',
);
console.log('| easings | own process | all cases in one process, in this order | max |error| |');
console.log('|---|---|---|---:|');
names.forEach((name, i) => {
  const a = own[i] as Figures[];
  const b = shared[i] as Figures[];
  const error = Math.max(...a.map((f) => f.error), ...b.map((f) => f.error));
  console.log(
    `| ${name} | ${a.map(cell).join(' / ')} | ${b.map(cell).join(' / ')} | ${error.toExponential(1)} |`,
  );
});
for (const [i, name] of names.entries()) {
  for (const f of [...(own[i] as Figures[]), ...(shared[i] as Figures[])]) {
    if (f.error > 1e-9) console.log(`WARNING: ${name} is off by ${f.error}`);
  }
}
