import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { easingDerivative } from '../../src/easing/derivative';
import { registerEasing, registeredDerivative } from '../../src/easing/registry';
import { referenceCubicBezier } from '../support/reference-bezier';

const MAX = Number.MAX_VALUE;

describe('easingDerivative: central difference for unregistered functions', () => {
  it('matches closed forms to the documented error', () => {
    const cases: [(x: number) => number, (x: number) => number, (x: number) => number][] = [
      [Math.sin, Math.cos, (x) => Math.abs(Math.cos(x))],
      [(x) => x * x * x, (x) => 3 * x * x, () => 6],
      [Math.exp, Math.exp, Math.exp],
    ];
    for (const [f, df, d3] of cases) {
      const d = easingDerivative(f);
      for (const x of [-3, -0.5, 0, 0.25, 0.7, 1, 10, 100]) {
        // The documented bound: h²·|f‴|/6 + 2^-52·|f|/h, h = 2^-17.33·max(1, |x|).
        const h = 2 ** -17.33 * Math.max(1, Math.abs(x));
        const got = d(x);
        const want = df(x);
        const tol = 2 * ((h * h * d3(x)) / 6 + (2 ** -52 * Math.abs(f(x))) / h) + 1e-300;
        expect(
          Math.abs(got - want),
          `f'(${x}): got ${got}, want ${want}, tolerance ${tol}`,
        ).toBeLessThanOrEqual(tol);
      }
    }
  });

  it('throws a TypeError naming the function for a non-function', () => {
    const call = easingDerivative as (e: unknown) => unknown;
    expect(() => call(0.5)).toThrow(TypeError);
    expect(() => call('ease')).toThrow(/easingDerivative: easing must be a function, got "ease"/);
  });
});

describe('easingDerivative of cubicBezier (registered exact slope)', () => {
  it('builds the exact slope from the description on first use, then registers it', () => {
    const f = cubicBezier(0.3, 0.1, 0.6, 1.2);
    expect(registeredDerivative(f)).toBeUndefined();
    const d = easingDerivative(f);
    expect(registeredDerivative(f)).toBe(d);
    expect(easingDerivative(f)).toBe(d);
    const chromium = cubicBezier(0.3, 0.1, 0.6, 1.2, { compat: 'chromium' });
    expect(easingDerivative(chromium)).toBe(registeredDerivative(chromium));
  });

  it('recognises the cubic keywords by their description', () => {
    const kw = registerEasing((x: number) => x, { type: 'keyword', name: 'ease-in' });
    const d = easingDerivative(kw);
    // ease-in ends along P1→P3 (P2 = P3): slope (0 − 1)/(0.42 − 1).
    expect(d(1)).toBeCloseTo(1 / 0.58, 13);
    expect(d(0)).toBe(0);
  });

  it('is y′(x) exactly where x(t) = t (x1 = 1/3, x2 = 2/3)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (y1, y2, x) => {
          const got = easingDerivative(cubicBezier(1 / 3, y1, 2 / 3, y2))(x);
          // d/dt of 3t(1−t)²y1 + 3t²(1−t)y2 + t³.
          const want = 3 * (1 - x) ** 2 * y1 + 6 * x * (1 - x) * (y2 - y1) + 3 * x * x * (1 - y2);
          expect(
            Math.abs(got - want),
            `got ${got}, want ${want}, tolerance 1e-13`,
          ).toBeLessThanOrEqual(1e-13);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('agrees with a central difference of the exact easing on random curves', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -2, max: 3, noNaN: true }),
        fc.double({ min: 0.02, max: 0.98, noNaN: true }),
        (x1, y1, x2, y2, x) => {
          const ref = referenceCubicBezier(x1, y1, x2, y2);
          const d = easingDerivative(cubicBezier(x1, y1, x2, y2))(x);
          // A Richardson-extrapolated central difference of the correctly rounded reference.
          const h = 2 ** -12;
          const d1 = (ref(x + h) - ref(x - h)) / (2 * h);
          const d2 = (ref(x + h / 2) - ref(x - h / 2)) / h;
          const fd = (4 * d2 - d1) / 3;
          // Skip points where the curve bends so sharply that the difference itself is unreliable.
          const bend = Math.abs(d2 - d1);
          const tol = 1e-6 * Math.max(1, Math.abs(fd)) + 10 * bend;
          expect(
            Math.abs(d - fd),
            `slope ${d} vs difference ${fd}, tolerance ${tol}`,
          ).toBeLessThanOrEqual(tol);
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('takes the one-sided limit at the ends and ±MAX_VALUE for vertical tangents', () => {
    // x1 = 0, y1 ≠ 0: vertical at 0.
    expect(easingDerivative(cubicBezier(0, 1, 0, 1))(0)).toBe(MAX);
    expect(easingDerivative(cubicBezier(0, -1, 0.5, 1))(0)).toBe(-MAX);
    // P1 = P0: the tangent points at P2 (l'Hôpital), y2/x2.
    expect(easingDerivative(cubicBezier(0, 0, 0.5, 0.25))(0)).toBeCloseTo(0.5, 14);
    // P2 = P3: the tangent points at P1, (y1 − 1)/(x1 − 1).
    expect(easingDerivative(cubicBezier(0.42, 0, 1, 1))(1)).toBeCloseTo(1 / 0.58, 13);
    // The zero-slope inflection of x(t): dy/dx is vertical at x = 1/2.
    expect(easingDerivative(cubicBezier(1, 0, 0, 1))(0.5)).toBe(MAX);
    // Ordinary end slopes: y1/x1 and (y2 − 1)/(x2 − 1).
    expect(easingDerivative(cubicBezier(0.25, 0.1, 0.25, 1))(0)).toBeCloseTo(0.4, 14);
    expect(easingDerivative(cubicBezier(0.25, 0.1, 0.25, 1))(1)).toBe(0);
  });

  it('grows without bound, but finitely, next to a vertical tangent', () => {
    const d = easingDerivative(cubicBezier(1, 0, 0, 1));
    const near = d(0.5 + 1e-12);
    expect(near).toBeGreaterThan(1e3);
    expect(Number.isFinite(near)).toBe(true);
    expect(d(0.5 - 1e-9)).toBeLessThan(near);
  });

  it('uses the extension slopes outside [0, 1]', () => {
    const d = easingDerivative(cubicBezier(0.5, 1, 0.5, 1));
    expect(d(-1)).toBe(2);
    expect(d(2)).toBe(0);
    const v = easingDerivative(cubicBezier(0, 1.5, 1, 1.5));
    expect(v(-0.5)).toBe(0);
    expect(v(1.5)).toBe(0);
  });

  it('never returns NaN for finite x, and NaN for NaN', () => {
    const y = fc.oneof(
      fc.double({ noNaN: true, noDefaultInfinity: true }),
      fc.constantFrom(0, 1, 1e300, -1e300, 5e-324),
    );
    const c = fc.oneof(fc.double({ min: 0, max: 1, noNaN: true }), fc.constantFrom(0, 1, 5e-324));
    fc.assert(
      fc.property(
        c,
        y,
        c,
        y,
        fc.double({ noNaN: true, noDefaultInfinity: true }),
        (x1, y1, x2, y2, x) => {
          const d = easingDerivative(cubicBezier(x1, y1, x2, y2));
          const v = d(x);
          expect(Number.isFinite(v), `slope of (${x1}, ${y1}, ${x2}, ${y2}) at ${x}: ${v}`).toBe(
            true,
          );
          expect(d(Number.NaN)).toBeNaN();
        },
      ),
      { numRuns: 3000 },
    );
  });
});
