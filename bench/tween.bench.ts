/**
 * Tween runtime per frame: casteljau's Scheduler against GSAP, tween.js, anime.js 4, Motion 14
 * and a bare struct-of-arrays floor, all driven by manual ticks on a virtual clock.
 *
 * N tweens (10^3, 10^4, 10^5), one numeric property each on its own plain object `{ x: 0 }`,
 * 0 → 100 over 100 s with the same quadratic in-out easing function, all mid-flight.
 * Measured: ns per tween per frame, bytes allocated per frame (heapUsed delta over frames with
 * a semi-space large enough that no scavenge runs; "gc" marks a run where one did), create +
 * first frame per tween (cold, then warm: best of fresh rounds), and the typed-array batch
 * against its floor. Every contender's values are checked against 100·ease((t − t0)/100 s)
 * before its figures count.
 *
 *   npx tsx bench/tween.bench.ts          (re-runs itself with --expose-gc --max-semi-space-size=256)
 */
import { rerunWithFlags } from './rerun';

rerunWithFlags(['--expose-gc', '--max-semi-space-size=256']);

// The virtual clock: anime.js reads Date.now (captured when it loads), so fake it first.
let fakeNow = 0;
Date.now = () => fakeNow;

const gc = (globalThis as { gc?: () => void }).gc ?? (() => {});
const now = () => performance.now();

const [{ gsap }, TWEEN, anime, motion, tween] = await Promise.all([
  import('gsap'),
  import('@tweenjs/tween.js'),
  import('animejs'),
  import('motion'),
  import('../src/tween/index'),
]);

const ease = (x: number): number => (x < 0.5 ? 2 * x * x : 1 - ((-2 * x + 2) * (-2 * x + 2)) / 2);
const DURATION = 100_000;
let T0 = 1000;
const DT = 1000 / 60;

interface Contender {
  readonly name: string;
  /** Creates N tweens on `objects` starting at T0 and renders the first frame at T0. */
  setup(objects: { x: number }[]): void;
  /** Renders the frame at time t (ms). */
  frame(t: number): void;
  teardown(): void;
}

// ---- contenders -------------------------------------------------------------------------

function casteljau(): Contender {
  // One scheduler for the whole run, as GSAP, anime.js and Motion keep one global timeline.
  const s = new tween.Scheduler();
  let tweens: { cancel(): void }[] = [];
  return {
    name: 'casteljau',
    setup(objects) {
      s.tick(T0 - DT);
      tweens = objects.map((o) =>
        s.animate(o, { x: [0, 100] }, { duration: DURATION, easing: ease }),
      );
      s.tick(T0);
    },
    frame(t) {
      s.tick(t);
    },
    teardown() {
      for (const t of tweens) t.cancel();
      tweens = [];
    },
  };
}

function gsapContender(): Contender {
  gsap.ticker.remove(gsap.updateRoot);
  gsap.ticker.lagSmoothing(0);
  gsap.ticker.sleep();
  let tweens: gsap.core.Tween[] = [];
  return {
    name: 'GSAP 3',
    setup(objects) {
      gsap.updateRoot(T0 / 1000);
      tweens = objects.map((o) => gsap.to(o, { x: 100, duration: DURATION / 1000, ease }));
      // A root render at an unchanged time renders nothing: GSAP initialises a tween (reads
      // its start value, builds its PropTween) and writes it on the first frame after its
      // start, so that frame is 1 µs later (the values then are T0's to within 1e-9).
      gsap.updateRoot((T0 + 0.001) / 1000);
    },
    frame(t) {
      gsap.updateRoot(t / 1000);
    },
    teardown() {
      for (const t of tweens) t.kill();
      tweens = [];
    },
  };
}

function tweenJs(): Contender {
  let group = new TWEEN.Group();
  return {
    name: 'tween.js 25',
    setup(objects) {
      group = new TWEEN.Group();
      for (const o of objects) {
        new TWEEN.Tween(o, group).to({ x: 100 }, DURATION).easing(ease).start(T0);
      }
      group.update(T0);
    },
    frame(t) {
      group.update(t);
    },
    teardown() {
      group.removeAll();
    },
  };
}

