/**
 * computeTiming: ns per call, spec and chromium modes, with and without `out`.
 *
 *   npx tsx bench/timing.bench.ts            (or: npm run bench -- timing)
 *
 * 256 seeded-random timings (all directions and fills, fractional and infinite iterations,
 * zero and infinite durations, negative delays, linear easing) × 4096 local times spread over
 * each timing's whole time line (before, active, after), the same inputs for every contender.
 * The floor is a bare `(t − delay) / duration` iteration-progress loop on the simplest timing
 * family (forwards fill, one direction), which the full model cannot beat. Ratios are to the
 * spec mode with `out` in the same run (the machine is shared; only in-run ratios mean anything).
 * Each contender is first checked against `computeTiming` without `out`.
 * Heap growth per call is measured for the `out` variants: no object is allocated, but V8 boxes
 * a non-integer double stored into a field that may also hold null (16 B per HeapNumber).
 */
import { computeTiming, createComputedTiming } from '../src/timing/compute';
import { normalizeTiming } from '../src/timing/normalize';
import type { ComputedTiming, EffectTiming, NormalizedTiming } from '../src/timing/types';

let seed = 20261213;
const random = (): number => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const pick = <T>(values: readonly T[]): T => values[Math.floor(random() * values.length)] as T;

const TIMINGS = 256;
const TIMES = 4096;
const timings: NormalizedTiming[] = [];
for (let i = 0; i < TIMINGS; i++) {
  const input: EffectTiming = {
    delay: pick([0, 0, 250, -300]) * random(),
    endDelay: pick([0, 0, 400, -200]) * random(),
    duration: pick([0, 1000, 1000, 1000, Number.POSITIVE_INFINITY]) * (0.5 + random()) || 0,
    iterations: pick([1, 1, 2.5, 3, 0, Number.POSITIVE_INFINITY]),
    iterationStart: pick([0, 0, 0.25, 1.5]),
    direction: pick(['normal', 'reverse', 'alternate', 'alternate-reverse'] as const),
    fill: pick(['none', 'forwards', 'backwards', 'both', 'auto'] as const),
  };
  timings.push(normalizeTiming(input));
}
const times = new Float64Array(TIMES);
for (let i = 0; i < TIMES; i++) times[i] = -500 + 4500 * random();

// The floor's own family: delay d, duration D, forwards fill, normal direction, one iteration.
const floorDelay = new Float64Array(TIMINGS);
const floorDuration = new Float64Array(TIMINGS);
for (let i = 0; i < TIMINGS; i++) {
  floorDelay[i] = 250 * random();
  floorDuration[i] = 500 + 1000 * random();
}
const floorTimings = Array.from({ length: TIMINGS }, (_, i) =>
  normalizeTiming({ delay: floorDelay[i], duration: floorDuration[i], fill: 'forwards' }),
);

type Run = () => number;
const out = createComputedTiming();

function slice(options: { compat?: 'chromium' } | undefined): number {
  let sum = 0;
  for (let i = 0; i < 16; i++) {
    const t = timings[i] as NormalizedTiming;
    for (let j = 0; j < TIMES; j++)
      sum += computeTiming(t, times[j] as number, options, out).currentIteration ?? 0;
  }
  return sum;
}

