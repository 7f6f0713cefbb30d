/** Assertion helpers for the presets tests: messages print actual, expected and tolerance. */
import { expect } from 'vitest';

export function expectClose(actual: number, expected: number, tolerance: number, what: string) {
  const error = Math.abs(actual - expected);
  if (!(error <= tolerance)) {
    expect.fail(
      `${what}: got ${actual}, expected ${expected} ± ${tolerance} (error ${error.toExponential(3)})`,
    );
  }
}

/** n + 1 evenly spaced inputs from 0 to 1 inclusive. */
export const grid = (n: number): number[] => Array.from({ length: n + 1 }, (_, i) => i / n);

/**
 * An independent reading of a CSS `linear()` text as our exporter writes it (one output and at
 * most one percentage per stop), with the spec's fill-in: first input 0, last 1, runs without an
 * input spread evenly between their neighbours. Returns the points and an evaluator on [0, 1].
 */
export function readLinear(text: string): {
  points: { input: number; output: number }[];
  at: (x: number) => number;
} {
  const m = /^linear\((.*)\)$/.exec(text);
  if (!m?.[1]) throw new Error(`not a linear() text: ${text}`);
  const stops = m[1].split(',').map((part) => {
    const [out, pct, extra] = part.trim().split(/\s+/);
    if (extra !== undefined || out === undefined) throw new Error(`unexpected stop ${part}`);
    return {
      output: Number(out),
      input: pct === undefined ? undefined : Number(pct.replace('%', '')) / 100,
    };
  });
  const inputs: (number | undefined)[] = stops.map((s) => s.input);
  if (inputs[0] === undefined) inputs[0] = 0;
  if (inputs[inputs.length - 1] === undefined) inputs[inputs.length - 1] = 1;
  for (let i = 1; i < inputs.length; i++) {
    if (inputs[i] !== undefined) continue;
    let j = i;
    while (inputs[j] === undefined) j++;
    const a = inputs[i - 1] ?? 0;
    const b = inputs[j] ?? 1;
    for (let k = i; k < j; k++) inputs[k] = a + ((b - a) * (k - i + 1)) / (j - i + 1);
  }
  const points = stops.map((s, i) => ({ input: inputs[i] ?? Number.NaN, output: s.output }));
  const at = (x: number): number => {
    let lo = 0;
    let hi = points.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if ((points[mid]?.input ?? 0) <= x) lo = mid;
      else hi = mid;
    }
    const p = points[lo];
    const q = points[hi];
    if (!p || !q) return Number.NaN;
    const u = (x - p.input) / (q.input - p.input);
    return p.output * (1 - u) + q.output * u;
  };
  return { points, at };
}

/** max |a(x) − b(x)| over n + 1 even samples plus `extra` inputs. */
export function maxDeviation(
  a: (x: number) => number,
  b: (x: number) => number,
  n: number,
  extra: readonly number[] = [],
): { error: number; at: number } {
  let error = 0;
  let at = 0;
  const check = (x: number) => {
    const e = Math.abs(a(x) - b(x));
    if (!(e <= error)) {
      error = e;
      at = x;
    }
  };
  for (let i = 0; i <= n; i++) check(i / n);
  for (const x of extra) if (x >= 0 && x <= 1) check(x);
  return { error, at };
}
