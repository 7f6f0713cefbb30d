/**
 * The Web Animations timing model (web-animations-1 §4.6–§4.10), one small function per step.
 *
 * Every function is unit-agnostic: pass every time in one unit (the public API uses
 * milliseconds) and the tolerances of `rules` in that same unit. `SPEC_RULES` is the exact
 * procedure of the specification; `CHROMIUM_RULES` adds Blink's tolerances
 * (`timing_calculations.cc`) with the 1 µs time tolerance expressed in milliseconds.
 * `computeTiming` composes these steps; in `chromium` mode it runs them in seconds, Chromium's
 * own unit, so that its results equal `getComputedTiming()` bit for bit.
 */
import type { BeforeFlagEasingFunction } from '../easing/types';
import type { AnimationPhase, FillMode, PlaybackDirection } from './types';

/**
 * The arithmetic rules of one run of the model.
 * - `timeTolerance`: two times this close are equal (and a local time this close to a phase
 *   boundary snaps onto it); an iteration duration at most this long counts as zero.
 * - `progressEpsilon`: two progress values this close are equal (the simple-iteration-progress
 *   zero test, the iteration count zero test, the parity of the current iteration, the
 *   after-phase snap of the directed progress).
 * - `chromium`: Blink's two non-tolerance deviations: the current iteration is clamped at 0
 *   (crbug.com/954558) and an infinite current iteration counts as even, so `alternate-reverse`
 *   plays it in reverse (the specification plays it forwards).
 */
export interface ModelRules {
  readonly timeTolerance: number;
  readonly progressEpsilon: number;
  readonly chromium: boolean;
}

/** Chromium's `TimingCalculationEpsilon()`: 2·DBL_EPSILON ≈ 4.44e-16 ("2 bits of quantization error"). */
export const CHROMIUM_PROGRESS_EPSILON = 2 * Number.EPSILON;

/** Chromium's `TimeTolerance()`, one microsecond, in seconds (Chromium's internal time unit). */
export const CHROMIUM_TIME_TOLERANCE_SECONDS = 0.000001;

/** The specification's procedure: exact comparisons, no snapping. */
export const SPEC_RULES: ModelRules = /*#__PURE__*/ Object.freeze({
  timeTolerance: 0,
  progressEpsilon: 0,
  chromium: false,
});

/** Chromium's rules with times in milliseconds (1 µs = 0.001 ms). */
export const CHROMIUM_RULES: ModelRules = /*#__PURE__*/ Object.freeze({
  timeTolerance: 0.001,
  progressEpsilon: CHROMIUM_PROGRESS_EPSILON,
  chromium: true,
});

/** Chromium's rules with times in seconds, as Blink stores them (used by `computeTiming`). */
export const CHROMIUM_RULES_SECONDS: ModelRules = /*#__PURE__*/ Object.freeze({
  timeTolerance: CHROMIUM_TIME_TOLERANCE_SECONDS,
  progressEpsilon: CHROMIUM_PROGRESS_EPSILON,
  chromium: true,
});

/** `std::max(a, b)`: b only when a < b, so `max(-0, 0)` is -0 as in Blink. */
function cmax(a: number, b: number): number {
  // biome-ignore lint/complexity/useMathMinMax: Math.max(-0, 0) is 0; Blink's std::max gives -0
  return a < b ? b : a;
}

/** `std::min(a, b)`: b only when b < a. */
function cmin(a: number, b: number): number {
  // biome-ignore lint/complexity/useMathMinMax: std::min semantics on signed zeros, as in Blink
  return b < a ? b : a;
}

/**
 * `|a − b| ≤ tolerance`, with equal infinities equal and unequal ones not
 * (Chromium's `IsWithinAnimationTimeTolerance`; with tolerance 0 it is `a === b`).
 */
export function withinTolerance(a: number, b: number, tolerance: number): boolean {
  return a === b || Math.abs(a - b) <= tolerance;
}

/**
 * Active duration (§4.6.6): `iterationDuration × iterations`, and 0 when either is 0 (so 0 × ∞
 * is 0, not NaN). Range [0, ∞].
 */
export function calculateActiveDuration(iterationDuration: number, iterations: number): number {
  return iterationDuration === 0 || iterations === 0 ? 0 : iterationDuration * iterations;
}

