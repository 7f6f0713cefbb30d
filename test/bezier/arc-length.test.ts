import { describe, expect, it } from 'vitest';
import { arcLength } from '../../src/bezier/arc-length';
import type { Point, Point2 } from '../../src/bezier/types';
import { collapsed, cusp, gentleS, hairpin, quarter, rng, turn3d } from './curves';
import { reference, toVecs } from './reference';

/** Worst |s(tAt(uL)) − uL| / L over 1001 uniform u, against the high-precision reference. */
function alongError(c: Point[]): number {
  const ref = reference(toVecs(c));
  const table = arcLength(c);
  let worst = 0;
  for (let i = 0; i <= 1000; i++) {
    const u = i / 1000;
    worst = Math.max(worst, Math.abs(ref.s(table.tAt(u * table.length)) - u * ref.L));
  }
  return worst / ref.L;
}

const singles = { gentleS, hairpin, cusp, collapsed, quarter, turn3d } as const;

function within(actual: number, expected: number, tol: number, what: string) {
  const err = Math.abs(actual - expected);
  expect(
    err,
    `${what}: actual ${actual}, expected ${expected}, |err| ${err} > tol ${tol}`,
  ).toBeLessThanOrEqual(tol);
}

describe('arcLength on single cubics (default accuracy)', () => {
  for (const [name, curve] of Object.entries(singles)) {
    const ref = reference(toVecs(curve));
    const table = arcLength<Point>(curve);

    it(`${name}: length within 1e-8 relative of the reference`, () => {
      within(table.length, ref.L, 1e-8 * ref.L, `${name} length`);
    });

    it(`${name}: along-path error |s(t(u)) − uL| ≤ 1e-7·L`, () => {
      let worst = 0;
      for (let k = 0; k <= 1000; k++) {
        const u = k / 1000;
        const t = table.tAt(u * table.length);
        worst = Math.max(worst, Math.abs(ref.s(t) - u * ref.L));
      }
      within(worst, 0, 1e-7 * ref.L, `${name} worst along-path error`);
    });

    it(`${name}: speed wobble over 600 uniform steps ≤ 0.01 %`, () => {
      const M = 600;
      let prev = ref.s(table.tAt(0));
      let worst = 0;
      for (let k = 1; k <= M; k++) {
        const s = ref.s(table.tAt((k / M) * table.length));
        worst = Math.max(worst, Math.abs((s - prev) / (ref.L / M) - 1));
        prev = s;
      }
      within(worst, 0, 1e-4, `${name} wobble`);
    });

    it(`${name}: exact end points and sAt/tAt round trip`, () => {
      const a = table.pointAt(0);
      const b = table.pointAt(table.length);
      expect(a).toEqual(curve[0]);
      expect(b).toEqual(curve[3]);
      for (let k = 0; k <= 20; k++) {
        const s = (k / 20) * table.length;
        within(table.sAt(table.tAt(s)), s, 1e-7 * table.length, `${name} sAt(tAt(${s}))`);
      }
    });
  }
});

