import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { backInOut } from '../../presets/back';
import { bounceOut } from '../../presets/bounce';
import { presetCatalog } from '../../presets/catalog';
import { elasticOut } from '../../presets/elastic';
import { circIn, quadIn } from '../../presets/penner';
import { shortestPolyline, toLinear } from '../../presets/to-linear';
import type { EasingFunction } from '../../src/easing/index';
import {
  cubicBezier,
  describeEasing,
  parseEasing,
  piecewiseLinear,
  steps,
} from '../../src/easing/index';
import { maxDeviation, readLinear } from './close';

/** The stops of a parsed `linear()` (its filled-in points). */
function stopsOf(easing: EasingFunction): readonly { input: number; output: number }[] {
  const d = describeEasing(easing);
  if (d?.type !== 'linear-function') throw new Error('not a linear() easing');
  return d.points;
}

/**
 * max |p − f| for the text as `parseEasing` reads it, in both modes (default and Chromium's own
 * arithmetic): on n + 1 even inputs, ±1e−9 and ±1e−6 around every stop, 2000 seeded random
 * dyadic inputs, and each segment's extremum of |p − f| (golden-section search around the best
 * even sample inside the segment).
 */
function textError(text: string, f: EasingFunction, n: number): { error: number; at: number } {
  let worst = { error: 0, at: 0 };
  for (const p of [parseEasing(text), parseEasing(text, { compat: 'chromium' })]) {
    const points = stopsOf(p);
    const err = (x: number) => Math.abs(p(x) - f(x));
    const xs: number[] = [];
    for (const q of points) xs.push(q.input - 1e-9, q.input + 1e-9, q.input - 1e-6, q.input + 1e-6);
    // Random dyadics k/2⁴⁰. (Not arbitrary doubles: cubicBezier(0, 0.55, 0.45, 1)(4.4e−72) returns
    // 0.255 instead of 3.1e−36, an easing-engine bug reported to its owner, not a toLinear one.)
    for (const k of fc.sample(fc.integer({ min: 0, max: 2 ** 40 }), { numRuns: 2000, seed: 5 })) {
      xs.push(k / 2 ** 40);
    }
    // Per segment, the best even sample, then a golden-section refinement around it.
    const best = points.map(() => -1);
    for (let i = 0, s = 0; i <= n; i++) {
      const x = i / n;
      while (s < points.length - 2 && x >= (points[s + 1]?.input ?? 1)) s++;
      if (best[s] === -1 || err(x) > err((best[s] ?? 0) / n)) best[s] = i;
    }
    for (let s = 0; s < points.length - 1; s++) {
      const i = best[s] ?? -1;
      if (i < 0) continue;
      let a = Math.max((i - 1) / n, points[s]?.input ?? 0);
      let b = Math.min((i + 1) / n, points[s + 1]?.input ?? 1);
      for (let k = 0; k < 60; k++) {
        const m1 = b - (b - a) * 0.618;
        const m2 = a + (b - a) * 0.618;
        if (err(m1) > err(m2)) b = m2;
        else a = m1;
      }
      xs.push(a, b);
    }
    const r = maxDeviation(p, f, n, xs);
    if (!(r.error <= worst.error)) worst = r;
  }
  return worst;
}

/** The smallest n for which n + 1 evenly spaced samples on the curve are within accuracy. */
function uniformCount(f: (x: number) => number, accuracy: number): number {
  const fits = (n: number) => {
    const ys = Array.from({ length: n + 1 }, (_, i) => f(i / n));
    const poly = (x: number) => {
      const i = Math.min(n - 1, Math.floor(x * n));
      const u = x * n - i;
      return (ys[i] ?? 0) * (1 - u) + (ys[i + 1] ?? 0) * u;
    };
    return maxDeviation(poly, f, 20000).error <= accuracy;
  };
  let hi = 1;
  while (!fits(hi)) hi *= 2;
  let lo = hi / 2;
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (fits(mid)) hi = mid;
    else lo = mid;
  }
  return hi + 1;
}