function animeJs(): Contender {
  anime.engine.useDefaultMainLoop = false;
  let animations: { cancel(): unknown }[] = [];
  return {
    name: 'anime.js 4',
    setup(objects) {
      fakeNow = T0;
      animations = objects.map((o) =>
        anime.animate(o, { x: [0, 100], duration: DURATION, ease, composition: 'none' }),
      );
      anime.engine.update();
    },
    frame(t) {
      fakeNow = t;
      anime.engine.update();
    },
    teardown() {
      for (const a of animations) a.cancel();
      animations = [];
      anime.engine.update();
      // The engine unlinks cancelled animations on a pass at a later time: without this one,
      // animations cancelled before any frame stayed reachable (≈ 1 kB each, ≈ 600 MB of heap
      // by the end of the bench, which slowed every later contender's GC).
      fakeNow += DT;
      anime.engine.update();
    },
  };
}

function motionContender(): Contender {
  motion.MotionGlobalConfig.useManualTiming = true;
  let animations: { stop(): void }[] = [];
  return {
    name: 'Motion 14',
    setup(objects) {
      motion.processFrame(T0 - DT);
      animations = objects.map((o) =>
        motion.animateValue({
          keyframes: [0, 100],
          duration: DURATION,
          ease,
          onUpdate: (v: number) => {
            o.x = v;
          },
        }),
      );
      motion.processFrame(T0);
    },
    frame(t) {
      motion.processFrame(t);
    },
    teardown() {
      for (const a of animations) a.stop();
      animations = [];
    },
  };
}

/** The floor: start and 1/duration in Float64Arrays, one loop writing the objects. */
function floor(): Contender {
  let objs: { x: number }[] = [];
  let start = new Float64Array(0);
  let inverse = new Float64Array(0);
  let from = new Float64Array(0);
  let to = new Float64Array(0);
  return {
    name: 'floor (SoA loop)',
    setup(objects) {
      objs = objects;
      const n = objects.length;
      start = new Float64Array(n).fill(T0);
      inverse = new Float64Array(n).fill(1 / DURATION);
      from = new Float64Array(n).fill(0);
      to = new Float64Array(n).fill(100);
      this.frame(T0);
    },
    frame(t) {
      for (let i = 0; i < objs.length; i++) {
        let p = (t - (start[i] as number)) * (inverse[i] as number);
        // biome-ignore lint/complexity/useMathMinMax: the floor is the barest loop
        p = p < 0 ? 0 : p > 1 ? 1 : p;
        const e = ease(p);
        (objs[i] as { x: number }).x = (from[i] as number) * (1 - e) + (to[i] as number) * e;
      }
    },
    teardown() {
      objs = [];
    },
  };
}

// ---- harness ----------------------------------------------------------------------------

interface Result {
  ns: number;
  bytes: string;
  create: number;
  /** create + first frame again after warm-up, best of 5 rounds. */
  warm: number;
  error: number;
  /** heapUsed after teardown and a full GC, minus before setup (MB): what the contender keeps. */
  kept: number;
}

function targetClass(): new () => { x: number } {
  return class {
    x = 0.5;
  };
}

/**
 * Fresh objects of a fresh class for every run, so that no contender inherits another's hidden
 * class or allocation-site feedback; `x` holds a double from the start.
 */
function makeObjects(n: number, Target = targetClass()): { x: number }[] {
  const objects: { x: number }[] = [];
  for (let i = 0; i < n; i++) objects.push(new Target());
  for (const o of objects) o.x = 0;
  return objects;
}

function warmRounds(n: number): number {
  return Math.max(5, Math.ceil(1e5 / n));
}

/** A contender with N live tweens between its setup and its teardown (see `measureAll`). */
interface Live {
  readonly c: Contender;
  readonly n: number;
  readonly Target: new () => { x: number };
  readonly objects: { x: number }[];
  /** heapUsed before its setup (after a full GC). */
  readonly base: number;
  /** Its tweens' start time and its current frame time. */
  readonly t0: number;
  t: number;
  create: number;
  best: number;
}

/** Every contender's clock only moves forwards: a new start is past every time used so far. */
let latest = 0;
function nextStart(): number {
  latest = Math.max(latest, fakeNow) + 10 * DURATION;
  T0 = latest;
  fakeNow = T0;
  return T0;
}

function frame(live: Live): void {
  live.t += DT;
  if (live.t > latest) latest = live.t;
  live.c.frame(live.t);
}

