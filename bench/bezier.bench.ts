/**
 * Bézier geometry: ns per call, casteljau beside three.js and bezier-js on the same inputs.
 *
 *   npx tsx bench/bezier.bench.ts            (or: npm run bench -- bezier)
 *
 * Questions (the speed targets):
 *  1. bezierPoint on a cubic vs the bare inline Bernstein formula (target ≤ 1.5×).
 *  2. bezierLength at accuracy 1e-6 vs bezier-js length() (24-point Gauss–Legendre).
 *  3. arcLength(…).pointAt(s, out) vs three.js getPointAt(u, out) (cached 200-entry table), on a
 *     single cubic and on a 50-point centripetal Catmull-Rom road; the along-path error of each
 *     is measured against a fine reference and printed beside the time.
 *  4. Building the table: arcLength(curve) per cubic segment vs three.js updateArcLengths().
 *  5. Nearest point: bezierNearest vs bezier-js project().
 * Inputs are pre-generated (seeded), each contender is checked for correct values first, there is
 * a warm-up, then 9 rounds with the contenders of each question interleaved (A B, B A, …) so that
 * load changes hit all of them alike; the median time and the median per-round ratio are reported.
 * The machine is shared: only ratios within one run mean anything.
 */
import { createRequire } from 'node:module';
import * as THREE from 'three';
import { arcLength } from '../src/bezier/arc-length';
import { catmullRom } from '../src/bezier/catmull-rom';
import { bezierLength } from '../src/bezier/length';
import { bezierNearest } from '../src/bezier/nearest';
import { bezierPoint } from '../src/bezier/point';
import type { Point2, Point3 } from '../src/bezier/types';

interface BjPoint {
  x: number;
  y: number;
  z?: number;
}
interface BjBezier {
  length(): number;
  get(t: number): BjPoint;
  project(p: BjPoint): BjPoint & { t: number; d: number };
}
const { Bezier } = createRequire(import.meta.url)('bezier-js') as {
  Bezier: new (points: BjPoint[]) => BjBezier;
};

let seed = 20261213;
const random = (): number => {
  seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

const gc = (globalThis as { gc?: () => void }).gc;
const bezierPointLocal = bezierPoint;

/** A contender: `body(n)` runs n calls and returns a checksum. */
interface Job {
  body: (n: number) => number;
  n: number;
}
/** Deferred: the contenders of one question are timed interleaved (A B A B …) at the end. */
const measure = (body: (n: number) => number, n: number): Job => ({ body, n });

interface Row {
  group: string;
  name: string;
  job: Job;
  ns: number;
  ratio: number;
  note: string;
}
const rows: Row[] = [];
const add = (group: string, name: string, job: Job, note = '') =>
  rows.push({ group, name, job, ns: 0, ratio: 1, note });

/**
 * Times each question's contenders in 9 interleaved rounds after a warm-up; keeps the median ns and
 * the median of the per-round ratios to the first contender. Within a round the contenders run
 * back to back, in alternating order (A B, then B A), so a load burst on the shared machine that
 * outlasts a pair hits both sides of the ratio alike.
 */
function runAll() {
  const groups = [...new Set(rows.map((r) => r.group))];
  let sink = 0;
  for (const g of groups) {
    const members = rows.filter((r) => r.group === g);
    for (const m of members) for (let w = 0; w < 3; w++) sink += m.job.body(m.job.n);
    const times = members.map((): number[] => []);
    for (let round = 0; round < 9; round++) {
      const order = members.map((_, i) => i);
      if (round % 2) order.reverse();
      for (const i of order) {
        const m = members[i];
        gc?.();
        const t0 = performance.now();
        sink += m.job.body(m.job.n);
        times[i].push(((performance.now() - t0) * 1e6) / m.job.n);
      }
    }
    const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
    members.forEach((m, i) => {
      m.ns = median(times[i]);
      m.ratio = median(times[i].map((t, round) => t / times[0][round]));
    });
  }
  if (Number.isNaN(sink)) throw new Error('bench: NaN checksum');
}

const check = (ok: boolean, what: string) => {
  if (!ok) throw new Error(`bench: ${what}`);
};

// ------------------------------------------------------------------ inputs
const S: Point2[] = [
  { x: 0, y: 0 },
  { x: 100, y: 200 },
  { x: 300, y: -100 },
  { x: 400, y: 100 },
];
const H: Point2[] = [
  { x: 0, y: 0 },
  { x: 500, y: 400 },
  { x: -200, y: 300 },
  { x: 300, y: -20 },
];
const N = 4096;
const us = new Float64Array(N);
for (let i = 0; i < N; i++) us[i] = random();

// ------------------------------------------------------------------ reference (adaptive GL, fine)
function speed2(P: Point2[], t: number): number {
  const s = 1 - t;
  const x =
    3 * (s * s * (P[1].x - P[0].x) + 2 * s * t * (P[2].x - P[1].x) + t * t * (P[3].x - P[2].x));
  const y =
    3 * (s * s * (P[1].y - P[0].y) + 2 * s * t * (P[2].y - P[1].y) + t * t * (P[3].y - P[2].y));
  return Math.hypot(x, y);
}
function refS(P: Point2[], t: number): number {
  // Composite Simpson on 20000 panels: ample for 1e-9 relative on these smooth cubics.
  const n = 20000;
  const h = t / n;
  let s = speed2(P, 0) + speed2(P, t);
  for (let i = 1; i < n; i++) s += (i % 2 ? 4 : 2) * speed2(P, i * h);
  return (s * h) / 3;
}

// ------------------------------------------------------------------ 1. bezierPoint
{
  const inline = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      const t = us[i & (N - 1)];
      const s = 1 - t;
      const a = s * s * s;
      const b = 3 * s * s * t;
      const c = 3 * s * t * t;
      const d = t * t * t;
      const p = {
        x: a * S[0].x + b * S[1].x + c * S[2].x + d * S[3].x,
        y: a * S[0].y + b * S[1].y + c * S[2].y + d * S[3].y,
      };
      acc += p.x + p.y;
    }
    return acc;
  };
  const ours = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      const p = bezierPoint(S, us[i & (N - 1)]);
      acc += p.x + p.y;
    }
    return acc;
  };
  // The same call through a module-level const, as in a bundle (esbuild emits one scope with a
  // plain function declaration): V8 then folds the callee, as it folds S and us in the floor.
  // Through the ESM import binding it reloads the binding and checks it on every iteration.
  const local = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      const p = bezierPointLocal(S, us[i & (N - 1)]);
      acc += p.x + p.y;
    }
    return acc;
  };
  check(Math.abs(inline(N) - ours(N)) < 1e-6, 'bezierPoint disagrees with the inline formula');
  check(Math.abs(inline(N) - local(N)) < 1e-6, 'bezierPoint disagrees with the inline formula');
  add('bezierPoint (cubic, 2D)', 'inline Bernstein formula (floor)', measure(inline, 2_000_000));
  add(
    'bezierPoint (cubic, 2D)',
    'casteljau bezierPoint (validates each call), via the ESM import',
    measure(ours, 2_000_000),
  );
  add(
    'bezierPoint (cubic, 2D)',
    'casteljau bezierPoint (validates each call), bound to a const as in a bundle',
    measure(local, 2_000_000),
  );
}

