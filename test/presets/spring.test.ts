import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Spring } from '../../presets/spring';
import { spring } from '../../presets/spring';
import { registeredDerivative } from '../../src/easing/registry';
import { expectClose, grid } from './close';

/**
 * The reference: m·d″ + c·d′ + k·d = 0 with d(0) = 1, d′(0) = −v₀, integrated by classical RK4
 * with a fixed small step, recording d at every step. Independent of the closed forms.
 */
function integrate(w0: number, zeta: number, v0: number, until: number, steps: number) {
  const h = until / steps;
  const f = (d: number, v: number): [number, number] => [v, -2 * zeta * w0 * v - w0 * w0 * d];
  const ds = new Float64Array(steps + 1);
  let d = 1;
  let v = -v0;
  ds[0] = d;
  for (let i = 1; i <= steps; i++) {
    const [a1, b1] = f(d, v);
    const [a2, b2] = f(d + (h / 2) * a1, v + (h / 2) * b1);
    const [a3, b3] = f(d + (h / 2) * a2, v + (h / 2) * b2);
    const [a4, b4] = f(d + h * a3, v + h * b3);
    d += (h / 6) * (a1 + 2 * a2 + 2 * a3 + a4);
    v += (h / 6) * (b1 + 2 * b2 + 2 * b3 + b4);
    ds[i] = d;
  }
  return { h, ds };
}

const cases: [string, Spring, number][] = [
  ['default (k 100, c 10: ζ = 0.5)', spring(), 0],
  ['k 170, c 26 (react-spring default)', spring({ stiffness: 170, damping: 26 }), 0],
  ['very bouncy ζ = 0.1', spring({ stiffness: 400, damping: 4 }), 0],
  ['m 3, k 200, c 20, v₀ 5', spring({ mass: 3, stiffness: 200, damping: 20, velocity: 5 }), 5],
  ['critically damped (bounce 0)', spring({ duration: 500, bounce: 0 }), 0],
  ['critical, thrown back (v₀ −8)', spring({ duration: 400, bounce: 0, velocity: -8 }), -8],
  ['over-damped (bounce −0.5, ζ = 2)', spring({ duration: 300, bounce: -0.5 }), 0],
  ['over-damped, flung past (v₀ 40)', spring({ stiffness: 100, damping: 30, velocity: 40 }), 40],
  ['nearly critical ζ = 1 + 1e-9', spring({ stiffness: 1, damping: 2 * (1 + 1e-9) }), 0],
  ['nearly critical ζ = 1 − 1e-9', spring({ stiffness: 1, damping: 2 * (1 - 1e-9) }), 0],
  ['perceptual bounce 0.3, v₀ 2', spring({ duration: 600, bounce: 0.3, velocity: 2 }), 2],
  ['restDelta 1e-5', spring({ stiffness: 300, damping: 15, restDelta: 1e-5 }), 0],
];

