/**
 * `computeTiming`: the whole Web Animations timing model for one local time, composed from the
 * steps in `./model`, returning what `effect.getComputedTiming()` returns.
 */
import { rangeError } from '../internal/assert';
import {
  activeAfterBoundary,
  beforeActiveBoundary,
  CHROMIUM_RULES_SECONDS,
  calculateActiveDuration,
  calculateActiveTime,
  calculateBeforeFlag,
  calculateCurrentIteration,
  calculateDirectedProgress,
  calculateEndTime,
  calculateOverallProgress,
  calculatePhase,
  calculateSimpleIterationProgress,
  calculateTransformedProgress,
  isCurrentDirectionForwards,
  SPEC_RULES,
  snapLocalTime,
} from './model';
import type { ComputedTiming, ComputeTimingOptions, NormalizedTiming } from './types';

/** A fresh `ComputedTiming` with every field present, for reuse as `computeTiming`'s `out`. */
export function createComputedTiming(): ComputedTiming {
  return {
    activeDuration: 0,
    endTime: 0,
    localTime: null,
    progress: null,
    currentIteration: null,
    phase: 'idle',
    activeTime: null,
    directedProgress: null,
    currentDirection: null,
    beforeFlag: false,
  };
}

function notInEffect(out: ComputedTiming): ComputedTiming {
  out.activeTime = null;
  out.progress = null;
  out.currentIteration = null;
  out.directedProgress = null;
  out.currentDirection = null;
  out.beforeFlag = false;
  return out;
}

/**
 * The computed timing of an effect at `localTime` (ms, or null when unresolved): active
 * duration, end time, phase, active time, current iteration, directed progress, before flag and
 * the transformed progress `easing(directedProgress, beforeFlag)` (web-animations-1 §4.6–§4.10).
 *
 * `progress` and `currentIteration` are null when the effect is not in effect (no fill on that
 * side); the phase is `idle` when `localTime` is null. `options.playbackRate` (default 1) only
 * matters through its sign: a negative rate puts a local time exactly on the before-active
 * boundary in the before phase and one exactly on the active-after boundary in the active
 * phase (the other way round when the rate is ≥ 0), and the before flag follows the phase.
 *
 * `options.compat: "chromium"` reproduces Blink's `Timing::CalculateTimings` bit for bit: the
 * arithmetic runs in seconds as Blink stores times (inputs divided by 1000, reported times
 * multiplied back), a local time within 1 µs of a phase boundary snaps onto it (the reported
 * `localTime` is the snapped one), an iteration duration of at most 1 µs counts as zero,
 * progress comparisons allow 2·DBL_EPSILON, the directed progress snaps onto its end in the
 * after phase before the easing runs, the current iteration is clamped at 0, and an infinite
 * current iteration counts as even (see docs/timing.md).
 *
 * For Chromium's easing arithmetic too, pass a timing normalized with the same `compat`.
 *
 * When `out` is given every field of it is written and it is returned: no object is allocated
 * (V8 may still box a non-integer double into a 16-byte HeapNumber; see bench/timing.md).
 * Throws RangeError when `localTime` or `options.playbackRate` is NaN or `options.compat` is
 * neither undefined nor "chromium". The timing is not re-validated: pass a `normalizeTiming`
 * result.
 */
export function computeTiming(
  timing: NormalizedTiming,
  localTime: number | null,
  options?: ComputeTimingOptions,
  out?: ComputedTiming,
): ComputedTiming {
  const result = out ?? createComputedTiming();
  let backwards = false;
  let chromium = false;
  if (options !== undefined) {
    const { playbackRate, compat } = options;
    if (playbackRate !== undefined) {
      if (Number.isNaN(playbackRate))
        rangeError('computeTiming', 'options.playbackRate', 'a number', playbackRate);
      backwards = playbackRate < 0;
    }
    if (compat === 'chromium') chromium = true;
    else if (compat !== undefined)
      rangeError('computeTiming', 'options.compat', '"chromium" or undefined', compat);
  }
  const rules = chromium ? CHROMIUM_RULES_SECONDS : SPEC_RULES;
  // Chromium keeps every time as double seconds (AnimationTimeDelta) and reports milliseconds.
  const scale = chromium ? 1000 : 1;

  let delay: number;
  let duration: number;
  let activeDuration: number;
  let endTime: number;
  if (chromium) {
    delay = timing.delay / 1000;
    duration = timing.duration / 1000;
    activeDuration = calculateActiveDuration(duration, timing.iterations);
    endTime = calculateEndTime(delay, activeDuration, timing.endDelay / 1000);
    result.activeDuration = activeDuration * 1000;
    result.endTime = endTime * 1000;
  } else {
    delay = timing.delay;
    duration = timing.duration;
    activeDuration = timing.activeDuration;
    endTime = timing.endTime;
    result.activeDuration = activeDuration;
    result.endTime = endTime;
  }

  if (localTime === null) {
    result.localTime = null;
    result.phase = 'idle';
    return notInEffect(result);
  }
  if (Number.isNaN(localTime))
    rangeError('computeTiming', 'localTime', 'a number or null', localTime);

  const beforeActive = beforeActiveBoundary(delay, endTime);
  const activeAfter = activeAfterBoundary(delay, activeDuration, endTime);
  // The spec mode never snaps (snapLocalTime is the identity at tolerance 0): skip the call.
  const time = chromium
    ? snapLocalTime(localTime / 1000, beforeActive, activeAfter, backwards, rules.timeTolerance)
    : localTime;
  result.localTime = chromium ? time * 1000 : time;

  const phase = calculatePhase(time, beforeActive, activeAfter, backwards);
  result.phase = phase;
  const activeTime = calculateActiveTime(phase, time, delay, activeDuration, timing.fill);
  if (activeTime === null) return notInEffect(result);
  result.activeTime = activeTime * scale;

  const { iterations, iterationStart } = timing;
  const overall = calculateOverallProgress(
    phase,
    activeTime,
    duration,
    iterations,
    iterationStart,
    rules,
  );
  const simple = calculateSimpleIterationProgress(
    overall,
    phase,
    activeTime,
    activeDuration,
    iterations,
    iterationStart,
    rules,
  );
  const iteration = calculateCurrentIteration(phase, iterations, overall, simple, rules);
  const forwards = isCurrentDirectionForwards(iteration, timing.direction, rules);
  const directed = calculateDirectedProgress(simple, forwards);

  result.currentIteration = iteration;
  result.directedProgress = directed;
  result.currentDirection = forwards ? 'forwards' : 'reverse';
  result.beforeFlag = calculateBeforeFlag(phase, forwards);
  result.progress = calculateTransformedProgress(phase, directed, forwards, timing.easing, rules);
  return result;
}
