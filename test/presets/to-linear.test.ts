import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { bounceOut } from '../../presets/bounce';
import { presetCatalog } from '../../presets/catalog';
import { elasticOut } from '../../presets/elastic';
import { circIn, quadIn } from '../../presets/penner';
import { toLinear } from '../../presets/to-linear';
import { cubicBezier, piecewiseLinear, steps } from '../../src/easing/index';
import { maxDeviation, readLinear } from './close';

/** Inputs that probe every segment: either side of each vertex, and 2000 seeded random points. */
function probes(points: readonly { input: number }[]): number[] {
  const xs: number[] = [];
  for (const p of points) xs.push(p.input - 1e-9, p.input + 1e-9, p.input - 1e-6, p.input + 1e-6);
  // Random dyadics k/2⁴⁰. (Not arbitrary doubles: cubicBezier(0, 0.55, 0.45, 1)(4.4e−72) returns
  // 0.255 instead of 3.1e−36, an easing-engine bug reported to its owner, not a toLinear one.)
  fc.sample(fc.integer({ min: 0, max: 2 ** 40 }), { numRuns: 2000, seed: 5 }).forEach((k) => {
    xs.push(k / 2 ** 40);
  });
  return xs;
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

describe('toLinear', () => {
  const counts: [number, number][] = [];
  afterAll(() => {
    // Over the whole catalog greedy needs well under half the points of uniform sampling.
    const greedy = counts.reduce((s, [g]) => s + g, 0);
    const uniform = counts.reduce((s, [, u]) => s + u, 0);
    expect(greedy / uniform).toBeLessThan(0.5);
  });

  it.each(presetCatalog.map((e) => [e.name, e] as const))(
    '%s: within 0.001 everywhere (dense check), no more points than uniform sampling',
    (name, entry) => {
      const text = toLinear(entry.easing);
      expect(text, name).toBeTypeOf('string');
      if (text === undefined) return;
      const { points, at } = readLinear(text);
      expect(points[0]).toEqual({ input: 0, output: 0 });
      expect(points[points.length - 1]).toEqual({ input: 1, output: 1 });
      const { error, at: where } = maxDeviation(at, entry.easing, 100000, probes(points));
      if (!(error <= 0.001)) expect.fail(`${name}: error ${error} > 0.001 at x = ${where}`);
      // Uniform spacing is near-optimal for a parabola (constant curvature), so per preset only
      // ≤ is asserted; the total is compared after all.
      const uniform = uniformCount(entry.easing, 0.001);
      expect(
        points.length,
        `${name}: ${points.length} points vs ${uniform} uniform`,
      ).toBeLessThanOrEqual(uniform);
      counts.push([points.length, uniform]);
    },
  );

  it.each([0.05, 0.01, 1e-4, 1e-5])('accuracy %s holds for the hardest shapes', (accuracy) => {
    for (const f of [elasticOut, bounceOut, circIn, cubicBezier(0.7, -0.8, 0.3, 1.8)]) {
      const text = toLinear(f, { accuracy });
      expect(text).toBeTypeOf('string');
      if (text === undefined) continue;
      const { points, at } = readLinear(text);
      const { error, at: where } = maxDeviation(at, f, 200000, probes(points));
      if (!(error <= accuracy)) expect.fail(`error ${error} > ${accuracy} at x = ${where}`);
    }
  });

  it('coarser accuracy needs fewer points', () => {
    const count = (accuracy: number) =>
      readLinear(toLinear(elasticOut, { accuracy }) ?? '').points.length;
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

  it('maxPoints: undefined when more are needed, the same text when enough', () => {
    const text = toLinear(bounceOut) ?? '';
    const n = readLinear(text).points.length;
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
