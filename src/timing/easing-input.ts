/**
 * Turns the `easing` member of an `EffectTiming` into a function and its CSS text.
 * Interim: until the easing parser lands, strings other than "linear" are rejected.
 */
import type { BeforeFlagEasingFunction, CompatOptions, EasingFunction } from '../easing/types';
import { typeError } from '../internal/assert';

const identity: BeforeFlagEasingFunction = (x) => x;

export interface ResolvedEasing {
  readonly easing: BeforeFlagEasingFunction;
  readonly easingText: string | undefined;
}

export function resolveEasing(
  value: string | EasingFunction | BeforeFlagEasingFunction | undefined,
  _compat: CompatOptions['compat'],
): ResolvedEasing {
  if (value === undefined || value === 'linear') return { easing: identity, easingText: 'linear' };
  if (typeof value === 'function') return { easing: value, easingText: undefined };
  return typeError(
    'normalizeTiming',
    'easing',
    'a CSS easing function or an easing function',
    value,
  );
}