/** Setup (cold create + first frame) and warm-up of one contender. */
function start(c: Contender, n: number): Live {
  const t0 = nextStart();
  const Target = targetClass();
  const objects = makeObjects(n, Target);
  gc();
  const base = process.memoryUsage().heapUsed;
  const c0 = now();
  c.setup(objects);
  const create = ((now() - c0) * 1e6) / n;
  const live: Live = { c, n, Target, objects, base, t0, t: t0, create, best: Infinity };
  // Warm-up: 2·10^6 tween-frames (2000 frames at N = 10^3, where 30, and even 300, left the
  // hot loop of some contenders, casteljau's included, between a deopt and its
  // re-optimisation: the first N measured is the first time each contender runs). All the
  // frames of a run stay inside the 100 s of the tweens (6000 frames).
  const warmFrames = Math.max(30, Math.min(2000, Math.ceil(2e6 / n)));
  for (let f = 0; f < warmFrames; f++) frame(live);
  return live;
}

/** One timed round of frames; keeps the contender's best. */
function round(live: Live): void {
  const frames = Math.max(5, Math.min(300, Math.round(1.5e6 / live.n)));
  const r0 = now();
  for (let f = 0; f < frames; f++) frame(live);
  live.best = Math.min(live.best, (now() - r0) / frames);
}

/** Allocation, values, teardown and heap kept, for one contender. */
function finish(live: Live): Result {
  const { c, n } = live;
  // Allocation: heapUsed across frames after a full GC, and max(20, 2·10^5 / N) frames after it
  // (a full GC can throw away optimised code whose embedded objects died, and the frames until
  // it is re-optimised run unoptimised and box their numbers: that is the JIT, not the steady
  // state; 20 frames, 2·10^4 tween-frames at N = 10^3, were not always enough for it).
  gc();
  const settle = Math.max(20, Math.ceil(2e5 / n));
  for (let f = 0; f < settle; f++) frame(live);
  const frames = Math.max(5, Math.min(200, Math.round(2e6 / n)));
  const h0 = process.memoryUsage().heapUsed;
  for (let f = 0; f < frames; f++) frame(live);
  const h1 = process.memoryUsage().heapUsed;
  const perFrame = (h1 - h0) / frames;
  const bytes = h1 < h0 ? 'gc' : perFrame < 1 ? '0' : perFrame.toFixed(0);
  // Correctness: every object against the expected value at the last frame.
  fakeNow = live.t;
  const expected = 100 * ease((live.t - live.t0) / DURATION);
  let error = 0;
  for (const o of live.objects) error = Math.max(error, Math.abs(o.x - expected));
  c.teardown();
  gc();
  const kept = (process.memoryUsage().heapUsed - live.base) / 1e6;
  return { ns: (live.best * 1e6) / n, bytes, create: live.create, warm: Infinity, error, kept };
}

/**
 * Create again, warm: fresh objects of the same class each round (no new hidden class for the
 * write sites); the best round (the setup's figure is the cold one). At least 10^5 creations in
 * all, so that at N = 10^3 the figure is not the JIT's tier-up; every contender gets the same
 * rounds.
 */
function warmCreate(live: Live, result: Result): void {
  const { c, n } = live;
  nextStart();
  const fresh = makeObjects(n, live.Target);
  gc();
  const w0 = now();
  c.setup(fresh);
  result.warm = Math.min(result.warm, ((now() - w0) * 1e6) / n);
  c.teardown();
}

/**
 * Every contender at one N: each is set up and warmed, then the timed rounds are interleaved
 * (round 1 of every contender, then round 2, …), so that a change of machine speed during the
 * run (another process's load; on the VM of bench/tween.md one vCPU at times runs every loop
 * 1.4–1.9× slower) falls on every contender alike instead of on whichever was being timed;
 * then each is finished, the last set up first (its heap baseline holds the others' tweens,
 * which are still alive then; the heap an earlier one keeps is its reading minus what the
 * later ones kept); then the warm create rounds, interleaved in the same way.
 */
function measureAll(contenders: Contender[], n: number): Result[] {
  const lives = contenders.map((c) => start(c, n));
  // 10 rounds of half the frames of the former 5: the same frames, twice the chances for each
  // contender to be timed in a round the machine did not slow down.
  for (let r = 0; r < 10; r++) for (const live of lives) round(live);
  const results: Result[] = [];
  // What the later contenders still keep is in each earlier one's heap reading too.
  let later = 0;
  for (let k = lives.length - 1; k >= 0; k--) {
    const result = finish(lives[k] as Live);
    result.kept -= later;
    later += result.kept;
    results[k] = result;
  }
  // The warm creates interleaved too (round 1 of every contender, then round 2, …).
  for (let k = 0; k < warmRounds(n); k++) {
    for (let i = 0; i < lives.length; i++) warmCreate(lives[i] as Live, results[i] as Result);
  }
  return results;
}

