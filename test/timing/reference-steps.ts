/**
 * A test-only reference of CSS `steps()` with the before flag, written from CSS Easing 2 §2.3
 * ("the step easing function") step by step, to drive the WPT timing-model vectors without
 * depending on the implementation under test in src/easing.
 */
import type { BeforeFlagEasingFunction } from '../../src/easing/types';

type Position = 'jump-start' | 'jump-end' | 'jump-none' | 'jump-both' | 'start' | 'end';

export function referenceSteps(
  steps: number,
  position: Position = 'end',
): BeforeFlagEasingFunction {
  return (input, before = false) => {
    let step = Math.floor(input * steps);
    if (position === 'jump-start' || position === 'start' || position === 'jump-both') step += 1;
    if (before && (input * steps) % 1 === 0) step -= 1;
    if (input >= 0 && step < 0) step = 0;
    const jumps =
      position === 'jump-both' ? steps + 1 : position === 'jump-none' ? steps - 1 : steps;
    if (input <= 1 && step > jumps) step = jumps;
    return step / jumps;
  };
}

/** Parses the `steps(n, position)` texts used by the WPT timing-model vectors. */
export function referenceStepsFromText(text: string): BeforeFlagEasingFunction {
  const match = /^steps\((\d+)(?:,\s*([a-z-]+))?\)$/.exec(text);
  if (!match) throw new Error(`not a steps() text: ${text}`);
  return referenceSteps(Number(match[1]), (match[2] ?? 'end') as Position);
}