describe('arcLength on random curves (default accuracy)', () => {
  // Seeded control points in a 200-unit box: loops, near-cusps and sharp turns included.
  const rnd = rng(4242);
  const coord = () => Math.round((rnd() * 200 - 100) * 1000) / 1000;
  const curves: Point[][] = [];
  for (let k = 0; k < 16; k++) {
    const n = k < 12 ? 4 : k < 14 ? 3 : 5;
    const c: Point[] = [];
    for (let j = 0; j < n; j++) {
      c.push(k % 2 === 0 ? { x: coord(), y: coord() } : { x: coord(), y: coord(), z: coord() });
    }
    curves.push(c);
  }

  it('along-path error ≤ 1e-8·L (the documented default) on 16 seeded curves', () => {
    for (const [k, c] of curves.entries()) {
      const ref = reference(toVecs(c));
      const table = arcLength(c);
      within(table.length, ref.L, 1e-9 * ref.L, `curve ${k} length`);
      let worst = 0;
      for (let i = 0; i <= 300; i++) {
        const u = i / 300;
        worst = Math.max(worst, Math.abs(ref.s(table.tAt(u * table.length)) - u * ref.L));
      }
      within(worst, 0, 1e-8 * ref.L, `curve ${k} (${JSON.stringify(c)}) along-path error`);
    }
  });

  it('quartics whose speed series do not reach across the segment stay within 1e-8·L', () => {
    // Found by a wider random sweep: near-zero speeds close to the segment (complex zeros of
    // |B′|²) once spoiled the rough length behind the tolerance and fooled the middle check.
    const quartics: Point2[][] = [
      [
        { x: -23.038, y: -5.128 },
        { x: 21.153, y: -73.705 },
        { x: 42.398, y: -15.85 },
        { x: 17.095, y: -88.306 },
        { x: 33.401, y: -30.559 },
      ],
      [
        { x: -35.418, y: -76.381 },
        { x: 61.374, y: -90.214 },
        { x: -32.319, y: 20.281 },
        { x: 61.65, y: -51.367 },
        { x: 71.777, y: -42.027 },
      ],
    ];
    for (const [k, q] of quartics.entries()) {
      within(alongError(q), 0, 1e-8, `quartic ${k} along-path error / L`);
    }
  });

  it('a quartic whose middle check passed with a zero of |B′|² 0.9 widths over it stays within 1e-8·L', () => {
    // A collapsed handle found by a sweep (seed 9, curve 466): the coefficient bound let a zero
    // sit near the interval's middle; its error peaked off the middle at 1.03e-8·L.
    const q: Point2[] = [
      { x: -13.992, y: 35.281 },
      { x: -29.3, y: -46.22 },
      { x: -11.247, y: -22.877 },
      { x: -90.157, y: -68.598 },
      { x: -90.157, y: -68.598 },
    ];
    within(alongError(q), 0, 1e-8, 'quartic along-path error / L');
  });

  it('2D cubics with a zero of |B′|² close to an interval stay within 1e-8·L', () => {
    // Found by a random sweep: the exact reach test (2D cubics) let the first four through at a
    // reach of 1 to 1.25 interval widths, with errors of 1.0e-8 to 6.5e-8·L; the coefficient
    // bound passed an interval of the fifth (a collapsed handle) with a zero of |B′|² 1.1 widths
    // from its end, at 1.24e-8·L.
    const cubics: Point2[][] = [
      [
        { x: 20.71, y: 80.266 },
        { x: 22.453, y: -35.081 },
        { x: -2.638, y: 70.271 },
        { x: 50.443, y: -10.15 },
      ],
      [
        { x: -66.956, y: 73.594 },
        { x: -97.68, y: 99.174 },
        { x: 12.131, y: 89.553 },
        { x: -77.419, y: 16.852 },
      ],
      [
        { x: -87.535, y: -4.912 },
        { x: 40.193, y: -69.555 },
        { x: -15.813, y: 35.284 },
        { x: 18.503, y: -13.41 },
      ],
      [
        { x: 3.042, y: -70.526 },
        { x: 68.341, y: 4.207 },
        { x: 99.738, y: 89.556 },
        { x: -31.594, y: -3.091 },
      ],
      [
        { x: 81.549, y: -12.484 },
        { x: 81.549, y: -12.484 },
        { x: -61.362, y: 89.136 },
        { x: -98.028, y: 49.072 },
      ],
    ];
    for (const [k, c] of cubics.entries()) {
      within(alongError(c), 0, 1e-8, `cubic ${k} along-path error / L`);
    }
  });

  it('2D cubics that fooled the middle check at a reach of 1.5, or the quadrature inside a Newton interval, stay within 1e-8·L', () => {
    // Found by sweeps of 6000 random 2D cubics (seeds 3–8), where the session-2 build erred by
    // 2.3e-8, 2.8e-8 and 1.4e-8·L: the first two had an interval pass about 1.5 widths from a zero
    // beyond its end, its error peaking off the middle; the fourth, 1.9e-8·L inside a zero-speed
    // interval, where one Gauss–Legendre rule over [t₀, t] had its error cross zero at the
    // interval's end (the build checks only there).
    const cubics: Point2[][] = [
      [
        { x: 25.844, y: -42.58 },
        { x: -44.532, y: -43.466 },
        { x: 6.985, y: -11.423 },
        { x: 6.985, y: -11.423 },
      ],
      [
        { x: 67.653, y: 36.72 },
        { x: -45.282, y: -57.365 },
        { x: 25.391, y: -51.217 },
        { x: 25.391, y: -51.217 },
      ],
      [
        { x: -85.413, y: 70.913 },
        { x: 29.964, y: 5.129 },
        { x: -0.271, y: 42.831 },
        { x: 63.723, y: -13.868 },
      ],
      [
        { x: 62.951, y: 14.474 },
        { x: 62.951, y: 14.474 },
        { x: 94.62, y: 81.646 },
        { x: 24.686, y: 90.71 },
      ],
    ];
    for (const [k, c] of cubics.entries()) {
      within(alongError(c), 0, 1e-8, `cubic ${k} along-path error / L`);
    }
  });

  it('seeded 2D cubics (plain, near-cusps, collapsed handles) stay within 1e-8·L', () => {
    // The families of the scratch sweeps: plain cubics start from the zero-sized grid, near-cusps
    // and collapsed handles from speed breaks (Newton intervals at the zero speeds).
    const rnd = rng(9090);
    const coord = () => Math.round((rnd() * 200 - 100) * 1000) / 1000;
    const p = (): Point2 => ({ x: coord(), y: coord() });
    for (let k = 0; k < 36; k++) {
      const c = [p(), p(), p(), p()];
      const kind = k % 3;
      if (kind === 1) {
        // Near-cusp: the inner points swapped onto the ends, off by e ∈ [1e-7, 1e-1].
        const e = 10 ** (-1 - 6 * rnd());
        c[1] = { x: c[3].x + e * coord(), y: c[3].y };
        c[2] = { x: c[0].x + e * coord(), y: c[0].y };
      } else if (kind === 2) {
        if (rnd() < 0.5) c[1] = { ...c[0] };
        else c[2] = { ...c[3] };
      }
      within(alongError(c), 0, 1e-8, `cubic ${k} (${JSON.stringify(c)}) along-path error / L`);
    }
  });

  it('near-cusps within 1e-7 of a zero of |B′|² build a bounded table within 1e-8·L', () => {
    // Nearly collapsed handles pointing nearly back (found by scratch/arc6/find6.ts, 8 of 955
    // such curves): the zero of |B′|² lies within ROOT_SLACK of the speed's minimum, where the
    // reach test failed at every depth and the halving doubled the intervals down to depth 30
    // (the build ran out of memory and took the process down).
    const cubics: Point2[][] = [
      [
        { x: -31.236, y: 8.342 },
        { x: -31.235988862891528, y: 8.342017890679925 },
        { x: -97.01, y: -45.158 },
        { x: 28.596, y: 9.227 },
      ],
      [
        { x: 29.197, y: -82.209 },
        { x: -88.344, y: 5.407 },
        { x: 54.52619493391296, y: 15.650026558691284 },
        { x: 54.526, y: 15.65 },
      ],
      [
        { x: 95.787, y: 95.099 },
        { x: -75.969, y: -12.681 },
        { x: 54.52700798787817, y: 28.398026463003184 },
        { x: 54.527, y: 28.398 },
      ],
      [
        { x: 336.16679736235255, y: 49955.36326894322 },
        { x: 334.5108768751041, y: 49958.81578793847 },
        { x: 55092.213468203394, y: -65168.23990511161 },
        { x: -82608.08521071826, y: 5911.863458301809 },
      ],
    ];
    for (const [k, c] of cubics.entries()) {
      expect(arcLength(c).intervals, `cubic ${k} intervals`).toBeLessThan(200);
      within(alongError(c), 0, 1e-8, `cubic ${k} along-path error / L`);
    }
  });

  it('a cusp is an interval boundary: tAt(sAt(t_cusp)) = t_cusp', () => {
    const table = arcLength(cusp);
    within(table.tAt(table.sAt(0.5)), 0.5, 1e-12, 'cusp parameter');
  });
});