/** End time (§4.6.6): `max(delay + activeDuration + endDelay, 0)`. */
export function calculateEndTime(delay: number, activeDuration: number, endDelay: number): number {
  return cmax(delay + activeDuration + endDelay, 0);
}

/** Before-active boundary time (§4.6.7): `max(min(delay, endTime), 0)`. */
export function beforeActiveBoundary(delay: number, endTime: number): number {
  return cmax(cmin(delay, endTime), 0);
}

/** Active-after boundary time (§4.6.7): `max(min(delay + activeDuration, endTime), 0)`. */
export function activeAfterBoundary(
  delay: number,
  activeDuration: number,
  endTime: number,
): number {
  return cmax(cmin(delay + activeDuration, endTime), 0);
}

/**
 * Chromium's boundary snap (`CalculatePhase` in `timing_calculations.cc`): a local time within
 * `tolerance` of the before-active boundary becomes that boundary; otherwise, unless that
 * already puts the effect in the before phase, a local time within `tolerance` of the
 * active-after boundary becomes that boundary. With tolerance 0 it returns `localTime` unchanged.
 * Feed the result to `calculatePhase` and to `calculateActiveTime`.
 */
export function snapLocalTime(
  localTime: number,
  beforeActive: number,
  activeAfter: number,
  backwards: boolean,
  tolerance: number,
): number {
  if (tolerance === 0) return localTime;
  let t = withinTolerance(localTime, beforeActive, tolerance) ? beforeActive : localTime;
  if (t < beforeActive || (backwards && t === beforeActive)) return t;
  if (withinTolerance(t, activeAfter, tolerance)) t = activeAfter;
  return t;
}

/**
 * The phase of an effect at a resolved local time (§4.6.7). `backwards` is the animation
 * direction: true when the playback rate is negative.
 * - before: `localTime < beforeActive`, or backwards and `localTime == beforeActive`;
 * - after: `localTime > activeAfter`, or forwards and `localTime == activeAfter`;
 * - active otherwise. So a zero-duration effect played forwards is never active.
 */
export function calculatePhase(
  localTime: number,
  beforeActive: number,
  activeAfter: number,
  backwards: boolean,
): AnimationPhase {
  if (localTime < beforeActive || (backwards && localTime === beforeActive)) return 'before';
  if (localTime > activeAfter || (!backwards && localTime === activeAfter)) return 'after';
  return 'active';
}

/**
 * Active time (§4.8.3), or null when the effect is not in effect:
 * before: `max(localTime − delay, 0)` if fill is backwards/both; active: `localTime − delay`;
 * after: `max(min(localTime − delay, activeDuration), 0)` if fill is forwards/both.
 * `auto` fill means `none` (keyframe effects).
 */
export function calculateActiveTime(
  phase: AnimationPhase,
  localTime: number,
  delay: number,
  activeDuration: number,
  fill: FillMode,
): number | null {
  if (phase === 'active') return localTime - delay;
  if (phase === 'before') {
    return fill === 'backwards' || fill === 'both' ? cmax(localTime - delay, 0) : null;
  }
  return fill === 'forwards' || fill === 'both'
    ? cmax(0, cmin(activeDuration, localTime - delay))
    : null;
}

/**
 * Overall progress (§4.8.4): iterations completed, fractional. With a zero iteration duration
 * (at most `rules.timeTolerance` in Chromium) it is 0 in the before phase and `iterations`
 * otherwise; else `activeTime / iterationDuration` (`iterations` for ∞/∞, the local time +∞
 * at the end of an infinite active duration); then plus `iterationStart`.
 */
export function calculateOverallProgress(
  phase: AnimationPhase,
  activeTime: number,
  iterationDuration: number,
  iterations: number,
  iterationStart: number,
  rules: ModelRules = SPEC_RULES,
): number {
  let progress = 0;
  if (withinTolerance(iterationDuration, 0, rules.timeTolerance)) {
    if (phase !== 'before') progress = iterations;
  } else if (
    activeTime === Number.POSITIVE_INFINITY &&
    iterationDuration === Number.POSITIVE_INFINITY
  ) {
    // ∞/∞: the local time +∞ reached the end of an infinite active duration, so every
    // iteration has elapsed (Blink CHECK-fails here; the limit is the natural answer).
    progress = iterations;
  } else {
    progress = activeTime / iterationDuration;
  }
  return progress + iterationStart;
}