const pointCount = (text: string | undefined) => stopsOf(parseEasing(text ?? '')).length;

describe('toLinear: within accuracy as parsed', () => {
  const counts: [string, number, number][] = [];
  afterAll(() => {
    // Over the catalog, a small fraction of uniform sampling's points (docs/presets.md quotes both).
    const ours = counts.reduce((s, [, g]) => s + g, 0);
    const uniform = counts.reduce((s, [, , u]) => s + u, 0);
    expect(counts.length).toBe(presetCatalog.length);
    expect(ours / uniform).toBeLessThan(0.05);
  });

  it.each(presetCatalog.map((e) => [e.name, e] as const))(
    '%s: within 0.001 at 100 001 inputs plus the extrema, ends exact, ≤ uniform sampling',
    (name, entry) => {
      const text = toLinear(entry.easing);
      expect(text, name).toBeTypeOf('string');
      if (text === undefined) return;
      const points = stopsOf(parseEasing(text));
      expect(points[0]).toEqual({ input: 0, output: 0 });
      expect(points[points.length - 1]).toEqual({ input: 1, output: 1 });
      const { error, at } = textError(text, entry.easing, 100000);
      if (!(error <= 0.001)) expect.fail(`${name}: error ${error} > 0.001 at x = ${at}`);
      // The independent reader in ./close agrees with parseEasing on the points.
      expect(readLinear(text).points.map((p) => p.output)).toEqual(points.map((p) => p.output));
      const uniform = uniformCount(entry.easing, 0.001);
      expect(points.length, `${name}: ${points.length} vs ${uniform} uniform`).toBeLessThanOrEqual(
        uniform,
      );
      counts.push([name, points.length, uniform]);
    },
  );

  it.each([0.05, 0.01, 1e-4, 1e-5])(
    'accuracy %s holds for the hardest shapes',
    (accuracy) => {
      for (const f of [elasticOut, bounceOut, circIn, cubicBezier(0.7, -0.8, 0.3, 1.8)]) {
        const text = toLinear(f, { accuracy });
        expect(text).toBeTypeOf('string');
        if (text === undefined) continue;
        const { error, at } = textError(text, f, 100000);
        if (!(error <= accuracy)) expect.fail(`error ${error} > ${accuracy} at x = ${at}`);
      }
    },
    30000,
  );

  it('random cubic-beziers at random accuracies: within accuracy, ≤ uniform sampling', () => {
    fc.assert(
      fc.property(
        // x1, x2 not both near 1 (or 0): there the curve is a cube-root step that no grid of
        // 1/(1000·2²⁴) certifies, and toLinear rightly says undefined.
        fc.tuple(
          fc.double({ min: 0, max: 0.95, noNaN: true }),
          fc.double({ min: -1, max: 2, noNaN: true }),
          fc.double({ min: 0.05, max: 1, noNaN: true }),
          fc.double({ min: -1, max: 2, noNaN: true }),
        ),
        fc.constantFrom(0.02, 0.005, 0.001),
        ([x1, y1, x2, y2], accuracy) => {
          const f = cubicBezier(x1, y1, x2, y2);
          const text = toLinear(f, { accuracy });
          if (text === undefined) return false;
          const { error } = textError(text, f, 20000);
          return error <= accuracy && pointCount(text) <= uniformCount(f, accuracy);
        },
      ),
      { seed: 20261213, numRuns: 12, endOnFailure: true },
    );
  }, 30000);
});

/** Integer outputs in the window [lo, hi]. */
const lattice = (lo: number, hi: number) =>
  Array.from({ length: Math.floor(hi) - Math.ceil(lo) + 1 }, (_, k) => Math.ceil(lo) + k);

