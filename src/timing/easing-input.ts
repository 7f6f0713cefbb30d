/**
 * The `easing` member of an `EffectTiming`: a function used as is, or CSS text parsed with
 * `parseEasing` (step 4 of Chromium's `TimingInput::Update`).
 */
import { parseEasing } from '../easing/parse';
import { describeEasing } from '../easing/registry';
import { serializeEasing } from '../easing/serialize';
import type { BeforeFlagEasingFunction, CompatOptions, EasingFunction } from '../easing/types';
import { show } from '../internal/assert';

export interface ResolvedEasing {
  readonly easing: BeforeFlagEasingFunction;
  /** Chromium's `getTiming().easing` text, or undefined for a function casteljau did not build. */
  readonly easingText: string | undefined;
}

/**
 * Resolves `input.easing` for `normalizeTiming` (default `"linear"`). An unparseable string is
 * a TypeError naming `easing` and quoting the text, with the parser's SyntaxError as `cause`
 * (Chromium throws TypeError here too).
 */
export function resolveEasing(
  value: string | EasingFunction | BeforeFlagEasingFunction | undefined,
  compat: CompatOptions['compat'],
): ResolvedEasing {
  if (typeof value === 'function') {
    return {
      easing: value,
      easingText: describeEasing(value) === undefined ? undefined : serializeEasing(value),
    };
  }
  if (value !== undefined && typeof value !== 'string') {
    throw new TypeError(
      `normalizeTiming: easing must be a CSS easing function or an easing function, got ${show(value)}`,
    );
  }
  const text = value ?? 'linear';
  let easing: BeforeFlagEasingFunction;
  try {
    easing = parseEasing(text, { compat });
  } catch (error) {
    const reason = error instanceof Error ? `: ${error.message}` : '';
    throw new TypeError(
      `normalizeTiming: easing must be a CSS easing function or an easing function, got ${show(text)}${reason}`,
      { cause: error },
    );
  }
  return { easing, easingText: serializeEasing(easing) };
}
