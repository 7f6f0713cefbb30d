/**
 * Parsing CSS easing text into easing functions, accepting exactly what Chromium accepts as a
 * Web Animations `easing` (`element.animate(…, { easing })`, `effect.updateTiming`).
 */
import { typeError } from '../internal/assert';
import { compatMode } from './compat';
import { type Cursor, close, isType, mathValue, NUMBER, PERCENT, peek } from './css-math';
import { asciiLower, tokenize } from './css-tokens';
import { cubicBezier } from './cubic-bezier';
import { isKeyword, keywordEasing } from './keywords';
import { linearFromPercentStops, type RawStop } from './linear';
import { STEP_POSITIONS, steps } from './steps';
import type { BeforeFlagEasingFunction, CompatOptions, StepPosition } from './types';

const FN = 'parseEasing';
const INT_MAX = 2147483647;
/** Long inputs are quoted up to this many UTF-16 units in error messages. */
const QUOTE_LIMIT = 200;

function cursor(text: string): Cursor {
  const c: Cursor = {
    tokens: tokenize(text),
    i: 0,
    depth: 0,
    fail(reason: string, at = peek(c).start): never {
      const quoted =
        text.length > QUOTE_LIMIT
          ? `${JSON.stringify(text.slice(0, QUOTE_LIMIT))}… (${text.length} characters)`
          : JSON.stringify(text);
      throw new SyntaxError(`${FN}: ${reason} at position ${at} in ${quoted}`);
    },
  };
  return c;
}

/**
 * A `<number>` (a number token or a math function of number type), or with `percent` a
 * `<percentage>` (as its number, 50 for 50%); undefined without consuming anything.
 * `linear()` and `cubic-bezier()` resolve their values at parse time in Chromium, so a value that
 * depends on the font size is rejected there.
 */
function tryValue(c: Cursor, where: string, percent = false): number | undefined {
  const t = peek(c);
  if ((t.type === 'number' && !percent) || (t.type === 'percentage' && percent)) {
    c.i++;
    return t.value;
  }
  const save = c.i;
  const r = mathValue(c);
  if (r === undefined || !isType(r, percent ? PERCENT : NUMBER)) {
    c.i = save;
    return undefined;
  }
  if (r.font)
    c.fail(
      `${where} cannot use font-relative units (Chromium resolves them at parse time)`,
      t.start,
    );
  return r.value;
}

/** Consumes a `,`; true if there was one. */
function comma(c: Cursor): boolean {
  const found = peek(c).type === ',';
  if (found) c.i++;
  return found;
}

function parseCubicBezier(c: Cursor, options: CompatOptions | undefined): BeforeFlagEasingFunction {
  const v: number[] = [];
  for (let k = 0; k < 4; k++) {
    if (k > 0 && !comma(c)) c.fail('expected "," in cubic-bezier()');
    const at = peek(c).start;
    const x = tryValue(c, 'cubic-bezier()');
    if (x === undefined) c.fail('expected a number in cubic-bezier()', at);
    if (k % 2 === 0 && !(x >= 0 && x <= 1)) {
      c.fail(`cubic-bezier() x${k / 2 + 1} must be in [0, 1], got ${x}`, at);
    }
    v.push(x);
  }
  close(c, 'cubic-bezier()');
  return cubicBezier(v[0] as number, v[1] as number, v[2] as number, v[3] as number, options);
}

function parseSteps(c: Cursor, options: CompatOptions | undefined): BeforeFlagEasingFunction {
  const t = peek(c);
  let count: number;
  let rounded = false;
  let resolved = true;
  if (t.type === 'number' && t.integer && t.value >= 1) {
    c.i++;
    count = Math.min(t.value, INT_MAX);
  } else {
    const r = mathValue(c);
    if (r === undefined) return c.fail('steps() needs a positive integer', t.start);
    if (!isType(r, NUMBER)) c.fail('steps() needs a number', t.start);
    count = Math.round(r.value);
    rounded = true;
    resolved = !r.font;
  }
  let position: StepPosition = 'end';
  if (comma(c)) {
    const p = peek(c);
    const name = p.type === 'ident' ? asciiLower(p.value) : '';
    if (!STEP_POSITIONS.includes(name as StepPosition)) {
      c.fail('expected a <step-position>', p.start);
    }
    position = name as StepPosition;
    c.i++;
  }
  close(c, 'steps()');
  // Chromium checks n ≥ 2 for jump-none on the value it can compute at parse time; a value that
  // depends on the font size passes and is clamped at computed-value time, like every calc().
  if (position === 'jump-none' && resolved && count < 2) {
    c.fail('steps() with jump-none needs at least 2 steps', t.start);
  }
  if (rounded) count = Math.max(position === 'jump-none' ? 2 : 1, Math.min(count, INT_MAX));
  return steps(count, position, options);
}

function parseLinearStop(c: Cursor): RawStop {
  let output: number | undefined;
  let a: number | undefined;
  let b: number | undefined;
  for (;;) {
    const t = peek(c);
    if (t.type === ',' || t.type === ')' || t.type === 'eof') break;
    // Chromium's ConsumeLinearStop order: a number, else one or two percentages. A second
    // number is consumed and dropped before the percentage test, as Chromium does.
    const v = tryValue(c, 'linear()');
    if (output === undefined && v !== undefined) {
      output = v;
      continue;
    }
    const p = tryValue(c, 'linear()', true);
    if (a === undefined && p !== undefined) {
      a = p;
      b = tryValue(c, 'linear()', true);
      continue;
    }
    c.fail('unexpected value in a linear() stop', t.start);
  }
  if (output === undefined) c.fail('a linear() stop needs a number');
  return { output, a, b };
}