/** Does the segment (x[i], u)–(x[j], v) meet every window i…j? Evaluated directly. */
function meets(
  x: number[],
  lo: number[],
  hi: number[],
  i: number,
  u: number,
  j: number,
  v: number,
) {
  for (let l = i; l <= j; l++) {
    const y = u + ((v - u) * ((x[l] ?? 0) - (x[i] ?? 0))) / ((x[j] ?? 0) - (x[i] ?? 0));
    if (!(y >= (lo[l] ?? 0) && y <= (hi[l] ?? 0))) return false;
  }
  return true;
}

/** Independent minimum: dynamic programme over every pair of states, O(n³·w²). */
function bruteMinimum(x: number[], lo: number[], hi: number[]): number {
  const best = x.map((_, j) => new Map(lattice(lo[j] ?? 0, hi[j] ?? 0).map((v) => [v, Infinity])));
  best[0]?.set(Math.ceil(lo[0] ?? 0), 1);
  for (let j = 1; j < x.length; j++) {
    for (const v of best[j]?.keys() ?? []) {
      for (let i = 0; i < j; i++) {
        for (const [u, c] of best[i] ?? []) {
          if (c + 1 < (best[j]?.get(v) ?? 0) && meets(x, lo, hi, i, u, j, v))
            best[j]?.set(v, c + 1);
        }
      }
    }
  }
  return Math.min(...(best[x.length - 1]?.values() ?? []));
}

/** Greedy farthest reach: from each vertex, the reachable state with the largest node. */
function greedyCount(x: number[], lo: number[], hi: number[]): number {
  let i = 0;
  let u = Math.ceil(lo[0] ?? 0);
  let count = 1;
  while (i < x.length - 1) {
    let next: [number, number] = [i + 1, Math.ceil(lo[i + 1] ?? 0)];
    for (let j = i + 1; j < x.length; j++) {
      for (const v of lattice(lo[j] ?? 0, hi[j] ?? 0)) {
        if (meets(x, lo, hi, i, u, j, v)) next = [j, v];
      }
    }
    [i, u] = next;
    count++;
  }
  return count;
}

/** Checks a solver path: starts at ⌈lo[0]⌉, ends at the last node, every segment meets its windows. */
function expectValid(x: number[], lo: number[], hi: number[], path: [number, number][]) {
  expect(path[0]).toEqual([0, Math.ceil(lo[0] ?? 0) + 0]);
  expect(path[path.length - 1]?.[0]).toBe(x.length - 1);
  for (let k = 1; k < path.length; k++) {
    const [i, u] = path[k - 1] ?? [0, 0];
    const [j, v] = path[k] ?? [0, 0];
    expect(Number.isInteger(v) && v >= (lo[j] ?? 0) && v <= (hi[j] ?? 0)).toBe(true);
    expect(meets(x, lo, hi, i, u, j, v), `segment ${k}`).toBe(true);
  }
}

describe('shortestPolyline: the fewest points on the discretization', () => {
  it('equals an independent brute-force minimum on random tubes; greedy reach can lose', () => {
    let greedyLost = 0;
    fc.assert(
      fc.property(
        fc.array(
          fc.tuple(
            fc.double({ min: 0.1, max: 1, noNaN: true }),
            fc.double({ min: -3, max: 3, noNaN: true }),
            fc.double({ min: 0.5, max: 2.5, noNaN: true }),
          ),
          { minLength: 2, maxLength: 12 },
        ),
        (nodes) => {
          const x: number[] = [];
          const lo: number[] = [];
          const hi: number[] = [];
          let at = 0;
          let mid = 0;
          for (const [gap, slope, half] of nodes) {
            x.push(at);
            lo.push(mid - half);
            hi.push(mid + half);
            at += gap;
            mid += slope;
          }
          lo[0] = hi[0] = Math.round(lo[0] ?? 0);
          const path = shortestPolyline(x, lo, hi);
          if (path === undefined) return false;
          expectValid(x, lo, hi, path);
          const minimum = bruteMinimum(x, lo, hi);
          const greedy = greedyCount(x, lo, hi);
          expect(greedy).toBeGreaterThanOrEqual(minimum);
          if (greedy > minimum) greedyLost++;
          return path.length === minimum;
        },
      ),
      { seed: 77, numRuns: 300, endOnFailure: true },
    );
    expect(greedyLost).toBeGreaterThan(0);
  });

  it.each([
    ['bounceOut', bounceOut],
    ['elasticOut', elasticOut],
    ['backInOut', backInOut],
    ['circIn', circIn],
  ] as const)(
    '%s on a coarse grid (41 nodes, lattice 0.01, tolerance 0.02): the DP minimum',
    (_, f) => {
      const x = Array.from({ length: 41 }, (_, j) => j / 40);
      const lo = x.map((v) => (f(v) - 0.02) * 100);
      const hi = x.map((v) => (f(v) + 0.02) * 100);
      const path = shortestPolyline(x, lo, hi);
      expect(path).toBeDefined();
      if (path === undefined) return;
      expectValid(x, lo, hi, path);
      expect(path.length).toBe(bruteMinimum(x, lo, hi));
    },
  );
});

