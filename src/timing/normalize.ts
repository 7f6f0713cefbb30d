/**
 * `normalizeTiming`: validates an `EffectTiming` dictionary the way Chromium's bindings and
 * `TimingInput::Update` do, fills in the defaults and computes the derived times once.
 */
import type { BeforeFlagEasingFunction, EasingFunction } from '../easing/types';
import { rangeError, show, typeError } from '../internal/assert';
import { resolveEasing } from './easing-input';
import { calculateActiveDuration, calculateEndTime } from './model';
import type {
  EffectTiming,
  FillMode,
  NormalizedTiming,
  NormalizeTimingOptions,
  PlaybackDirection,
} from './types';

const FN = 'normalizeTiming';

const DIRECTIONS: readonly PlaybackDirection[] = [
  'normal',
  'reverse',
  'alternate',
  'alternate-reverse',
];
const FILLS: readonly FillMode[] = ['none', 'forwards', 'backwards', 'both', 'auto'];

function finiteTime(param: string, value: unknown): number {
  if (value === undefined) return 0;
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    typeError(FN, param, 'a finite number of milliseconds', value);
  }
  return value;
}

function keyword<T extends string>(
  param: string,
  value: unknown,
  allowed: readonly T[],
  fallback: T,
): T {
  if (value === undefined) return fallback;
  for (const name of allowed) if (value === name) return name;
  return typeError(FN, param, `one of ${allowed.map((a) => show(a)).join(', ')}`, value);
}

/**
 * Validates and completes a Web Animations `EffectTiming` (web-animations-1 §6.5.3, the
 * `updateTiming` procedure, as Chromium's `TimingInput` implements it). Times in ms.
 *
 * Defaults: `delay 0`, `endDelay 0`, `duration "auto"` (→ 0, a keyframe effect's intrinsic
 * iteration duration), `iterations 1`, `iterationStart 0`, `direction "normal"`,
 * `fill "auto"` (computeTiming treats it as `none`), `easing "linear"`.
 * Derived: `activeDuration = duration × iterations` (0 when either is 0) and
 * `endTime = max(delay + activeDuration + endDelay, 0)`.
 *
 * Checks, in Chromium's order (the bindings convert members alphabetically, then
 * `TimingInput::Update` runs): `delay` finite; `direction` a keyword; `endDelay` finite;
 * `fill` a keyword; `iterationStart` finite and ≥ 0; `iterations` ≥ 0 and not NaN (∞ allowed);
 * `duration` ≥ 0 and not NaN (∞ allowed) or `"auto"`; `easing` a function or a CSS
 * `<easing-function>` string. Every failure is a TypeError naming the field and the value, as
 * Chromium throws TypeError for each of them.
 *
 * `options.compat: "chromium"` builds a string easing with `parseEasing(text, { compat })`, so
 * a cubic-bezier runs Chromium's own solver (RangeError for any other `compat` value).
 */
export function normalizeTiming(
  input: EffectTiming,
  options?: NormalizeTimingOptions,
): NormalizedTiming {
  if (typeof input !== 'object' || input === null)
    typeError(FN, 'input', 'an EffectTiming object', input);
  const compat = options?.compat;
  if (compat !== undefined && compat !== 'chromium') {
    rangeError(FN, 'options.compat', '"chromium" or undefined', compat);
  }
  const delay = finiteTime('delay', input.delay);
  const direction = keyword('direction', input.direction, DIRECTIONS, 'normal');
  const endDelay = finiteTime('endDelay', input.endDelay);
  const fill = keyword('fill', input.fill, FILLS, 'auto');

  const iterationStart = input.iterationStart === undefined ? 0 : input.iterationStart;
  if (
    typeof iterationStart !== 'number' ||
    !Number.isFinite(iterationStart) ||
    iterationStart < 0
  ) {
    typeError(FN, 'iterationStart', 'a finite number ≥ 0', iterationStart);
  }
  const iterations = input.iterations === undefined ? 1 : input.iterations;
  if (typeof iterations !== 'number' || Number.isNaN(iterations) || iterations < 0) {
    typeError(FN, 'iterations', 'a number ≥ 0 (Infinity allowed)', iterations);
  }
  const rawDuration: unknown = input.duration === undefined ? 'auto' : input.duration;
  let duration: number;
  if (rawDuration === 'auto') {
    duration = 0;
  } else if (typeof rawDuration === 'number' && !Number.isNaN(rawDuration) && rawDuration >= 0) {
    duration = rawDuration;
  } else {
    return typeError(FN, 'duration', 'a number ≥ 0 (Infinity allowed) or "auto"', rawDuration);
  }
  const { easing, easingText } = resolveEasing(
    input.easing as string | EasingFunction | BeforeFlagEasingFunction | undefined,
    compat,
  );

  const activeDuration = calculateActiveDuration(duration, iterations);
  return {
    delay,
    endDelay,
    duration,
    iterations,
    iterationStart,
    direction,
    fill,
    easing,
    easingText,
    activeDuration,
    endTime: calculateEndTime(delay, activeDuration, endDelay),
  };
}