const contenders: { name: string; run: Run; check: () => void; heap: boolean; slice: Run }[] = [
  {
    name: 'computeTiming spec, out',
    run: () => {
      let sum = 0;
      for (let i = 0; i < TIMINGS; i++) {
        const t = timings[i] as NormalizedTiming;
        for (let j = 0; j < TIMES; j++)
          sum += computeTiming(t, times[j] as number, undefined, out).progress ?? 0;
      }
      return sum;
    },
    check: () => compare(undefined, true),
    heap: true,
    slice: () => slice(undefined),
  },
  {
    name: 'computeTiming chromium, out',
    run: () => {
      const options = { compat: 'chromium' } as const;
      let sum = 0;
      for (let i = 0; i < TIMINGS; i++) {
        const t = timings[i] as NormalizedTiming;
        for (let j = 0; j < TIMES; j++)
          sum += computeTiming(t, times[j] as number, options, out).progress ?? 0;
      }
      return sum;
    },
    check: () => compare('chromium', true),
    heap: true,
    slice: () => slice({ compat: 'chromium' }),
  },
  {
    name: 'computeTiming spec, new object',
    run: () => {
      let sum = 0;
      for (let i = 0; i < TIMINGS; i++) {
        const t = timings[i] as NormalizedTiming;
        for (let j = 0; j < TIMES; j++) sum += computeTiming(t, times[j] as number).progress ?? 0;
      }
      return sum;
    },
    check: () => compare(undefined, false),
    heap: false,
    slice: () => 0,
  },
  {
    name: 'floor: (t − delay) / duration',
    run: () => {
      let sum = 0;
      for (let i = 0; i < TIMINGS; i++) {
        const d = floorDelay[i] as number;
        const inv = 1 / (floorDuration[i] as number);
        for (let j = 0; j < TIMES; j++) {
          const p = ((times[j] as number) - d) * inv;
          sum += Math.min(Math.max(p, 0), 1);
        }
      }
      return sum;
    },
    check: () => {
      for (let i = 0; i < TIMINGS; i++) {
        for (let j = 0; j < TIMES; j += 97) {
          const t = times[j] as number;
          const p = Math.min(
            Math.max((t - (floorDelay[i] as number)) / (floorDuration[i] as number), 0),
            1,
          );
          const r = computeTiming(floorTimings[i] as NormalizedTiming, t);
          const expected = r.progress ?? 0; // fill none before the delay: 0 either way
          if (Math.abs(p - expected) > 1e-12)
            throw new Error(`floor wrong at ${i}, ${t}: ${p} vs ${expected}`);
        }
      }
    },
    heap: false,
    slice: () => 0,
  },
];

function compare(compat: 'chromium' | undefined, withOut: boolean): void {
  const scratch: ComputedTiming = createComputedTiming();
  for (let i = 0; i < TIMINGS; i++) {
    for (let j = 0; j < TIMES; j += 31) {
      const t = timings[i] as NormalizedTiming;
      const fresh = computeTiming(t, times[j] as number, { compat });
      const got = withOut ? computeTiming(t, times[j] as number, { compat }, scratch) : fresh;
      for (const key of Object.keys(fresh) as (keyof ComputedTiming)[]) {
        if (!Object.is(fresh[key], got[key]))
          throw new Error(`${key} differs at ${i}, ${times[j]}`);
      }
    }
  }
}

const gc = (globalThis as { gc?: () => void }).gc;
const CALLS = TIMINGS * TIMES;
const ROUNDS = 7;
let sink = 0;
for (const c of contenders) c.check();
for (const c of contenders) for (let w = 0; w < 3; w++) sink += c.run(); // warm-up

const best = new Map<string, number>();
for (let round = 0; round < ROUNDS; round++) {
  for (const c of contenders) {
    const start = process.hrtime.bigint();
    sink += c.run();
    const ns = Number(process.hrtime.bigint() - start) / CALLS;
    best.set(c.name, Math.min(best.get(c.name) ?? Number.POSITIVE_INFINITY, ns));
  }
}

// Heap growth per call, on a slice small enough (16 timings × 4096 times) that no scavenge runs
// inside it: the median of 5 slices.
const heapPerCall = new Map<string, number>();
if (gc) {
  const SLICE = 16 * TIMES;
  for (const c of contenders) {
    if (!c.heap) continue;
    const growth: number[] = [];
    for (let k = 0; k < 5; k++) {
      gc();
      const before = process.memoryUsage().heapUsed;
      sink += c.slice();
      growth.push((process.memoryUsage().heapUsed - before) / SLICE);
    }
    growth.sort((a, b) => a - b);
    heapPerCall.set(c.name, growth[2] as number);
  }
}

const baseline = best.get('computeTiming spec, out') as number;
console.log(
  `computeTiming, ${TIMINGS} timings × ${TIMES} times, best of ${ROUNDS} rounds (${process.version})`,
);
console.log('| contender | ns/call | ratio | heap B/call |');
console.log('|---|---:|---:|---:|');
for (const c of contenders) {
  const ns = best.get(c.name) as number;
  const heap = heapPerCall.get(c.name);
  console.log(
    `| ${c.name} | ${ns.toFixed(1)} | ${(ns / baseline).toFixed(2)} | ${heap === undefined ? '—' : heap.toFixed(3)} |`,
  );
}
if (!gc) console.log('(run with node --expose-gc for heap figures)');
if (sink === 42) console.log('');
