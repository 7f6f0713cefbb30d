import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { easingDerivative } from '../../src/easing/derivative';
import { type Curve, curveOf } from '../support/curve-text';
import { referenceCubicBezier } from '../support/reference-bezier';

interface Sample {
  easing: string;
  inputs: (number | string)[];
  outputs: (number | string)[];
  before: boolean;
  via: string;
}
const fixture = JSON.parse(
  readFileSync(new URL('../fixtures/chromium-easing.json', import.meta.url), 'utf8'),
) as { chromium: string; samples: Sample[] };

const revive = (v: number | string): number =>
  v === 'Infinity'
    ? Number.POSITIVE_INFINITY
    : v === '-Infinity'
      ? Number.NEGATIVE_INFINITY
      : Number(v);

/**
 * Blink's CSS parser stores a <number> as a float-range value: cubic-bezier(0, 1e300, 1, -1e300)
 * reaches gfx::CubicBezier as (0, FLT_MAX, 1, −FLT_MAX). That is parsing (parseEasing's job in
 * chromium mode), not the solver, so the control values are clamped here the same way.
 */
const FLT_MAX = 3.4028234663852886e38;

const cubicSamples = fixture.samples
  .map((s) => ({ s, curve: curveOf(s.easing, FLT_MAX) }))
  .filter((e): e is { s: Sample; curve: Curve } => e.curve !== undefined);

describe(`cubicBezier against Chromium ${fixture.chromium} (test/fixtures/chromium-easing.json)`, () => {
  it('has cubic-bezier and keyword samples, inside and outside [0, 1]', () => {
    const inputs = cubicSamples.flatMap((e) => e.s.inputs.map(revive));
    expect(cubicSamples.length).toBeGreaterThan(1000);
    expect(inputs.some((x) => x < 0)).toBe(true);
    expect(inputs.some((x) => x > 1)).toBe(true);
  });

  it("compat: 'chromium' equals every recorded output bit for bit", () => {
    let n = 0;
    const mismatches: string[] = [];
    for (const { s, curve } of cubicSamples) {
      const f = cubicBezier(...curve, { compat: 'chromium' });
      s.inputs.forEach((raw, i) => {
        const x = revive(raw);
        const want = revive(s.outputs[i] as number | string);
        const got = f(x);
        n++;
        // The fixture writes −0 as 0.
        if (!(Object.is(got, want) || (got === 0 && want === 0))) {
          mismatches.push(`${s.easing} at ${x}: got ${got}, Chromium ${want}`);
        }
      });
    }
    expect(mismatches.slice(0, 10), `${mismatches.length} of ${n} differ`).toEqual([]);
    expect(n).toBeGreaterThan(50_000);
  });

  it('the default solver is within 1e-12 of the exact value on every in-range input', () => {
    let worst = 0;
    let n = 0;
    for (const { s, curve } of cubicSamples) {
      const f = cubicBezier(...curve);
      const ref = referenceCubicBezier(...curve);
      const scale = Math.max(1, Math.abs(curve[1]), Math.abs(curve[3]));
      for (const raw of s.inputs) {
        const x = revive(raw);
        if (!(x >= 0 && x <= 1)) continue;
        const e = Math.abs(f(x) - ref(x)) / scale;
        worst = Math.max(worst, e);
        n++;
        expect(
          e,
          `${s.easing} at ${x}: got ${f(x)}, exact ${ref(x)}, tolerance 1e-12`,
        ).toBeLessThanOrEqual(1e-12);
      }
    }
    expect(n).toBeGreaterThan(50_000);
  });

  it('the default solver equals Chromium outside [0, 1] (the end-tangent lines)', () => {
    let n = 0;
    for (const { s, curve } of cubicSamples) {
      const f = cubicBezier(...curve);
      s.inputs.forEach((raw, i) => {
        const x = revive(raw);
        if (x >= 0 && x <= 1) return;
        const want = revive(s.outputs[i] as number | string);
        const got = f(x);
        n++;
        if (Number.isFinite(want)) {
          expect(got === want, `${s.easing} at ${x}: got ${got}, Chromium ${want}`).toBe(true);
        } else {
          // Chromium overflows to ±Infinity; the default clamps to ±MAX_VALUE.
          expect(got, `${s.easing} at ${x}`).toBe(Math.sign(want) * Number.MAX_VALUE);
        }
      });
    }
    expect(n).toBeGreaterThan(100);
  });

  it('is far from exact in the places the research predicts (a 1e-7 tolerance in x)', () => {
    // cubic-bezier(0, 1, 0, 1) near 0: Chromium stops at |Δx| < 1e-7, i.e. ~1e-2 in y.
    const chromium = cubicBezier(0, 1, 0, 1, { compat: 'chromium' });
    const exact = referenceCubicBezier(0, 1, 0, 1);
    let worst = 0;
    for (let k = 1; k <= 40; k++)
      worst = Math.max(worst, Math.abs(chromium(2 ** -k) - exact(2 ** -k)));
    expect(worst).toBeGreaterThan(1e-4);
    expect(worst).toBeLessThan(5e-2);
  });
});

describe("compat: 'chromium' derivative (gfx::CubicBezier::Slope)", () => {
  interface EngineVector {
    easing: string;
    input: number;
    expected: number;
    tolerance: number;
    function: string;
  }
  const wpt = JSON.parse(
    readFileSync(new URL('../fixtures/wpt-easing-vectors.json', import.meta.url), 'utf8'),
  ) as { engine_unit_vectors: EngineVector[] };
  const slopes = wpt.engine_unit_vectors.filter((v) => v.function.startsWith('Slope'));

  it('passes the Chromium Slope unit vectors (x clamped to [0, 1])', () => {
    expect(slopes.length).toBe(23);
    for (const v of slopes) {
      const c = curveOf(v.easing, FLT_MAX);
      if (!c) throw new Error(v.easing);
      const d = easingDerivative(cubicBezier(...c, { compat: 'chromium' }));
      const got = d(v.input);
      expect(
        Math.abs(got - v.expected),
        `${v.easing} at ${v.input}: got ${got}, expected ${v.expected}, tolerance ${v.tolerance}`,
      ).toBeLessThanOrEqual(v.tolerance);
    }
  });

  it('the default derivative agrees with Slope inside [0, 1]', () => {
    for (const v of slopes) {
      const c = curveOf(v.easing, FLT_MAX);
      if (!c || v.input < 0 || v.input > 1) continue;
      const got = easingDerivative(cubicBezier(...c))(v.input);
      expect(
        Math.abs(got - v.expected),
        `${v.easing} at ${v.input}: got ${got}, expected ${v.expected}`,
      ).toBeLessThanOrEqual(v.tolerance);
    }
  });

  it('returns 0 where both derivatives vanish and ToFinite for a vertical tangent', () => {
    const vertical = easingDerivative(cubicBezier(0, 1, 1, 0, { compat: 'chromium' }));
    expect(vertical(0)).toBe(Number.MAX_VALUE);
    expect(easingDerivative(cubicBezier(0, 0, 1, 1, { compat: 'chromium' }))(0)).toBe(0);
    expect(
      easingDerivative(cubicBezier(0.25, 0.1, 0.25, 1, { compat: 'chromium' }))(Number.NaN),
    ).toBeNaN();
  });
});
