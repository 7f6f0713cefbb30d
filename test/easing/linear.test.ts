import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  linearFromPercentStops,
  linearPercentPoints,
  piecewiseLinear,
} from '../../src/easing/linear';
import { describeEasing, registeredDerivative } from '../../src/easing/registry';
import { serializeEasing } from '../../src/easing/serialize';

const points = (f: (x: number) => number) => {
  const d = describeEasing(f);
  if (d?.type !== 'linear-function') throw new Error(`not a linear function: ${JSON.stringify(d)}`);
  return d.points.map((p) => [p.input, p.output]);
};

describe('piecewiseLinear', () => {
  it('fills in missing inputs as the spec says', () => {
    expect(points(piecewiseLinear([0, 0.25, 1]))).toEqual([
      [0, 0],
      [0.5, 0.25],
      [1, 1],
    ]);
    // First stop 0, last max(1, largest), runs spread evenly between known neighbours.
    expect(points(piecewiseLinear([0, { output: 0, input: 0.4 }, 1, 0.5, 1]))).toEqual([
      [0, 0],
      [0.4, 0],
      [0.4 + (1 - 0.4) / 3, 1],
      [0.4 + (1 - 0.4) / 3 + (1 - (0.4 + (1 - 0.4) / 3)) / 2, 0.5],
      [1, 1],
    ]);
    // A position is raised to the largest one so far; a last stop after 110% sits at 110%.
    expect(points(piecewiseLinear([0, { output: 0.1, input: -0.1 }, 1]))).toEqual([
      [0, 0],
      [0, 0.1],
      [1, 1],
    ]);
    expect(points(piecewiseLinear([0, { output: 0.9, input: 1.1 }, 1]))).toEqual([
      [0, 0],
      [1.1, 0.9],
      [1.1, 1],
    ]);
    // Two positions add a point with the same output.
    expect(points(piecewiseLinear([{ output: 0, input: 0, inputEnd: 0.5 }, 1]))).toEqual([
      [0, 0],
      [0.5, 0],
      [1, 1],
    ]);
  });

  it('interpolates, takes the later output on equal inputs and extrapolates', () => {
    // Blink's unit test points {0,0},{50,1},{60,.5},{100,1}.
    const f = piecewiseLinear([
      { output: 0, input: 0 },
      { output: 1, input: 0.5 },
      { output: 0.5, input: 0.6 },
      { output: 1, input: 1 },
    ]);
    expect(f(0.25)).toBe(0.5);
    expect(f(0.6)).toBe(0.5);
    expect(f(0.8)).toBe(0.75);
    expect(f(-0.25)).toBe(-0.5);
    expect(f(1.5)).toBe(1.625);
    // Duplicate input: 1 at 50% then 0 at 50% jumps; at 0.5 the later point wins.
    const jump = piecewiseLinear([0, { output: 1, input: 0.5 }, { output: 0, input: 0.5 }, 1]);
    expect(jump(0.5)).toBe(0);
    expect(jump(0.49)).toBeCloseTo(0.98, 15);
    // A doubled end point gives a flat tail.
    const flat = piecewiseLinear([0, { output: 1, input: 1, inputEnd: 1 }]);
    expect(flat(2)).toBe(1);
    expect(flat(-1)).toBe(-1);
  });

  it('hits every stop exactly and is exact at the ends (default mode)', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -2, max: 3, noNaN: true }), { minLength: 2, maxLength: 12 }),
        (outputs) => {
          const f = piecewiseLinear(outputs);
          const pts = points(f);
          // == 0 also accepts -0 for 0: the lerp cannot keep the sign of a zero output.
          const same = (a: number, b: number | undefined) => a === b;
          for (const [input, output] of pts) {
            const y = f(input as number);
            expect(same(y, output), `f(${input}) = ${y}, stop output ${output}`).toBe(true);
          }
          expect(same(f(0), outputs[0]), `f(0) = ${f(0)}`).toBe(true);
          expect(same(f(1), outputs.at(-1)), `f(1) = ${f(1)}`).toBe(true);
        },
      ),
      { numRuns: 500 },
    );
  });

  it('chromium mode agrees with the default mode to a few ulps', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -2, max: 3, noNaN: true }), { minLength: 2, maxLength: 12 }),
        fc.double({ min: -1, max: 2, noNaN: true }),
        (outputs, x) => {
          const a = piecewiseLinear(outputs)(x);
          const b = piecewiseLinear(outputs, { compat: 'chromium' })(x);
          const scale = Math.max(1, ...outputs.map(Math.abs)) * outputs.length * 4;
          expect(Math.abs(a - b), `x=${x} default=${a} chromium=${b}`).toBeLessThanOrEqual(
            scale * 2 ** -50,
          );
        },
      ),
      { numRuns: 1000 },
    );
  });

  it('chromium mode reproduces the percent arithmetic of gfx::LinearTimingFunction', () => {
    // 0.3 is not exact in percent: 100·0.3 = 30.000000000000004, so Chromium's segment choice
    // and interpolation differ from the progress-unit computation in the last bits.
    const c = piecewiseLinear([0, { output: 1, input: 0.3 }, 0], { compat: 'chromium' });
    const x = 0.15;
    const p = 30;
    const expected = 0 + ((x - 0 / 100) / ((p - 0) / 100)) * (1 - 0);
    // Percent inputs are input·100 (here exactly 30), what Chrome stores for the serialized text.
    expect(serializeEasing(c)).toBe('linear(0 0%, 1 30%, 0 100%)');
    expect(c(x)).toBe(expected);
    expect(c(0.65)).toBe(1 + ((0.65 - p / 100) / ((100 - p) / 100)) * (0 - 1));
  });

  it('keeps the percent inputs of parsed stops for serialization', () => {
    const bare = (output: number) => ({ output, a: undefined, b: undefined });
    const f = linearFromPercentStops([
      bare(0),
      bare(0.5),
      { output: 1, a: 33, b: undefined },
      bare(1),
    ]);
    expect(points(f).map((p) => p[0])).toEqual([0, 0.165, 0.33, 1]);
    expect(serializeEasing(f)).toBe('linear(0 0%, 0.5 16.5%, 1 33%, 1 100%)');
    // Ten bare stops: Chromium's running fill-in gives 77.77777777777779 for the eighth input.
    const ten = linearFromPercentStops([0, 1.3, 1, 0.92, 1, 0.99, 1, 1.004, 0.998, 1].map(bare));
    expect(serializeEasing(ten)).toContain('1.004 77.77777777777779%');
    // 0.9 / 100 · 100 is not 0.9 in doubles: the parsed percentage is kept and printed as is.
    const small = linearFromPercentStops([bare(0), { output: 1, a: 0.9, b: undefined }]);
    expect(linearPercentPoints(small)?.[1]?.input).toBe(0.9);
    expect(serializeEasing(small)).toBe('linear(0 0%, 1 0.9%)');
  });

  it('registers the segment slope as derivative', () => {
    const f = piecewiseLinear([0, { output: 1, input: 0.25 }, 0.5]);
    const d = registeredDerivative(f);
    expect(d?.(0.1)).toBe(4);
    expect(d?.(0.5)).toBeCloseTo(-2 / 3, 15);
    expect(d?.(2)).toBeCloseTo(-2 / 3, 15);
    const h = 1e-6;
    for (const x of [-0.3, 0.1, 0.6, 0.9, 1.4]) {
      const fd = (f(x + h) - f(x - h)) / (2 * h);
      expect(Math.abs((d?.(x) ?? Number.NaN) - fd), `x=${x} d=${d?.(x)} fd=${fd}`).toBeLessThan(
        1e-6,
      );
    }
    const flat = piecewiseLinear([
      { output: 0, input: 0.5 },
      { output: 1, input: 0.5 },
    ]);
    expect(registeredDerivative(flat)?.(0.2)).toBe(0);
  });

  it('stays finite between outputs near ±MAX_VALUE', () => {
    const big = Number.MAX_VALUE;
    const f = piecewiseLinear([-big, big]);
    expect(f(0)).toBe(-big);
    expect(f(1)).toBe(big);
    expect(f(0.5)).toBe(0);
    expect(Number.isFinite(f(0.25))).toBe(true);
  });

  it('returns NaN for NaN', () => {
    expect(piecewiseLinear([0, 1])(Number.NaN)).toBeNaN();
  });

  it('rejects fewer than two stops and bad stops', () => {
    expect(() => piecewiseLinear([0.5])).toThrow(
      new RangeError(
        'piecewiseLinear: stops must be an array of at least 2 stops, got an array of length 1',
      ),
    );
    expect(() => piecewiseLinear([])).toThrow(RangeError);
    expect(() => piecewiseLinear([0, Number.NaN])).toThrow(
      new RangeError('piecewiseLinear: stops[1] must be a finite number, got NaN'),
    );
    expect(() => piecewiseLinear([0, { output: 1, input: Number.POSITIVE_INFINITY }])).toThrow(
      RangeError,
    );
    expect(() => piecewiseLinear([0, { output: 1, inputEnd: 0.5 }])).toThrow(TypeError);
    expect(() => piecewiseLinear([0, null as unknown as number])).toThrow(TypeError);
    expect(() => piecewiseLinear('0, 1' as unknown as number[])).toThrow(TypeError);
  });
});
