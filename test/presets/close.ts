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