function parseLinear(
  c: Cursor,
  options: CompatOptions | undefined,
  at: number,
): BeforeFlagEasingFunction {
  const stops: RawStop[] = [];
  do stops.push(parseLinearStop(c));
  while (comma(c));
  close(c, 'linear()');
  if (stops.length < 2) c.fail('linear() needs at least 2 stops (Chromium 156)', at);
  return linearFromPercentStops(stops, options);
}

function parse(text: string, options: CompatOptions | undefined): BeforeFlagEasingFunction {
  const c: Cursor = cursor(text);
  const t = peek(c);
  c.i++;
  let easing: BeforeFlagEasingFunction;
  if (t.type === 'ident') {
    const name = asciiLower(t.value);
    if (!isKeyword(name)) c.fail(`unknown easing "${t.value}"`, t.start);
    easing = keywordEasing(name, options);
  } else if (t.type === 'function') {
    const name = asciiLower(t.value);
    if (name === 'cubic-bezier') easing = parseCubicBezier(c, options);
    else if (name === 'steps') easing = parseSteps(c, options);
    else if (name === 'linear') easing = parseLinear(c, options, t.start);
    else return c.fail(`unknown easing function "${t.value}()"`, t.start);
  } else {
    return c.fail(t.type === 'eof' ? 'empty easing' : 'expected an easing', t.start);
  }
  const end = peek(c);
  if (end.type !== 'eof') c.fail('unexpected text after the easing', end.start);
  return easing;
}

/**
 * Parses a CSS `<easing-function>` as a Web Animations `easing`: one of the keywords `linear`,
 * `ease`, `ease-in`, `ease-out`, `ease-in-out`, `step-start`, `step-end`, or
 * `cubic-bezier(x1, y1, x2, y2)`, `steps(n[, position])`, `linear(stops)`.
 *
 * Accepts what Chromium 156 accepts, which the tests check against Chromium itself: ASCII
 * case-insensitive names, whitespace and comments anywhere between tokens, CSS escapes
 * (`Ease\2d in-out`), numbers as CSS writes them (`.5`, `+1`, `1e-1`; numeric literals beyond
 * ±3.4028234663852886e38 are clamped there, as Blink does), math functions in place of any
 * number or percentage (`calc()` with `+ - * /` and parentheses, `min max clamp round mod rem
 * abs sign sin cos tan asin acos atan atan2 pow sqrt hypot log exp progress`, `e pi infinity
 * NaN`, typed units such as `calc(1s / 1ms)`), and an input that ends inside open parentheses
 * (the end of input closes them). Computed-value rules as in Chromium: a math function's NaN
 * becomes 0 and ±Infinity ±Number.MAX_VALUE; `steps(calc(x))` rounds x to the nearest integer
 * and clamps it to [1, 2^31 − 1] (at least 2 with jump-none, `steps(calc(5 / 2))` = steps(3));
 * cubic-bezier x values must be in [0, 1] even from calc() (Chromium rejects
 * `cubic-bezier(calc(1.5), …)`, where WPT expects a clamp); `linear()` needs two stops.
 *
 * The result is described for `serializeEasing` and has its derivative registered. Equal texts
 * give the same function (per mode; the last 64 texts are kept), so that an animation library
 * that parses one string per animation shares one easing and its solver state. With
 * `options.compat = 'chromium'` the cubic-bezier and linear() functions use Chromium's own
 * arithmetic (bit-identical outputs); steps() and the keywords `linear`, `step-*` are identical
 * in both modes.
 *
 * @throws SyntaxError quoting the text and the position (a UTF-16 offset) of the fault;
 *   TypeError for a non-string text or bad options
 * @see https://drafts.csswg.org/css-easing-2/#typedef-easing-function
 */
export function parseEasing(text: string, options?: CompatOptions): BeforeFlagEasingFunction {
  if (typeof text !== 'string') typeError(FN, 'text', 'a string', text);
  compatMode(FN, options);
  return parseShared(text, options);
}

/** How many texts each mode's cache of parsed easings keeps before it starts over. */
const SHARED_LIMIT = 64;
/** Parsed easings by text: default mode, chromium mode. */
const shared = [
  /* @__PURE__ */ new Map<string, BeforeFlagEasingFunction>(),
  /* @__PURE__ */ new Map<string, BeforeFlagEasingFunction>(),
];

/**
 * `parse`, sharing one easing between equal texts in one mode. An easing is immutable, so this
 * is invisible except by identity, and it shares the cubic-bezier table built on the first
 * call too: a tween runtime parses the same few strings for every animation. The cache is
 * cleared when it holds SHARED_LIMIT texts; a text that fails to parse is not kept.
 */
function parseShared(text: string, options: CompatOptions | undefined): BeforeFlagEasingFunction {
  const cache = shared[options?.compat === 'chromium' ? 1 : 0] as Map<
    string,
    BeforeFlagEasingFunction
  >;
  let easing = cache.get(text);
  if (easing === undefined) {
    easing = parse(text, options);
    if (cache.size >= SHARED_LIMIT) cache.clear();
    cache.set(text, easing);
  }
  return easing;
}

/**
 * `parseEasing` for untrusted text: the easing, or `undefined` where `parseEasing` would throw
 * a SyntaxError (or the text is not a string).
 */
export function tryParseEasing(
  text: string,
  options?: CompatOptions,
): BeforeFlagEasingFunction | undefined {
  if (typeof text !== 'string') return undefined;
  compatMode(FN, options);
  try {
    return parseShared(text, options);
  } catch (error) {
    if (error instanceof SyntaxError) return undefined;
    throw error;
  }
}