describe('toLinear: text and options', () => {
  it('beats uniform sampling by far, and coarser accuracy needs fewer points', () => {
    expect(pointCount(toLinear(bounceOut))).toBeLessThan(uniformCount(bounceOut, 0.001) / 2);
    const count = (accuracy: number) => pointCount(toLinear(elasticOut, { accuracy }));
    expect(count(0.01)).toBeLessThan(count(0.001));
    expect(count(0.001)).toBeLessThan(count(0.0001));
  });

  it('straight lines collapse to their ends; percentages only where the fill-in differs', () => {
    expect(toLinear((x) => x)).toBe('linear(0, 1)');
    expect(
      toLinear(piecewiseLinear([{ output: 0 }, { output: 1, input: 0.4 }, { output: 1 }])),
    ).toBe('linear(0, 1 40%, 1)');
    // Evenly spaced vertices print no percentage: a polyline with 5 equal steps.
    const zigzag = piecewiseLinear([0, 0.6, 0.2, 0.8, 0.4, 1].map((output) => ({ output })));
    expect(toLinear(zigzag)).toBe('linear(0, 0.6, 0.2, 0.8, 0.4, 1)');
  });

  it('outputs are lattice decimals: at most ⌈log₁₀(10/accuracy)⌉ decimals', () => {
    for (const [accuracy, decimals] of [
      [0.01, 3],
      [0.001, 4],
      [0.0003, 5],
    ] as const) {
      const text = toLinear(elasticOut, { accuracy }) ?? '';
      for (const p of stopsOf(parseEasing(text))) {
        expect(Number(p.output.toFixed(decimals))).toBe(p.output);
      }
    }
  });

  it('maxPoints: undefined when more are needed, the same text when enough', () => {
    const text = toLinear(bounceOut) ?? '';
    const n = pointCount(text);
    expect(toLinear(bounceOut, { maxPoints: n })).toBe(text);
    expect(toLinear(bounceOut, { maxPoints: n - 1 })).toBeUndefined();
  });

  it('discontinuous or non-finite easings are refused with undefined', () => {
    expect(toLinear(steps(4))).toBeUndefined();
    expect(toLinear((x) => (x < 0.3 ? 0 : 1))).toBeUndefined();
    expect(toLinear((x) => (x === 0.5 ? Number.NaN : x))).toBeUndefined();
  });

  it('validates its arguments', () => {
    expect(() => toLinear(quadIn, { accuracy: 0 })).toThrow(
      'toLinear: accuracy must be a finite number greater than 0, got 0',
    );
    expect(() => toLinear(quadIn, { maxPoints: 1 })).toThrow(
      'toLinear: maxPoints must be an integer ≥ 2, got 1',
    );
    expect(() => toLinear(quadIn, { maxPoints: 2.5 })).toThrow(RangeError);
    // @ts-expect-error: not a function
    expect(() => toLinear('ease')).toThrow(TypeError);
  });
});
