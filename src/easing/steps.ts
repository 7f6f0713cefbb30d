/**
 * CSS `steps()`: a staircase with a chosen number of equal steps (CSS Easing 1 §2.3).
 */
import { rangeError, show, typeError } from '../internal/assert';
import { registerEasing } from './registry';
import type { BeforeFlagEasingFunction, CompatOptions, StepPosition } from './types';

const FN = 'steps';
/** The six `<step-position>` keywords. */
export const STEP_POSITIONS: readonly StepPosition[] = [
  'jump-start',
  'jump-end',
  'jump-none',
  'jump-both',
  'start',
  'end',
];
/** Chromium stores the count as a C++ `int`; `jump-both` then guards `count + 1` against it. */
const INT_MAX = 2147483647;

/** The derivative of any step easing: 0 everywhere off the jumps (and taken as 0 on them). */
const zero = (): number => 0;

/**
 * A step easing: `count` equal steps whose jumps sit where `position` says.
 *
 * With n = count, offset 1 for `jump-start`/`start`/`jump-both` (else 0), and
 * jumps = n (`jump-start`, `jump-end`, `start`, `end`), n − 1 (`jump-none`), n + 1 (`jump-both`):
 *
 *     current = floor(n·x + offset)
 *     if before and n·x is an integer: current −= 1
 *     if x ≥ 0 and current < 0: current = 0
 *     if x ≤ 1 and current > jumps: current = jumps
 *     y = current / jumps
 *
 * This is the spec's "step easing function output" and Chromium's `StepsTimingFunction`
 * arithmetic operation for operation (n·x is one rounded product, and it is tested for
 * integrality exactly, `n·x − floor(n·x) = 0`), so the default mode already agrees with Chromium
 * bit for bit at the step boundaries and outside [0, 1]: inputs outside [0, 1] are not clamped
 * (`steps(1, 'start')(2) = 3`), only the clamps of the two `if` lines apply.
 * `options.compat = 'chromium'` differs in one corner only: for `jump-both` with
 * count = 2^31 − 1 Chromium keeps jumps = count (its `int` overflow guard); the default mode
 * uses count + 1, which is exact for every safe integer.
 *
 * The returned function takes the Web Animations *before flag* as its second argument (true
 * while the animation has not reached its interval: the before phase going forwards, the after
 * phase going backwards). Its registered derivative is 0.
 *
 * @param count number of steps: a positive safe integer, at least 2 for `jump-none`
 * @param position where the jumps are; default `'end'` (= `'jump-end'`)
 * @throws RangeError for a count that is not a positive safe integer, a `jump-none` count of 1,
 *   or an unknown position; TypeError for a non-number count or a non-string position
 * @see https://drafts.csswg.org/css-easing-1/#step-easing-functions
 */
export function steps(
  count: number,
  position: StepPosition = 'end',
  options?: CompatOptions,
): BeforeFlagEasingFunction {
  if (typeof count !== 'number') typeError(FN, 'count', 'a positive integer', count);
  if (!Number.isSafeInteger(count) || count < 1) {
    rangeError(FN, 'count', 'a positive integer', count);
  }
  if (typeof position !== 'string') typeError(FN, 'position', 'a <step-position>', position);
  if (!STEP_POSITIONS.includes(position)) {
    rangeError(FN, 'position', `one of ${STEP_POSITIONS.map((p) => show(p)).join(', ')}`, position);
  }
  if (position === 'jump-none' && count < 2) {
    rangeError(FN, 'count', 'at least 2 for "jump-none"', count);
  }
  const compat = options?.compat;
  if (compat !== undefined && compat !== 'chromium') {
    rangeError(FN, 'options.compat', '"chromium" or undefined', compat);
  }

  const n = count;
  const offset =
    position === 'jump-start' || position === 'start' || position === 'jump-both' ? 1 : 0;
  const jumps =
    position === 'jump-none'
      ? n - 1
      : position === 'jump-both'
        ? compat === 'chromium' && n >= INT_MAX
          ? n
          : n + 1
        : n;

  const easing = (x: number, before?: boolean): number => {
    const nx = n * x;
    let current = Math.floor(nx + offset);
    if (before === true && nx - Math.floor(nx) === 0) current -= 1;
    if (x >= 0 && current < 0) current = 0;
    if (x <= 1 && current > jumps) current = jumps;
    return current / jumps;
  };
  return registerEasing(easing, { type: 'steps', count: n, position }, zero);
}