// ------------------------------------------------------------------ 2. bezierLength
{
  const bj = new Bezier(S.map((p) => ({ ...p })));
  const ref = refS(S, 1);
  const ours = bezierLength(S, { accuracy: 1e-6 });
  const theirs = bj.length();
  check(Math.abs(ours - ref) <= 1e-6 * ref, `bezierLength error ${ours - ref}`);
  check(Math.abs(theirs - ref) <= 1e-6 * ref, `bezier-js length error ${theirs - ref}`);
  const f = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) acc += bezierLength(S, { accuracy: 1e-6 });
    return acc;
  };
  const g = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) acc += bj.length();
    return acc;
  };
  add(
    'length of one cubic',
    'bezier-js length() (GL24)',
    measure(g, 50_000),
    `err ${(theirs - ref).toExponential(1)}`,
  );
  add(
    'length of one cubic',
    'casteljau bezierLength(accuracy 1e-6)',
    measure(f, 50_000),
    `err ${(ours - ref).toExponential(1)}`,
  );
}

// ------------------------------------------------------------------ 3/4. constant-speed sampling
function threeCubic(P: Point2[]) {
  return new THREE.CubicBezierCurve(
    ...(P.map((p) => new THREE.Vector2(p.x, p.y)) as [
      THREE.Vector2,
      THREE.Vector2,
      THREE.Vector2,
      THREE.Vector2,
    ]),
  );
}
for (const [label, P] of [
  ['gentle S (467 units)', S],
  ['hairpin (745 units)', H],
] as const) {
  const curve = [...P];
  const table = arcLength(curve);
  const three = threeCubic(curve);
  three.getLength();
  const L = table.length;
  // Along-path error of each on 64 of the inputs, against the reference.
  let errOurs = 0;
  let errThree = 0;
  for (let i = 0; i < 64; i++) {
    const u = us[i];
    errOurs = Math.max(errOurs, Math.abs(refS(curve, table.tAt(u * L)) - u * L));
    errThree = Math.max(
      errThree,
      Math.abs(refS(curve, three.getUtoTmapping(u, u * three.getLength())) - u * L),
    );
  }
  check(errOurs <= 1e-7 * L, `arcLength along-path error ${errOurs}`);
  const out = { x: 0, y: 0 };
  const v = new THREE.Vector2();
  const ours = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      const p = table.pointAt(us[i & (N - 1)] * L, out);
      acc += p.x;
    }
    return acc;
  };
  const theirs = (n: number) => {
    let acc = 0;
    for (let i = 0; i < n; i++) {
      const p = three.getPointAt(us[i & (N - 1)], v);
      acc += p.x;
    }
    return acc;
  };
  const g = `pointAt, ${label}`;
  add(
    g,
    'three.js getPointAt(u, out)',
    measure(theirs, 500_000),
    `max err ${errThree.toExponential(1)} units`,
  );
  add(
    g,
    'casteljau pointAt(s, out)',
    measure(ours, 500_000),
    `max err ${errOurs.toExponential(1)} units`,
  );
  const build = `table build, ${label}`;
  add(
    build,
    'three.js updateArcLengths() (200 samples)',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) {
        three.updateArcLengths();
        acc += three.getLength();
      }
      return acc;
    }, 5_000),
  );
  add(
    build,
    `casteljau arcLength(curve) (${table.intervals} intervals)`,
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += arcLength(curve).length;
      return acc;
    }, 5_000),
  );
}

