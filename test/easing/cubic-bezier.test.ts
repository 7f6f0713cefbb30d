import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { describeEasing } from '../../src/easing/registry';
import { type Curve, curveOf } from '../support/curve-text';
import { exactCubicBezier, referenceCubicBezier } from '../support/reference-bezier';

// Fixed seed and no shrinking marathon: a failing property reports at once and replays the same.
fc.configureGlobal({ seed: 20261213, endOnFailure: true });

/** mulberry32: a small seeded PRNG, so every run tests the same (curve, x) pairs. */
function prng(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Uniform in (0, 1) with a full 53-bit mantissa. */
function uniform53(rnd: () => number): number {
  for (;;) {
    const v = (Math.floor(rnd() * 2 ** 26) * 2 ** 27 + Math.floor(rnd() * 2 ** 27)) / 2 ** 53;
    if (v > 0) return v;
  }
}

interface Stats {
  n: number;
  max: number;
  worst: string;
  errors: number[];
}
const newStats = (): Stats => ({ n: 0, max: 0, worst: '', errors: [] });
const summary: string[] = [];
function record(s: Stats, e: number, what: () => string): void {
  s.n++;
  if (s.errors.length < 200_000) s.errors.push(e);
  if (e > s.max) {
    s.max = e;
    s.worst = what();
  }
}
function report(label: string, s: Stats): string {
  const sorted = [...s.errors].sort((a, b) => a - b);
  const p999 = sorted[Math.floor(0.999 * (sorted.length - 1))] ?? 0;
  const line = `${label}: ${s.n} pairs, max ${s.max.toExponential(2)}, p99.9 ${p999.toExponential(2)}, worst ${s.worst}`;
  summary.push(line);
  return line;
}
afterAll(() => {
  console.info(
    `cubicBezier accuracy (abs error in y vs the correctly rounded reference)\n  ${summary.join('\n  ')}`,
  );
});

const show = (c: Curve, x: number): string => `cubic-bezier(${c.join(', ')}) at x = ${x}`;

// Curves named in the issue and the research's degenerate set (x(t) quadratic or linear, zero
// slope inflection, x1 = x2 = 0 or 1, near-degenerate, subnormal and ±1e300 control values).
const DEGENERATE: readonly Curve[] = [
  [0, 0, 1 / 3, 1],
  [2 / 3, 0, 1, 1],
  [0.2, 0.1, 0.2 + 1 / 3, 0.9],
  [1, 0, 0, 1],
  [0, 1, 0, 1],
  [0, 0, 0, 1],
  [1, 0, 1, 1],
  [0, 0.3, 0, 0.7],
  [1, 0.3, 1, 0.7],
  [0.999999, 0, 0.000001, 1],
  [0, 4, 1, -3],
  [0, 1, 1, 0],
  [0, 1.5, 1, 1.5],
  [0, -0.5, 1, -0.5],
  [0.5, -1, 0.5, 2],
  [0.1, 2, 0.9, -1],
  [1 / 3, 0, 2 / 3, 1],
  [1 / 3, 0.4, 2 / 3, 0.9],
  [0.3333333, 0, 0.6666667, 1],
  [1, 0.5, 0, 0.5],
  [5e-324, 0.5, 5e-324, 0.5],
  [5e-324, 1e300, 0, -1e300],
  [1e-300, 2, 1 - 2 ** -53, -1],
  [0, 1e300, 1, -1e300],
  [0, -1e300, 1, 1e300],
  [1, 1e300, 0, 1e300],
  [0.5, 1e-300, 0.5, -1e-300],
  [0.25, 0.1, 0.25, 1],
  [0.42, 0, 1, 1],
  [0, 0, 0.58, 1],
  [0.42, 0, 0.58, 1],
];

describe('cubicBezier: accuracy against the correctly rounded reference', () => {
  it('the reference agrees with exact BigInt bisection', () => {
    const rnd = prng(7);
    let worst = 0;
    const curves: Curve[] = [
      ...DEGENERATE.filter((c) => Math.abs(c[1]) < 10 && Math.abs(c[3]) < 10),
    ];
    for (let i = 0; i < 24; i++) curves.push([rnd(), -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()]);
    for (const c of curves) {
      const ref = referenceCubicBezier(...c);
      const exact = exactCubicBezier(...c);
      for (const x of [uniform53(rnd), uniform53(rnd), 2 ** -30, 1 - 2 ** -30, 0.5]) {
        const d = Math.abs(ref(x) - exact(x));
        worst = Math.max(worst, d);
        expect(d, `${show(c, x)}: reference ${ref(x)}, exact ${exact(x)}`).toBeLessThanOrEqual(
          2 ** -52 * Math.max(1, Math.abs(exact(x))),
        );
      }
    }
  });

  it('uniform x: max |error| ≤ 1e-14 over 10^6 (curve, x) pairs, y1, y2 in [−2, 3]', () => {
    const rnd = prng(1);
    const s = newStats();
    for (let i = 0; i < 10_000; i++) {
      const c: Curve = [rnd(), -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()];
      const f = cubicBezier(...c);
      const ref = referenceCubicBezier(...c);
      for (let k = 0; k < 100; k++) {
        const x = uniform53(rnd);
        record(s, Math.abs(f(x) - ref(x)), () => show(c, x));
      }
    }
    expect(s.max, report('uniform x', s)).toBeLessThanOrEqual(1e-14);
  });

  it('x within 2^-12 of 0 or 1: max |error| ≤ 1e-12', () => {
    const rnd = prng(2);
    const s = newStats();
    for (let i = 0; i < 10_000; i++) {
      const c: Curve = [rnd(), -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()];
      const f = cubicBezier(...c);
      const ref = referenceCubicBezier(...c);
      for (let k = 0; k < 20; k++) {
        const d = 2 ** -(12 + 40 * rnd());
        const x = k % 2 === 0 ? d : 1 - d;
        record(s, Math.abs(f(x) - ref(x)), () => show(c, x));
      }
    }
    expect(s.max, report('near ends', s)).toBeLessThanOrEqual(1e-12);
  });

  it('flat ends (x1 = 0 or x2 = 1, as ease-out and ease-in): max |error| ≤ 1e-14', () => {
    const rnd = prng(7);
    const s = newStats();
    for (let i = 0; i < 2000; i++) {
      const atStart = i % 2 === 0;
      const c: Curve = atStart
        ? [0, -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()]
        : [rnd(), -2 + 5 * rnd(), 1, -2 + 5 * rnd()];
      const f = cubicBezier(...c);
      const ref = referenceCubicBezier(...c);
      for (let k = 0; k < 100; k++) {
        // Half of the inputs in the quarter next to the flat end, where its series is used.
        const u = uniform53(rnd);
        const x = k % 2 === 0 ? u : atStart ? u / 4 : 1 - u / 4;
        record(s, Math.abs(f(x) - ref(x)), () => show(c, x));
      }
    }
    expect(s.max, report('flat ends', s)).toBeLessThanOrEqual(1e-14);
  });

  it('tiny x (1e-280 … 1e-20): relative error ≤ 1e-14, down where y is itself tiny', () => {
    const rnd = prng(6);
    const curves: Curve[] = [
      [0, 0.55, 0.45, 1],
      [0, 1, 0, 1],
      [0, 0, 0, 1],
      [0, 0, 1 / 3, 1],
      [0, 4, 1, -3],
      [1e-300, 2, 0.5, 0],
    ];
    for (let i = 0; i < 200; i++) curves.push([rnd(), -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()]);
    for (let i = 0; i < 100; i++) curves.push([0, -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()]);
    const s = newStats();
    for (const c of curves) {
      const f = cubicBezier(...c);
      const ref = referenceCubicBezier(...c);
      for (let k = 0; k < 20; k++) {
        const x = 10 ** -(20 + 260 * rnd());
        const want = ref(x);
        const e = Math.abs(f(x) - want) / Math.abs(want);
        record(s, e, () => show(c, x));
        expect(
          e,
          `${show(c, x)}: got ${f(x)}, expected ${want}, relative tolerance 1e-14`,
        ).toBeLessThanOrEqual(1e-14);
      }
    }
    report('tiny x (relative)', s);
  });

  it('degenerate curves: max |error| ≤ 1e-11 (relative to max(1, |y1|, |y2|))', () => {
    const rnd = prng(3);
    const xs: number[] = [];
    for (let i = 1; i < 1000; i++) xs.push(i / 1000);
    for (let i = 0; i < 900; i++) xs.push(uniform53(rnd));
    for (let u = 1; u <= 50; u++) xs.push(2 ** -u, 1 - 2 ** -u, 0.5 + 2 ** -u, 0.5 - 2 ** -u);
    xs.push(5e-324, 1e-300, 1e-100, 1 - 2 ** -53);
    const s = newStats();
    for (const c of DEGENERATE) {
      const f = cubicBezier(...c);
      const ref = referenceCubicBezier(...c);
      const scale = Math.max(1, Math.abs(c[1]), Math.abs(c[3]));
      for (const x of xs) {
        const e = Math.abs(f(x) - ref(x)) / scale;
        record(s, e, () => show(c, x));
        expect(
          e,
          `${show(c, x)}: got ${f(x)}, expected ${ref(x)}, tolerance 1e-11`,
        ).toBeLessThanOrEqual(1e-11);
      }
    }
    report('degenerate curves', s);
  });
});

describe('cubicBezier: laws', () => {
  const control = fc.double({ min: 0, max: 1, noNaN: true });
  const yValue = fc.oneof(
    fc.double({ min: -3, max: 4, noNaN: true }),
    fc.double({ noNaN: true, noDefaultInfinity: true }),
    fc.constantFrom(0, 1, 5e-324, -5e-324, 1e300, -1e300, Number.MAX_VALUE, -Number.MAX_VALUE),
  );
  const finiteX = fc.double({ noNaN: true, noDefaultInfinity: true });

  it('is exactly 0 at x = 0 and exactly 1 at x = 1', () => {
    fc.assert(
      fc.property(control, yValue, control, yValue, (x1, y1, x2, y2) => {
        const f = cubicBezier(x1, y1, x2, y2);
        expect(Object.is(f(0), 0)).toBe(true);
        expect(Object.is(f(-0), 0)).toBe(true);
        expect(f(1)).toBe(1);
      }),
      { numRuns: 2000 },
    );
  });

  it('is finite for every finite x (control values up to ±MAX_VALUE, subnormals)', () => {
    fc.assert(
      fc.property(control, yValue, control, yValue, finiteX, (x1, y1, x2, y2, x) => {
        const y = cubicBezier(x1, y1, x2, y2)(x);
        expect(Number.isFinite(y), `${show([x1, y1, x2, y2], x)} gave ${y}`).toBe(true);
      }),
      { numRuns: 5000 },
    );
  });

  it('returns NaN for NaN, and ±Infinity maps to the extension lines (clamped finite)', () => {
    fc.assert(
      fc.property(control, yValue, control, yValue, (x1, y1, x2, y2) => {
        const f = cubicBezier(x1, y1, x2, y2);
        expect(f(Number.NaN)).toBeNaN();
        expect(Number.isNaN(f(Number.POSITIVE_INFINITY))).toBe(false);
        expect(Number.isNaN(f(Number.NEGATIVE_INFINITY))).toBe(false);
      }),
      { numRuns: 500 },
    );
  });

  it('is non-decreasing in x when y1, y2 are in [0, 1] (the curve is monotone)', () => {
    const unit = fc.double({ min: 0, max: 1, noNaN: true });
    fc.assert(
      fc.property(unit, unit, unit, unit, unit, unit, (x1, y1, x2, y2, a, b) => {
        const f = cubicBezier(x1, y1, x2, y2);
        const lo = Math.min(a, b);
        const hi = Math.max(a, b);
        expect(f(lo), `${show([x1, y1, x2, y2], lo)} vs ${hi}`).toBeLessThanOrEqual(f(hi));
      }),
      { numRuns: 5000 },
    );
  });

  it('is non-decreasing on dense sorted grids, across x = 1/2 and the inflection window', () => {
    const rnd = prng(4);
    const curves: Curve[] = [
      [1, 0, 0, 1],
      [1, 1, 0, 0],
      [0.9, 0.1, 0.1, 0.9],
      [1, 0.5, 0, 0.5],
      [0.999999, 0, 0.000001, 1],
      [0, 0, 1, 1],
      [0.42, 0, 0.58, 1],
    ];
    for (let i = 0; i < 200; i++) curves.push([rnd(), rnd(), rnd(), rnd()]);
    const xs: number[] = [];
    for (let i = 0; i <= 4000; i++) xs.push(i / 4000);
    // Around x = 1/2 (where the solve switches to the mirrored curve) at spacing 2^-30. At
    // spacing of a few ulps no double-precision solver is monotone (only a correctly rounded
    // one would be): the result is accurate to ~1e-16, not rounded correctly.
    for (let i = -200; i <= 200; i++) xs.push(0.5 + i * 2 ** -30);
    for (let i = 0; i < 1000; i++) xs.push(uniform53(rnd));
    xs.sort((a, b) => a - b);
    for (const c of curves) {
      const f = cubicBezier(...c);
      let prev = Number.NEGATIVE_INFINITY;
      let prevX = 0;
      for (const x of xs) {
        const y = f(x);
        expect(y, `${show(c, x)} = ${y} < ${prev} at x = ${prevX}`).toBeGreaterThanOrEqual(prev);
        prev = y;
        prevX = x;
      }
    }
  });

  it('does not depend on call history (the first call inside (0, 1) builds the table)', () => {
    const rnd = prng(8);
    for (let i = 0; i < 500; i++) {
      const c: Curve = [rnd(), -2 + 5 * rnd(), rnd(), -2 + 5 * rnd()];
      const x = i % 10 === 0 ? 2 ** -(20 + 30 * rnd()) : uniform53(rnd);
      const fresh = cubicBezier(...c)(x);
      const warm = cubicBezier(...c);
      for (let k = 1; k < 64; k++) warm(k / 64);
      expect(
        Object.is(warm(x), fresh),
        `${show(c, x)}: ${warm(x)} after warm-up, ${fresh} first`,
      ).toBe(true);
    }
  });

  it('the identity curve (x1 = y1, x2 = y2) returns x exactly, outside [0, 1] too', () => {
    fc.assert(
      fc.property(control, control, finiteX, (p, q, x) => {
        expect(Object.is(cubicBezier(p, p, q, q)(x), x === 0 ? 0 : x)).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });

  it('x1 = 1/3, x2 = 2/3 (x(t) = t) agrees with the reference', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (y1, y2, x) => {
          const got = cubicBezier(1 / 3, y1, 2 / 3, y2)(x);
          const want = referenceCubicBezier(1 / 3, y1, 2 / 3, y2)(x);
          expect(
            Math.abs(got - want),
            `got ${got}, expected ${want}, tolerance 1e-15`,
          ).toBeLessThanOrEqual(1e-15);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('mirror symmetry: f(x) = 1 − g(1 − x) for g = cubic-bezier(1 − x2, 1 − y2, 1 − x1, 1 − y1)', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: 2 ** 20 }),
        fc.integer({ min: -2 * 2 ** 20, max: 3 * 2 ** 20 }),
        fc.integer({ min: 0, max: 2 ** 20 }),
        fc.integer({ min: -2 * 2 ** 20, max: 3 * 2 ** 20 }),
        fc.integer({ min: 0, max: 2 ** 30 }),
        (i1, j1, i2, j2, k) => {
          // Dyadic values, so that 1 − v is exact and g is exactly the mirrored curve.
          const [x1, y1, x2, y2] = [i1, j1, i2, j2].map((v) => v / 2 ** 20) as [
            number,
            number,
            number,
            number,
          ];
          const x = k / 2 ** 30;
          const f = cubicBezier(x1, y1, x2, y2)(x);
          const g = 1 - cubicBezier(1 - x2, 1 - y2, 1 - x1, 1 - y1)(1 - x);
          expect(Math.abs(f - g), `${f} vs ${g}, tolerance 4e-15`).toBeLessThanOrEqual(4e-15);
        },
      ),
      { numRuns: 2000 },
    );
  });
});

describe('cubicBezier: outside [0, 1] (the engines’ end-tangent lines)', () => {
  it('uses the near control point, or the far one only when the near one coincides', () => {
    // x1 > 0: slope y1/x1; x2 < 1: slope (y2 − 1)/(x2 − 1).
    expect(cubicBezier(0.5, 1, 0.5, 1)(-0.5)).toBe(-1);
    expect(cubicBezier(0.5, 1, 0.5, 1)(1.5)).toBe(1);
    expect(cubicBezier(0.25, 0.1, 0.25, 1)(-0.5)).toBeCloseTo(-0.2, 15);
    // Near point coincides with P0 / P3: the far point's line.
    expect(cubicBezier(0, 0, 0.5, 2)(-1)).toBe(-4);
    expect(cubicBezier(0.5, -1, 1, 1)(2)).toBe(1 + 4);
    // Vertical tangent (x1 = 0, y1 ≠ 0): slope 0 (WPT: (0, 1.5, 1, 1.5) stays at 1 above 1).
    expect(cubicBezier(0, 1.5, 1, 1.5)(1.25)).toBe(1);
    expect(cubicBezier(0, -0.5, 1, -0.5)(-0.25)).toBe(0);
    // Both control points on the end point: slope 1.
    expect(cubicBezier(0, 0, 0, 0)(-2)).toBe(-2);
    expect(cubicBezier(1, 1, 1, 1)(3)).toBe(3);
  });

  it('equals Chromium mode bit for bit outside [0, 1] whenever Chromium is finite', () => {
    const rnd = prng(5);
    for (let i = 0; i < 2000; i++) {
      const pick = (v: number): number => (rnd() < 0.2 ? Math.round(v) : v);
      const c: Curve = [pick(rnd()), pick(-2 + 5 * rnd()), pick(rnd()), pick(-2 + 5 * rnd())];
      const f = cubicBezier(...c);
      const g = cubicBezier(...c, { compat: 'chromium' });
      for (const x of [-1e6, -3, -0.5, -1e-9, 1 + 1e-9, 1.5, 7, 1e6]) {
        const want = g(x);
        if (Number.isFinite(want)) expect(Object.is(f(x), want), show(c, x)).toBe(true);
      }
    }
  });

  it('clamps a huge extension to ±MAX_VALUE instead of overflowing', () => {
    expect(cubicBezier(5e-324, 1, 1, 1)(-1e10)).toBe(-Number.MAX_VALUE);
    expect(cubicBezier(0.5, 1e300, 0.5, 1)(-1e300)).toBe(-Number.MAX_VALUE);
    expect(cubicBezier(0.5, 0, 0.5, -1e300)(1e300)).toBe(Number.MAX_VALUE);
    expect(cubicBezier(0.5, 0, 0.5, 1e300)(1e300)).toBe(-Number.MAX_VALUE);
  });
});

describe('cubicBezier: registration and bad input', () => {
  it('registers its CSS description', () => {
    expect(describeEasing(cubicBezier(0.1, 0.2, 0.3, 0.4))).toEqual({
      type: 'cubic-bezier',
      x1: 0.1,
      y1: 0.2,
      x2: 0.3,
      y2: 0.4,
    });
    expect(describeEasing(cubicBezier(0.1, 0.2, 0.3, 0.4, { compat: 'chromium' }))).toEqual({
      type: 'cubic-bezier',
      x1: 0.1,
      y1: 0.2,
      x2: 0.3,
      y2: 0.4,
    });
  });

  it('hands out a copy of its description: changing it changes neither the easing nor its CSS', () => {
    const easing = cubicBezier(0.4, 2, 0.6, 0.5);
    const below = easing(-0.5);
    const copy = describeEasing(easing) as { x1: number; y1: number };
    copy.x1 = 1;
    copy.y1 = -3;
    expect(easing(-0.5)).toBe(below);
    expect(below).toBe(-0.5 * (2 / 0.4));
    expect(describeEasing(easing)).toMatchObject({ x1: 0.4, y1: 2 });
  });

  it.each([
    [[-0.1, 0, 1, 1], RangeError, /cubicBezier: x1 must be a number in \[0, 1\], got -0\.1/],
    [[0, 0, 1.5, 1], RangeError, /cubicBezier: x2 must be a number in \[0, 1\], got 1\.5/],
    [[Number.NaN, 0, 1, 1], RangeError, /cubicBezier: x1 must be a finite number, got NaN/],
    [
      [0, Number.POSITIVE_INFINITY, 1, 1],
      RangeError,
      /cubicBezier: y1 must be a finite number, got Infinity/,
    ],
    [
      [0, 0, 1, Number.NEGATIVE_INFINITY],
      RangeError,
      /cubicBezier: y2 must be a finite number, got -Infinity/,
    ],
    [['0.5', 0, 1, 1], TypeError, /cubicBezier: x1 must be a finite number, got "0\.5"/],
    [[0, null, 1, 1], TypeError, /cubicBezier: y1 must be a finite number, got null/],
    [[0, 0, undefined, 1], TypeError, /cubicBezier: x2 must be a finite number, got undefined/],
  ] as const)('rejects %j', (args, type, message) => {
    const call = (): unknown => (cubicBezier as (...a: unknown[]) => unknown)(...args);
    expect(call).toThrow(type);
    expect(call).toThrow(message);
  });

  it('rejects an unknown compat mode and a non-object options value', () => {
    const call = cubicBezier as (...a: unknown[]) => unknown;
    expect(() => call(0, 0, 1, 1, { compat: 'webkit' })).toThrow(
      /cubicBezier: options\.compat must be "chromium" or undefined, got "webkit"/,
    );
    expect(() => call(0, 0, 1, 1, 'chromium')).toThrow(TypeError);
  });
});

// ------------------------------------------------------------------ WPT and engine vectors

interface WptOutput {
  easing: string;
  inner_easing?: string;
  input: number;
  intermediate?: number;
  expected: number;
  tolerance: number;
}
interface EngineVector {
  easing: string;
  input?: number;
  expected?: number;
  tolerance: number;
  function: string;
  range_min?: number;
  range_max?: number;
}
const wpt = JSON.parse(
  readFileSync(new URL('../fixtures/wpt-easing-vectors.json', import.meta.url), 'utf8'),
) as {
  output: WptOutput[];
  engine_unit_vectors: EngineVector[];
  engine_range_vectors: EngineVector[];
};

describe('cubicBezier: web-platform-tests and engine unit vectors', () => {
  it('passes every WPT output vector made only of cubic easings', () => {
    let n = 0;
    for (const v of wpt.output) {
      const outer = curveOf(v.easing);
      const inner = v.inner_easing === undefined ? undefined : curveOf(v.inner_easing);
      if (!outer || (v.inner_easing !== undefined && !inner)) continue;
      for (const options of [undefined, { compat: 'chromium' } as const]) {
        const mid = inner ? cubicBezier(...inner, options)(v.input) : v.input;
        if (v.intermediate !== undefined) {
          expect(
            Math.abs(mid - v.intermediate),
            `${v.inner_easing} at ${v.input}: ${mid}`,
          ).toBeLessThanOrEqual(v.tolerance);
        }
        const y = cubicBezier(...outer, options)(mid);
        expect(
          Math.abs(y - v.expected),
          `${v.easing} of ${mid}: got ${y}, expected ${v.expected}, tolerance ${v.tolerance}`,
        ).toBeLessThanOrEqual(v.tolerance);
      }
      n++;
    }
    expect(n).toBe(54);
  });

  it('passes the Chromium/Blink Solve and Evaluate vectors (both modes)', () => {
    const vectors = wpt.engine_unit_vectors.filter(
      (v) => v.function === 'Solve' || v.function === 'CubicBezierTimingFunction::Evaluate',
    );
    expect(vectors.length).toBe(79);
    for (const v of vectors) {
      const c = curveOf(v.easing);
      expect(c, v.easing).toBeDefined();
      if (!c || v.input === undefined || v.expected === undefined) continue;
      for (const options of [undefined, { compat: 'chromium' } as const]) {
        const y = cubicBezier(...c, options)(v.input);
        expect(
          Math.abs(y - v.expected),
          `${v.easing} at ${v.input}: got ${y}, expected ${v.expected}, tolerance ${v.tolerance}`,
        ).toBeLessThanOrEqual(Math.max(v.tolerance, 1e-15));
      }
    }
  });

  it('reaches Chromium’s range_min/range_max (the y extent over [0, 1])', () => {
    expect(wpt.engine_range_vectors.length).toBe(11);
    for (const v of wpt.engine_range_vectors) {
      const c = curveOf(v.easing);
      if (!c || v.range_min === undefined || v.range_max === undefined) continue;
      const f = cubicBezier(...c);
      let lo = 0;
      let hi = 1;
      for (let i = 0; i <= 20_000; i++) {
        const y = f(i / 20_000);
        lo = Math.min(lo, y);
        hi = Math.max(hi, y);
      }
      expect(Math.abs(lo - v.range_min), `${v.easing} min ${lo}`).toBeLessThanOrEqual(v.tolerance);
      expect(Math.abs(hi - v.range_max), `${v.easing} max ${hi}`).toBeLessThanOrEqual(v.tolerance);
    }
  });
});