/**
 * Simple iteration progress (§4.8.5): `overallProgress % 1` (`iterationStart % 1` when the
 * overall progress is infinite), except that it is 1 instead of 0 when the effect is active or
 * after, the active time equals the active duration and iterations ≠ 0 (an interval that ends
 * exactly on an iteration end shows that iteration's end, not the next one's start).
 */
export function calculateSimpleIterationProgress(
  overallProgress: number,
  phase: AnimationPhase,
  activeTime: number,
  activeDuration: number,
  iterations: number,
  iterationStart: number,
  rules: ModelRules = SPEC_RULES,
): number {
  const progress =
    overallProgress === Number.POSITIVE_INFINITY || overallProgress === Number.NEGATIVE_INFINITY
      ? iterationStart % 1
      : overallProgress % 1;
  const epsilon = rules.progressEpsilon;
  if (
    Math.abs(progress) <= epsilon &&
    phase !== 'before' &&
    withinTolerance(activeTime, activeDuration, rules.timeTolerance) &&
    !(Math.abs(iterations) <= epsilon)
  ) {
    return 1;
  }
  return progress;
}

/**
 * Current iteration (§4.8.6): ∞ in the after phase of an infinitely repeating effect;
 * `floor(overallProgress) − 1` when the simple iteration progress is 1 (Chromium clamps this at
 * 0, crbug.com/954558); `floor(overallProgress)` otherwise.
 */
export function calculateCurrentIteration(
  phase: AnimationPhase,
  iterations: number,
  overallProgress: number,
  simpleIterationProgress: number,
  rules: ModelRules = SPEC_RULES,
): number {
  if (phase === 'after' && iterations === Number.POSITIVE_INFINITY) return Number.POSITIVE_INFINITY;
  if (simpleIterationProgress === 1) {
    const previous = Math.floor(overallProgress) - 1;
    return rules.chromium ? Math.max(0, previous) : previous;
  }
  return Math.floor(overallProgress);
}

/**
 * Whether the current direction is forwards (§4.9.1): `normal` → yes, `reverse` → no;
 * `alternate` → the current iteration is even; `alternate-reverse` → it is odd. The
 * specification plays an infinite current iteration forwards in both alternate directions;
 * Chromium counts ∞ as even, so `alternate-reverse` plays it in reverse (`rules.chromium`).
 */
export function isCurrentDirectionForwards(
  currentIteration: number,
  direction: PlaybackDirection,
  rules: ModelRules = SPEC_RULES,
): boolean {
  if (direction === 'normal') return true;
  if (direction === 'reverse') return false;
  if (currentIteration === Number.POSITIVE_INFINITY) {
    return direction === 'alternate' || !rules.chromium;
  }
  const even = Math.abs(currentIteration % 2) <= rules.progressEpsilon;
  return direction === 'alternate' ? even : !even;
}

/** Directed progress (§4.9.1): the simple iteration progress, or 1 minus it in reverse. */
export function calculateDirectedProgress(
  simpleIterationProgress: number,
  forwards: boolean,
): number {
  return forwards ? simpleIterationProgress : 1 - simpleIterationProgress;
}

/**
 * The before flag (§4.10): set in the before phase while the current direction is forwards,
 * and in the after phase while it is reverse. It selects the left limit of a step easing.
 */
export function calculateBeforeFlag(phase: AnimationPhase, forwards: boolean): boolean {
  return forwards ? phase === 'before' : phase === 'after';
}

/**
 * Transformed progress (§4.10): `easing(directedProgress, beforeFlag)`. In the after phase a
 * directed progress within `rules.progressEpsilon` of its end (1 forwards, 0 in reverse) is
 * first snapped onto it, as Chromium does so that step easings show their end value
 * (crbug.com/949373); under `SPEC_RULES` this changes nothing.
 */
export function calculateTransformedProgress(
  phase: AnimationPhase,
  directedProgress: number,
  forwards: boolean,
  easing: BeforeFlagEasingFunction,
  rules: ModelRules = SPEC_RULES,
): number {
  let x = directedProgress;
  if (phase === 'after' && rules.progressEpsilon > 0) {
    const end = forwards ? 1 : 0;
    if (Math.abs(x - end) <= rules.progressEpsilon) x = end;
  }
  return easing(x, calculateBeforeFlag(phase, forwards));
}