// The road: 50 points, centripetal, 49 segments.
{
  const pts: Point3[] = [];
  let x = 0;
  let z = 0;
  let hd = 0;
  let s = 7;
  const rnd = () => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
  for (let i = 0; i < 50; i++) {
    hd += (rnd() - 0.5) * 1.6;
    const step = 20 + rnd() * 80;
    x += Math.cos(hd) * step;
    z += Math.sin(hd) * step;
    pts.push({ x, y: rnd() * 5, z });
  }
  const p = catmullRom(pts, { alpha: 0.5 });
  const table = arcLength(p);
  const three = new THREE.CatmullRomCurve3(
    pts.map((q) => new THREE.Vector3(q.x, q.y, q.z)),
    false,
    'centripetal',
  );
  three.getLength();
  const L = table.length;
  const out = { x: 0, y: 0, z: 0 };
  const v = new THREE.Vector3();
  // Same geometry? three.js's centripetal curve and ours agree at the knots.
  const k = three.getPoint(10 / 49);
  check(Math.hypot(k.x - pts[10].x, k.z - pts[10].z) < 1e-9, 'road knot');
  const g = 'pointAt, 50-point road (49 segments)';
  add(
    g,
    'three.js CatmullRomCurve3 getPointAt(u, out)',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += three.getPointAt(us[i & (N - 1)], v).x;
      return acc;
    }, 200_000),
    `length short by ${((L - three.getLength()) / L).toExponential(1)} relative`,
  );
  add(
    g,
    'casteljau pointAt(s, out)',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += table.pointAt(us[i & (N - 1)] * L, out).x;
      return acc;
    }, 200_000),
  );
  const b = 'table build, 50-point road';
  add(
    b,
    'three.js updateArcLengths() (200 samples)',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) {
        three.updateArcLengths();
        acc += three.getLength();
      }
      return acc;
    }, 500),
  );
  add(
    b,
    `casteljau arcLength(path) (${table.intervals} intervals, per segment ÷ 49)`,
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += arcLength(p).length;
      return acc;
    }, 500),
  );
}

// ------------------------------------------------------------------ 5. nearest
{
  const bj = new Bezier(S.map((p) => ({ ...p })));
  const qs: Point2[] = [];
  for (let i = 0; i < 256; i++) qs.push({ x: -100 + 600 * random(), y: -200 + 400 * random() });
  let worse = 0;
  for (const q of qs) {
    const a = bezierNearest(S, q);
    const b = bj.project(q);
    // bezier-js's own `d` is not always the distance to the point it returns: measure it.
    const d = Math.hypot(b.x - q.x, b.y - q.y);
    worse = Math.max(worse, d - Math.sqrt(a.distanceSq));
    check(Math.sqrt(a.distanceSq) <= d + 1e-9, 'bezierNearest farther than bezier-js');
  }
  add(
    'nearest point, one cubic',
    'bezier-js project()',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += bj.project(qs[i & 255]).t;
      return acc;
    }, 20_000),
    `up to ${worse.toFixed(3)} units farther than exact`,
  );
  add(
    'nearest point, one cubic',
    'casteljau bezierNearest',
    measure((n) => {
      let acc = 0;
      for (let i = 0; i < n; i++) acc += bezierNearest(S, qs[i & 255]).t;
      return acc;
    }, 20_000),
    'exact',
  );
}

// ------------------------------------------------------------------ table
runAll();
console.log(`node ${process.version}`);
console.log(
  '| question | contender | ns/call (median) | ratio to the first row (median per round) | note |',
);
console.log('|---|---|---|---|---|');
for (const r of rows) {
  console.log(
    `| ${r.group} | ${r.name} | ${r.ns.toFixed(1)} | ${r.ratio.toFixed(2)} | ${r.note} |`,
  );
}