/**
 * The batch's floor: the bare loop as a top-level function of its arrays. (A closure over them
 * is what TurboFan specialises to its context the first time, embedding the arrays and their
 * lengths: 2.1–2.5 ns at the first N and 4.6–5.4 ns at every later N in one process; the
 * table shows that closure too, as `closure floor`.)
 */
function floorLoop(
  t: number,
  n: number,
  start: Float64Array,
  inverse: Float64Array,
  from: Float64Array,
  to: Float64Array,
  values: Float64Array,
): void {
  for (let i = 0; i < n; i++) {
    let p = (t - (start[i] as number)) * (inverse[i] as number);
    // biome-ignore lint/complexity/useMathMinMax: the floor is the barest loop
    p = p < 0 ? 0 : p > 1 ? 1 : p;
    const e = ease(p);
    values[i] = (from[i] as number) * (1 - e) + (to[i] as number) * e;
  }
}

function batchVsFloor(n: number): { batch: number; floor: number; closure: number; error: number } {
  const batch = new tween.TweenBatch(n, { easing: ease });
  for (let i = 0; i < n; i++) batch.add(0, 100, DURATION, 0, T0);
  const start = new Float64Array(n).fill(T0);
  const inverse = new Float64Array(n).fill(1 / DURATION);
  const from = new Float64Array(n);
  const to = new Float64Array(n).fill(100);
  const values = new Float64Array(n);
  const closureValues = new Float64Array(n);
  const closureFrame = (t: number) => {
    for (let i = 0; i < n; i++) {
      let p = (t - (start[i] as number)) * (inverse[i] as number);
      // biome-ignore lint/complexity/useMathMinMax: the floor is the barest loop
      p = p < 0 ? 0 : p > 1 ? 1 : p;
      const e = ease(p);
      closureValues[i] = (from[i] as number) * (1 - e) + (to[i] as number) * e;
    }
  };
  const frames = Math.max(20, Math.min(2000, Math.round(2e7 / n)));
  let bestBatch = Number.POSITIVE_INFINITY;
  let bestFloor = Number.POSITIVE_INFINITY;
  let bestClosure = Number.POSITIVE_INFINITY;
  let t = T0;
  for (let round = 0; round < 7; round++) {
    let r0 = now();
    for (let f = 0; f < frames; f++) {
      t += DT;
      batch.update(t);
    }
    bestBatch = Math.min(bestBatch, (now() - r0) / frames);
    r0 = now();
    for (let f = 0; f < frames; f++) floorLoop(t, n, start, inverse, from, to, values);
    bestFloor = Math.min(bestFloor, (now() - r0) / frames);
    r0 = now();
    for (let f = 0; f < frames; f++) closureFrame(t);
    bestClosure = Math.min(bestClosure, (now() - r0) / frames);
  }
  let error = 0;
  for (let k = 0; k < n; k++) {
    const v = batch.values[k] as number;
    error = Math.max(
      error,
      Math.abs(v - (values[k] as number)),
      Math.abs(v - (closureValues[k] as number)),
    );
  }
  return {
    batch: (bestBatch * 1e6) / n,
    floor: (bestFloor * 1e6) / n,
    closure: (bestClosure * 1e6) / n,
    error,
  };
}

/**
 * 10^6 create-and-finish cycles: the heap after equals the heap before. 10^5 cycles run first,
 * so that the code and type feedback the JIT builds for this loop are not counted as kept.
 */
function releaseCheck(): { before: number; after: number } {
  const s = new tween.Scheduler();
  s.tick(0);
  const target = { x: 0 };
  let t = 0;
  const cycle = () => {
    const a = s.animate(target, { x: [0, 1] }, { duration: 10 });
    a.onComplete = () => {};
    t += 16;
    s.tick(t);
    t += 16;
    s.tick(t);
  };
  for (let i = 0; i < 100_000; i++) cycle();
  // Full GCs age the bytecode of functions that no longer run (the other contenders') until V8
  // flushes it: without several here, that flushing lands between the two readings (≈ −0.26 MB).
  for (let k = 0; k < 8; k++) gc();
  const before = process.memoryUsage().heapUsed;
  for (let i = 0; i < 1_000_000; i++) cycle();
  for (let k = 0; k < 8; k++) gc();
  const after = process.memoryUsage().heapUsed;
  if (s.size !== 0) throw new Error(`releaseCheck: ${s.size} tweens still held`);
  return { before, after };
}

