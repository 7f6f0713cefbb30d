/**
 * The `options` argument of the factories that take a compatibility mode.
 */
import { rangeError, typeError } from '../internal/assert';
import type { CompatOptions } from './types';

/**
 * Validates `options` for the public function `fn` (an object or undefined, whose `compat` is
 * `"chromium"` or undefined) and returns the mode.
 *
 * @throws TypeError for a non-object; RangeError for another `compat`
 */
export function compatMode(fn: string, options: CompatOptions | undefined): 'chromium' | undefined {
  if (options !== undefined && (typeof options !== 'object' || options === null)) {
    typeError(fn, 'options', 'an object or undefined', options);
  }
  const compat = options?.compat;
  if (compat !== undefined && compat !== 'chromium') {
    rangeError(fn, 'options.compat', '"chromium" or undefined', compat);
  }
  return compat;
}
