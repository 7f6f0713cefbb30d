/**
 * Boundary validation shared by every public factory.
 *
 * Every message has one shape, `fn: param must be <expectation>, got <value>`, so a user can
 * tell at a glance which call, which argument and which value was wrong. Hot closures never
 * call these: validate once in the factory, trust inside.
 */

/** Formats an offending value for an error message: strings quoted, numbers as JS prints them. */
export function show(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value);
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : String(value);
  if (typeof value === 'bigint') return `${value}n`;
  if (value === null || value === undefined) return String(value);
  if (typeof value === 'function') return 'a function';
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  return `a value of type ${typeof value}`;
}

function message(fn: string, param: string, expectation: string, value: unknown): string {
  return `${fn}: ${param} must be ${expectation}, got ${show(value)}`;
}

/** Throws a RangeError: the value has the right type but is outside the domain. */
export function rangeError(fn: string, param: string, expectation: string, value: unknown): never {
  throw new RangeError(message(fn, param, expectation, value));
}

/** Throws a TypeError: the value is not of the expected type. */
export function typeError(fn: string, param: string, expectation: string, value: unknown): never {
  throw new TypeError(message(fn, param, expectation, value));
}

/** Asserts a finite number: TypeError for a non-number, RangeError for NaN or ±Infinity. */
export function assertFinite(fn: string, param: string, value: unknown): asserts value is number {
  if (typeof value !== 'number') typeError(fn, param, 'a finite number', value);
  if (!Number.isFinite(value)) rangeError(fn, param, 'a finite number', value);
}

/** Asserts a finite number in the closed interval [min, max]. */
export function assertInRange(
  fn: string,
  param: string,
  value: unknown,
  min: number,
  max: number,
): asserts value is number {
  assertFinite(fn, param, value);
  if (value < min || value > max) rangeError(fn, param, `a number in [${min}, ${max}]`, value);
}

/** Asserts a finite number greater than zero. */
export function assertPositive(fn: string, param: string, value: unknown): asserts value is number {
  assertFinite(fn, param, value);
  if (!(value > 0)) rangeError(fn, param, 'a finite number greater than 0', value);
}