// Every contender inlines this one easing function, whose type feedback is shared: run it over
// its whole domain first, so that the first contender whose frames cross progress 0.5 (during
// its timed rounds at N = 10^3) is not the one deoptimised there.
let easeSum = 0;
for (let i = 0; i <= 10_000; i++) easeSum += ease(i / 10_000);
if (!(easeSum > 0)) throw new Error('ease warm-up');

const contenders = [floor(), casteljau(), gsapContender(), tweenJs(), animeJs(), motionContender()];
const fmt = (x: number, d = 1) => (x >= 100 ? x.toFixed(0) : x.toFixed(d));

console.log(
  `node ${process.version}, ${new Date(performance.timeOrigin).toISOString()}, ${process.env.BENCH_PINNED === undefined ? 'not pinned' : `pinned to CPU ${process.env.BENCH_PINNED}`}`,
);
for (const n of [1_000, 10_000, 100_000]) {
  // Motion needs ~10 ms per 10^4 tweens per frame; at 10^5 it is run on request only.
  const skip = (c: Contender) =>
    c.name.startsWith('Motion') && n > 10_000 && process.env.BENCH_MOTION_1E5 !== '1';
  const measured = measureAll(
    contenders.filter((c) => !skip(c)),
    n,
  );
  const rows: [string, Result][] = contenders.map((c) => [
    c.name,
    skip(c)
      ? { ns: Number.NaN, bytes: '-', create: Number.NaN, warm: Number.NaN, error: 0, kept: 0 }
      : (measured.shift() as Result),
  ]);
  const ours = rows.find(([name]) => name === 'casteljau')?.[1];
  const peers = rows.filter(([name]) => name !== 'casteljau' && !name.startsWith('floor'));
  const fastest = Math.min(...peers.map(([, r]) => r.ns).filter((x) => !Number.isNaN(x)));
  const gsapRow = rows.find(([name]) => name.startsWith('GSAP'))?.[1];
  const gsapCreate = gsapRow?.create ?? Number.NaN;
  const gsapWarm = gsapRow?.warm ?? Number.NaN;
  console.log(`\nN = ${n}`);
  console.log(
    `| contender | ns / tween / frame | × casteljau | bytes / frame | create + first frame, cold (ns / tween) | warm, best of ${warmRounds(n)} | max |error| | heap kept after teardown (MB) |`,
  );
  console.log('|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const [name, r] of rows) {
    const ratio = ours ? r.ns / ours.ns : Number.NaN;
    console.log(
      `| ${name} | ${fmt(r.ns)} | ${fmt(ratio, 2)} | ${r.bytes} | ${fmt(r.create)} | ${fmt(r.warm)} | ${r.error.toExponential(1)} | ${r.kept.toFixed(1)} |`,
    );
  }
  if (ours) {
    console.log(
      `casteljau per frame = ${(ours.ns / fastest).toFixed(3)} × fastest peer (target ≤ 0.25); create = ${(ours.create / gsapCreate).toFixed(3)} × GSAP cold, ${(ours.warm / gsapWarm).toFixed(3)} × GSAP warm (target ≤ 0.25)`,
    );
  }
  for (const [name, r] of rows) {
    if (r.error > 0.05) console.log(`WARNING: ${name} is off by ${r.error} at N = ${n}`);
  }
}

console.log('\nTyped-array batch (TweenBatch.update) vs a bare SoA loop into a Float64Array');
console.log(
  '| N | batch ns / item | floor ns / item | batch / floor | closure floor ns / item | max |diff| |',
);
console.log('|---:|---:|---:|---:|---:|---:|');
for (const n of [1_000, 10_000, 100_000]) {
  const r = batchVsFloor(n);
  console.log(
    `| ${n} | ${fmt(r.batch, 2)} | ${fmt(r.floor, 2)} | ${(r.batch / r.floor).toFixed(2)} | ${fmt(r.closure, 2)} | ${r.error} |`,
  );
}

const release = releaseCheck();
console.log(
  `\n10^6 create-and-finish cycles: heapUsed ${(release.before / 1e6).toFixed(2)} MB → ${(release.after / 1e6).toFixed(2)} MB (Δ ${((release.after - release.before) / 1e3).toFixed(1)} kB)`,
);
// Some contender leaves a timer behind; the parent process waits for this one to exit.
process.exit(0);