describe('arcLength contracts', () => {
  it('pointAt/tangentAt write into out and return it', () => {
    const table = arcLength(turn3d);
    const out = { x: 0, y: 0, z: 0 };
    expect(table.pointAt(100, out)).toBe(out);
    const t = table.tangentAt(100, out);
    expect(t).toBe(out);
    within(Math.hypot(out.x, out.y, out.z), 1, 1e-14, 'unit tangent');
  });

  it('pointAt agrees with a point at the reference inverse', () => {
    const ref = reference(toVecs(gentleS));
    const table = arcLength(gentleS);
    for (const u of [0.1, 0.37, 0.5, 0.93]) {
      const p = table.pointAt(u * table.length);
      const t = ref.tAt(u * ref.L);
      // |B(t) − B(t_ref)| ≤ along-path error (a unit-speed curve moves ≤ Δs).
      const mt = 1 - t;
      const x = mt ** 3 * 0 + 3 * mt * mt * t * 100 + 3 * mt * t * t * 300 + t ** 3 * 400;
      const y = 3 * mt * mt * t * 200 + 3 * mt * t * t * -100 + t ** 3 * 100;
      within(Math.hypot(p.x - x, p.y - y), 0, 1e-7 * ref.L, `point at u=${u}`);
    }
  });

  it('clamps s on an open curve', () => {
    const table = arcLength(gentleS);
    expect(table.pointAt(-5)).toEqual(gentleS[0]);
    expect(table.pointAt(table.length + 5)).toEqual(gentleS[3]);
    expect(table.tAt(-1)).toBe(0);
    expect(table.tAt(1e9)).toBe(1);
  });

  it('wraps s on a closed path', () => {
    const a = { x: 0, y: 0 };
    const b = { x: 100, y: 0 };
    const c = { x: 100, y: 100 };
    const path = {
      segments: [
        [a, { x: 50, y: -20 }, { x: 80, y: -10 }, b],
        [b, { x: 140, y: 40 }, { x: 120, y: 80 }, c],
        [c, { x: 60, y: 120 }, { x: -20, y: 60 }, a],
      ] as const,
      closed: true,
      modes: ['free', 'free', 'free'] as const,
    };
    const table = arcLength(path);
    expect(table.segments).toBe(3);
    const L = table.length;
    for (const s of [10, 123.4, 250]) {
      const p = table.pointAt(s);
      const q = table.pointAt(s + 2 * L);
      const r = table.pointAt(s - L);
      within(Math.hypot(p.x - q.x, p.y - q.y), 0, 1e-9 * L, `wrap +2L at ${s}`);
      within(Math.hypot(p.x - r.x, p.y - r.y), 0, 1e-9 * L, `wrap −L at ${s}`);
    }
    // u = 1 wraps to the start (pitfall 10): the end point is the start point.
    expect(table.pointAt(L)).toEqual(a);
    expect(table.pointAt(0)).toEqual(a);
    // Segment joins are table boundaries: sAt at a knot is that segment's start.
    within(table.tAt(table.sAt(1)), 1, 1e-12, 'knot 1');
    within(table.tAt(table.sAt(2)), 2, 1e-12, 'knot 2');
  });

  it('a zero-length curve has length 0, its point everywhere and a defined tangent', () => {
    const p = { x: 3, y: 4 };
    const table = arcLength([p, p, p, p]);
    expect(table.length).toBe(0);
    expect(table.pointAt(0)).toEqual(p);
    expect(table.pointAt(10)).toEqual(p);
    const t = table.tangentAt(0);
    expect(Number.isNaN(t.x) || Number.isNaN(t.y)).toBe(false);
    expect(t).toEqual({ x: 1, y: 0 });
  });

  it('skips zero-length segments in a path', () => {
    const a = { x: 0, y: 0 };
    const b = { x: 10, y: 0 };
    const path = {
      segments: [
        [a, a, a, a],
        [a, { x: 3, y: 0 }, { x: 6, y: 0 }, b],
      ] as const,
      closed: false,
      modes: ['free', 'free', 'free'] as const,
    };
    const table = arcLength(path);
    within(table.length, 10, 1e-12, 'length');
    const p = table.pointAt(5);
    within(p.x, 5, 1e-9, 'x at 5');
    expect(table.tangentAt(5)).toEqual({ x: 1, y: 0 });
  });

  it('is scale-invariant: scaling by 1e10 scales the length and keeps the parameters', () => {
    const big = gentleS.map((p) => ({ x: p.x * 1e10, y: p.y * 1e10 }));
    const small = gentleS.map((p) => ({ x: p.x * 1e-10, y: p.y * 1e-10 }));
    const a = arcLength(gentleS);
    const b = arcLength(big);
    const c = arcLength(small);
    within(b.length / 1e10, a.length, 1e-12 * a.length, 'scaled length');
    within(c.length * 1e10, a.length, 1e-12 * a.length, 'shrunk length');
    for (const u of [0.2, 0.5, 0.8]) {
      within(b.tAt(u * b.length), a.tAt(u * a.length), 1e-10, `t at u=${u}`);
      within(c.tAt(u * c.length), a.tAt(u * a.length), 1e-10, `t at u=${u} (small)`);
    }
  });

  it('handles any degree (a quintic) against the reference', () => {
    const q: Point2[] = [
      { x: 0, y: 0 },
      { x: 50, y: 120 },
      { x: 120, y: -60 },
      { x: 200, y: 150 },
      { x: 260, y: -40 },
      { x: 300, y: 30 },
    ];
    const ref = reference(toVecs(q));
    const table = arcLength(q);
    within(table.length, ref.L, 1e-8 * ref.L, 'quintic length');
    let worst = 0;
    for (let k = 0; k <= 400; k++) {
      const u = k / 400;
      worst = Math.max(worst, Math.abs(ref.s(table.tAt(u * table.length)) - u * ref.L));
    }
    within(worst, 0, 1e-7 * ref.L, 'quintic along-path error');
  });

  it('meets a tighter accuracy when asked', () => {
    const ref = reference(toVecs(hairpin));
    const table = arcLength(hairpin, { accuracy: 1e-11 });
    let worst = 0;
    for (let k = 0; k <= 500; k++) {
      const u = k / 500;
      worst = Math.max(worst, Math.abs(ref.s(table.tAt(u * table.length)) - u * ref.L));
    }
    within(worst, 0, 1e-11 * ref.L, 'along-path error at 1e-11');
  });

  it('rejects bad input with the function, parameter and value in the message', () => {
    expect(() => arcLength(gentleS, { accuracy: 0 })).toThrow(
      /arcLength: options\.accuracy must be a finite number greater than 0, got 0/,
    );
    expect(() => arcLength(gentleS, { accuracy: Number.NaN })).toThrow(RangeError);
    expect(() => arcLength([])).toThrow(/arcLength: input must be an array of at least 1 point/);
    expect(() =>
      arcLength([
        { x: 0, y: 0 },
        { x: 1, y: 1, z: 1 },
      ] as never),
    ).toThrow(TypeError);
    expect(() => arcLength([{ x: 0, y: Number.POSITIVE_INFINITY }])).toThrow(/input\[0\]\.y/);
    expect(() => arcLength(42 as never)).toThrow(TypeError);
    const table = arcLength(gentleS);
    expect(() => table.pointAt(Number.NaN)).toThrow(/pointAt: s must be a finite number, got NaN/);
    expect(() => table.sAt(2)).toThrow(/sAt: t must be a number in \[0, 1\], got 2/);
  });
});