describe('spring', () => {
  it.each(cases)('%s matches an RK4 integration within 1e-9', (_, s, v0) => {
    const T = s.duration / 1000;
    const steps = 1 << 16;
    const { ds } = integrate(s.naturalFrequency, s.dampingRatio, v0, T, steps);
    const end = 1 - (ds[steps] ?? Number.NaN);
    for (let i = 0; i <= steps; i += 64) {
      const x = i / steps;
      const expected = (1 - (ds[i] ?? Number.NaN)) / end;
      expectClose(s.easing(x), expected, 1e-9, `x=${x}`);
    }
  });

  it.each(cases)('%s: settles at its duration (stays within restDelta after)', (_, s, v0) => {
    const T = s.duration / 1000;
    const delta = s === cases[11]?.[1] ? 1e-5 : 0.001;
    const steps = 1 << 16;
    // Integrate to 4T: |d| ≤ delta from T on, and |d(T)| = delta.
    const { ds } = integrate(s.naturalFrequency, s.dampingRatio, v0, 4 * T, 4 * steps);
    expectClose(Math.abs(ds[steps] ?? Number.NaN), delta, 1e-9, 'the displacement at T');
    for (let i = steps; i <= 4 * steps; i++) {
      const d = Math.abs(ds[i] ?? Number.NaN);
      if (!(d <= delta * (1 + 1e-7)))
        expect.fail(`|d| = ${d} > ${delta} at t = ${(i / steps) * T} s > T = ${T} s`);
    }
    // And before T it is outside: just before T, |d| > delta.
    const before = integrate(s.naturalFrequency, s.dampingRatio, v0, T * (1 - 1e-4), steps);
    expect(Math.abs(before.ds[steps] ?? 0)).toBeGreaterThan(delta);
  });

  it.each(cases)('%s: exact ends and the exact derivative', (_, s) => {
    expect(s.easing(0)).toBe(0);
    expect(s.easing(1)).toBe(1);
    const df = registeredDerivative(s.easing);
    expect(df).toBeTypeOf('function');
    if (!df) return;
    for (const x of grid(50)) {
      const h = 1e-6;
      const fd = (s.easing(x + h) - s.easing(x - h)) / (2 * h);
      expectClose(df(x), fd, 1e-6 * Math.max(1, Math.abs(fd)), `y'(${x})`);
    }
  });

  it('random springs (ζ from 0.1 to 4, any v₀) match RK4 within 1e-9 and settle at their duration', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.5, max: 5, noNaN: true }),
        fc.double({ min: 10, max: 1000, noNaN: true }),
        fc.double({ min: 0.1, max: 4, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
        (mass, stiffness, zeta, velocity) => {
          const damping = 2 * zeta * Math.sqrt(stiffness * mass);
          const s = spring({ mass, stiffness, damping, velocity });
          const steps = 1 << 16;
          const T = s.duration / 1000;
          const { ds } = integrate(s.naturalFrequency, s.dampingRatio, velocity, T, steps);
          const end = 1 - (ds[steps] ?? Number.NaN);
          for (let i = 0; i <= steps; i += 1024) {
            const expected = (1 - (ds[i] ?? Number.NaN)) / end;
            expectClose(s.easing(i / steps), expected, 1e-9, `x=${i / steps}`);
          }
          expectClose(Math.abs(ds[steps] ?? Number.NaN), 0.001, 1e-9, '|d(T)|');
        },
      ),
      { numRuns: 25, seed: 7 },
    );
  });

  it('regimes, ratios and the perceptual mapping (Apple: k = (2π/duration)², ζ = 1 − bounce)', () => {
    expect(spring().regime).toBe('under-damped');
    expect(spring().dampingRatio).toBe(0.5);
    expect(spring().naturalFrequency).toBe(10);
    const p = spring({ duration: 500, bounce: 0.25 });
    expectClose(p.naturalFrequency, (2 * Math.PI) / 0.5, 1e-12, 'ω₀');
    expect(p.dampingRatio).toBe(0.75);
    expect(spring({ duration: 500 }).regime).toBe('critically-damped');
    const over = spring({ duration: 500, bounce: -0.5 });
    expect(over.regime).toBe('over-damped');
    expect(over.dampingRatio).toBe(2);
    // The same spring given by its physics: k = (2π/0.5)², c = 4π·0.75/0.5.
    const same = spring({ stiffness: (4 * Math.PI) ** 2, damping: 6 * Math.PI });
    expectClose(same.duration, p.duration, 1e-6, 'duration');
    // Critical damping: d(t) = e^(−ω₀t)(1 + ω₀t) = 0.001 at ω₀t = 9.233413476
    // (check: e^(−9.233413476)·10.233413476 = 1.0000000004e−3).
    const c = spring({ duration: 1000 }); // ω₀ = 2π
    expectClose((c.duration / 1000) * 2 * Math.PI, 9.233413476, 1e-6, 'ω₀T');
  });

  it('validates, never clamps', () => {
    expect(() => spring({ stiffness: 0 })).toThrow(
      'spring: stiffness must be a finite number greater than 0, got 0',
    );
    expect(() => spring({ damping: 0 })).toThrow(RangeError);
    expect(() => spring({ mass: -1 })).toThrow(RangeError);
    expect(() => spring({ duration: 0 })).toThrow(RangeError);
    expect(() => spring({ duration: 300, bounce: 1 })).toThrow(
      'spring: bounce must be in (-1, 1), got 1',
    );
    expect(() => spring({ duration: 300, bounce: -1 })).toThrow(RangeError);
    expect(() => spring({ velocity: Number.NaN })).toThrow(RangeError);
    expect(() => spring({ restDelta: 1 })).toThrow('spring: restDelta must be in (0, 1), got 1');
    // Mixing the two forms type-checks (a union), so it is refused at run time.
    expect(() => spring({ duration: 300, stiffness: 100 })).toThrow(TypeError);
  });
});
