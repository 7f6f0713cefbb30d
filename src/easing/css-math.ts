/**
 * CSS math functions (CSS Values 4 §10) over the tokens of `css-tokens.ts`, as Blink evaluates
 * them for an easing: `calc()` (and `-webkit-calc()`) with `+ - * /` and nested parentheses,
 * `min() max() clamp() round() mod() rem() sin() cos() tan() asin() acos() atan() atan2() pow()
 * sqrt() hypot() log() exp() abs() sign() progress()`, the constants `e pi infinity -infinity NaN`,
 * and typed arithmetic on numbers, percentages, lengths, angles, times, frequencies and
 * resolutions (`calc(1s / 1ms)` is the number 1000, `sign(1em - 15px)` is 1).
 *
 * Lengths resolve with Blink's defaults for an element-less easing: 1em = 1rem = 16px (the
 * `medium` font size) and the absolute units by their CSS ratios. Units that depend on font
 * metrics or the viewport (`ex`, `ch`, `lh`, `vw`, `cqw`, …) are rejected: the value Chrome uses
 * depends on the page. The result of a whole math function goes through Blink's final fix-up:
 * NaN becomes 0 and ±Infinity become ±Number.MAX_VALUE.
 */
import { asciiLower, type Token } from './css-tokens';

/** Exponents of the base types: length, angle, time, frequency, resolution, percentage. */
export type CssType = readonly number[];

/** A typed intermediate value; `font` is true when it depends on the font size (em, rem). */
export interface Typed {
  readonly value: number;
  readonly type: CssType;
  readonly font: boolean;
}

const BASE_TYPES = ['length', 'angle', 'time', 'frequency', 'resolution', 'percentage'];
/** The type with exponent 1 on base type k (the number type for k = −1). */
const baseType = (k: number): CssType => BASE_TYPES.map((_, j) => (j === k ? 1 : 0));
export const NUMBER = /*#__PURE__*/ baseType(-1);
export const PERCENT = /*#__PURE__*/ baseType(5);
const ANGLE = /*#__PURE__*/ baseType(1);
const MAX_DEPTH = 100;

/** CSS pixels per centimetre; mm, Q and dpcm derive from it the way Blink's constants do. */
const PX_PER_CM = 96 / 2.54;
/** Degrees per radian and radians per degree, as the factors Blink's conversions multiply by. */
const DEG_PER_RAD = 180 / Math.PI;
const INF = Number.POSITIVE_INFINITY;
const RAD_PER_DEG = Math.PI / 180;

/**
 * Factor to the canonical unit (px, deg, s, Hz, dppx) and base type of each supported unit, from
 * one table per base type (own keys only, so `constructor` is no unit).
 */
const UNITS = /*#__PURE__*/ new Map<string, readonly [number, number]>(
  /*#__PURE__*/ [
    {
      px: 1,
      cm: PX_PER_CM,
      mm: PX_PER_CM / 10,
      q: PX_PER_CM / 40,
      in: 96,
      pt: 96 / 72,
      pc: 16,
      em: 16,
      rem: 16,
    },
    { deg: 1, grad: 0.9, rad: DEG_PER_RAD, turn: 360 },
    { s: 1, ms: 0.001 },
    { hz: 1, khz: 1000 },
    { dppx: 1, x: 1, dpi: 1 / 96, dpcm: 1 / PX_PER_CM },
  ].flatMap((units, base) => Object.entries(units).map(([unit, f]) => [unit, [f, base]] as const)),
);
/** The math constants (CSS Values 4 §10.7.1), matched ASCII case-insensitively. */
const CONSTANTS = /*#__PURE__*/ new Map<string, number>([
  ['e', Math.E],
  ['pi', Math.PI],
  ['infinity', INF],
  ['-infinity', -INF],
  ['nan', Number.NaN],
]);

/** Reads tokens for the parser: position, failure with the offending offset. */
export interface Cursor {
  readonly tokens: readonly Token[];
  i: number;
  depth: number;
  fail(reason: string, at?: number): never;
}

export function peek(c: Cursor): Token {
  return c.tokens[Math.min(c.i, c.tokens.length - 1)] as Token;
}

/** Consumes the `)` closing a block; the end of the input closes every open block. */
export function close(c: Cursor, what: string): void {
  const t = peek(c);
  if (t.type === ')') c.i++;
  else if (t.type !== 'eof') c.fail(`expected "," or ")" in ${what}`, t.start);
}

const sameType = (a: CssType, b: CssType): boolean => `${a}` === `${b}`;

/** `a number`, `a length`, `a length^2·time^-1`, … for error messages. */
function describeType(t: CssType): string {
  const parts = t.flatMap((e, k) =>
    e === 0 ? [] : [e === 1 ? BASE_TYPES[k] : `${BASE_TYPES[k]}^${e}`],
  );
  return `a ${parts.join('·') || 'number'}`;
}

/**
 * The percent hint of CSS typed arithmetic: when a type mixes percentages and lengths, Blink
 * resolves it with the percentage counted as a length of the same raw value
 * (`calc(53% / 1px)` is the number 53, `calc(50% * 1px / 1px)` stays 50%).
 */
const percentAsLength = (t: CssType): CssType => [
  (t[0] as number) + (t[5] as number),
  ...t.slice(1, 5),
  0,
];

/** Whether a result has `type`, directly or once the percent hint applies. */
export const isType = (t: Typed, type: CssType): boolean =>
  sameType(t.type, type) || sameType(percentAsLength(t.type), type);

/**
 * A math function other than calc(): the fewest and most arguments, the arithmetic on their
 * values, what the arguments must be, the result type. The arguments always need one type;
 * `number` also needs it to be the number type, and `trig` a number (radians) or an angle
 * (degrees, which is what the arithmetic receives). The result has the arguments' type unless
 * one is given.
 */
type MathFunction = readonly [
  min: number,
  max: number,
  value: (v: readonly number[]) => number,
  input?: 'any' | 'number' | 'trig',
  result?: CssType,
];

const a0 = (v: readonly number[]): number => v[0] as number;
const a1 = (v: readonly number[]): number => v[1] as number;
const a2 = (v: readonly number[]): number => v[2] as number;
/** A left fold of a two-argument Math function (Math.hypot(h, x) pairwise, as Blink does). */
const fold =
  (f: (a: number, b: number) => number, start?: number) =>
  (v: readonly number[]): number =>
    start === undefined ? v.reduce((a, b) => f(a, b)) : v.reduce((a, b) => f(a, b), start);
/** round()'s strategies, in the order of the codes `round` takes. */
const STRATEGIES = ['nearest', 'up', 'down', 'to-zero'];

const FUNCTIONS = /*#__PURE__*/ new Map<string, MathFunction>(
  /*#__PURE__*/ Object.entries({
    min: [1, INF, fold(Math.min)],
    max: [1, INF, fold(Math.max)],
    hypot: [1, INF, fold(Math.hypot, 0)],
    clamp: [3, 3, (v) => Math.max(a0(v), Math.min(a1(v), a2(v)))],
    // The strategy comes first, as its index in STRATEGIES.
    round: [1, 2, (v) => round(a0(v), a1(v), a2(v))],
    mod: [2, 2, (v) => mod(a0(v), a1(v))],
    rem: [2, 2, (v) => (Number.isFinite(a0(v)) && a1(v) !== 0 ? a0(v) % a1(v) : Number.NaN)],
    abs: [1, 1, (v) => Math.abs(a0(v))],
    sign: [1, 1, (v) => Math.sign(a0(v)), 'any', NUMBER],
    progress: [
      3,
      3,
      (v) => Math.max(0, Math.min(1, (a0(v) - a1(v)) / (a2(v) - a1(v)))),
      'any',
      NUMBER,
    ],
    atan2: [2, 2, (v) => Math.atan2(a0(v), a1(v)) * DEG_PER_RAD, 'any', ANGLE],
    sin: [1, 1, (v) => sinCosDegrees(a0(v))[0], 'trig', NUMBER],
    cos: [1, 1, (v) => sinCosDegrees(a0(v))[1], 'trig', NUMBER],
    tan: [1, 1, (v) => tanDegrees(a0(v)), 'trig', NUMBER],
    asin: [1, 1, (v) => Math.asin(a0(v)) * DEG_PER_RAD, 'number', ANGLE],
    acos: [1, 1, (v) => Math.acos(a0(v)) * DEG_PER_RAD, 'number', ANGLE],
    atan: [1, 1, (v) => Math.atan(a0(v)) * DEG_PER_RAD, 'number', ANGLE],
    pow: [2, 2, (v) => a0(v) ** a1(v), 'number'],
    sqrt: [1, 1, (v) => Math.sqrt(a0(v)), 'number'],
    exp: [1, 1, (v) => Math.exp(a0(v)), 'number'],
    log: [1, 2, (v) => Math.log(a0(v)) / (v.length === 2 ? Math.log(a1(v)) : 1), 'number'],
  } satisfies Record<string, MathFunction>),
);

/** Whether `name` (lower case) names a math function. */
const isMathFunction = (name: string): boolean =>
  name === 'calc' || name === '-webkit-calc' || FUNCTIONS.has(name);

/**
 * CSS `round(strategy, A, B)` (CSS Values 4 §10.7.1), including its infinities and zeros;
 * `strategy` indexes STRATEGIES.
 */
function round(strategy: number, a: number, b: number): number {
  if (b === 0 || Number.isNaN(a) || Number.isNaN(b)) return Number.NaN;
  if (!Number.isFinite(a)) return Number.isFinite(b) ? a : Number.NaN;
  const negative = a < 0 || Object.is(a, -0);
  const zero = negative ? -0 : 0;
  if (!Number.isFinite(b)) {
    if (strategy === 1 && a > 0) return INF;
    if (strategy === 2 && a < 0) return -INF;
    return zero;
  }
  const step = Math.abs(b);
  const lower = Math.floor(a / step) * step;
  const upper = Math.ceil(a / step) * step;
  if (lower === upper) return a;
  const result =
    strategy === 1
      ? upper
      : strategy === 2
        ? lower
        : strategy === 3
          ? Math.abs(lower) < Math.abs(upper)
            ? lower
            : upper
          : a - lower < upper - a
            ? lower
            : upper;
  return result === 0 && negative ? -0 : result;
}

function mod(a: number, b: number): number {
  if (b === 0 || !Number.isFinite(a)) return Number.NaN;
  if (!Number.isFinite(b)) return a === 0 || a > 0 === b > 0 ? a : Number.NaN;
  const r = a % b;
  return r !== 0 && r < 0 !== b < 0 ? r + b : r;
}

/**
 * sin and cos of an angle in degrees with the range reduction Blink uses (`gfx::SinCosDegrees`):
 * multiples of 45° come from a table (so sin(180deg) is exactly 0), everything else is reduced
 * to [0°, 45°] before calling Math.sin/Math.cos, which keeps large and round angles exact.
 */
function sinCosDegrees(degrees: number): [number, number] {
  if (!(degrees > -9e7 && degrees < 9e7)) {
    const r = (degrees % 360) * RAD_PER_DEG;
    return [Math.sin(r), Math.cos(r)];
  }
  const eighths = degrees / 45;
  let octant = Math.trunc(eighths);
  if (octant === eighths) {
    // sin of k·45° for k = 0…7; cos(k·45°) = sin((k + 2)·45°).
    const h = Math.SQRT2 / 2;
    const sines = [0, h, 1, h, 0, -h, -1, -h];
    return [sines[octant & 7] as number, sines[(octant + 2) & 7] as number];
  }
  if (degrees < 0) octant -= 1;
  let d = degrees - octant * 45;
  if (octant & 1) d = 45 - d;
  const r = d * RAD_PER_DEG;
  let sin = Math.sin(r);
  let cos = Math.cos(r);
  if ((octant + 1) & 2) [sin, cos] = [cos, sin];
  if (octant & 4) sin = -sin;
  if ((octant + 2) & 4) cos = -cos;
  return [sin, cos];
}

/** tan of an angle in degrees: exact at multiples of 45°, else reduced modulo 180°. */
function tanDegrees(degrees: number): number {
  const eighths = degrees / 45;
  if (Number.isInteger(eighths)) {
    return [0, 1, INF, -1][((eighths % 4) + 4) % 4] as number;
  }
  return Math.tan((degrees % 180) * RAD_PER_DEG);
}

function enter(c: Cursor, at: number): void {
  if (++c.depth > MAX_DEPTH) c.fail(`math expressions nest deeper than ${MAX_DEPTH}`, at);
}

function leaf(c: Cursor): Typed {
  const t = peek(c);
  c.i++;
  switch (t.type) {
    case 'number':
    case 'percentage':
      return { value: t.value, type: t.type === 'number' ? NUMBER : PERCENT, font: false };
    case 'dimension': {
      const unit = UNITS.get(t.unit);
      // Units that depend on the page (ex, ch, lh, vw, cqw, …) are unsupported like unknown ones.
      if (unit === undefined) c.fail(`unsupported unit "${t.unit}"`, t.start);
      const font = t.unit === 'em' || t.unit === 'rem';
      return { value: t.value * unit[0], type: baseType(unit[1]), font };
    }
    case 'ident': {
      const value = CONSTANTS.get(asciiLower(t.value));
      if (value === undefined) c.fail(`unexpected "${t.value}" in a math expression`, t.start);
      return { value, type: NUMBER, font: false };
    }
    case '(': {
      enter(c, t.start);
      const inner = sum(c);
      close(c, 'parentheses');
      c.depth--;
      return inner;
    }
    case 'function':
      return mathFunction(c, t.value, t.start);
    default:
      return c.fail('expected a value in a math expression', t.start);
  }
}

/** The delimiter at the cursor when it is one of the characters of `ops`. */
function operator(c: Cursor, ops: string): string | undefined {
  const t = peek(c);
  return t.type === 'delim' && ops.includes(t.value) ? t.value : undefined;
}

function product(c: Cursor): Typed {
  let left = leaf(c);
  for (;;) {
    const op = operator(c, '*/');
    if (op === undefined) return left;
    c.i++;
    const right = leaf(c);
    const times = op === '*';
    left = {
      value: times ? left.value * right.value : left.value / right.value,
      type: left.type.map((e, k) =>
        times ? e + (right.type[k] as number) : e - (right.type[k] as number),
      ),
      font: left.font || right.font,
    };
  }
}

function sum(c: Cursor): Typed {
  let left = product(c);
  for (;;) {
    const op = operator(c, '+-');
    if (op === undefined) return left;
    const next = c.tokens[c.i + 1] as Token;
    if (peek(c).space < 0 || next.space < 0) {
      c.fail(`"${op}" needs whitespace on both sides in a math expression`);
    }
    c.i++;

    const right = product(c);
    // Equal types, or equal once the percent hint applies.
    const hinted = percentAsLength(left.type);
    const type = sameType(left.type, right.type)
      ? left.type
      : sameType(hinted, percentAsLength(right.type))
        ? hinted
        : c.fail(
            `cannot add ${describeType(left.type)} and ${describeType(right.type)}`,
            next.space,
          );
    left = {
      value: op === '+' ? left.value + right.value : left.value - right.value,
      type,
      font: left.font || right.font,
    };
  }
}

/**
 * A math function whose function token (at `at`) has just been consumed: calc() is one sum; the
 * others take comma-separated sums (or their keywords), checked against FUNCTIONS.
 */
function mathFunction(c: Cursor, rawName: string, at: number): Typed {
  const name = asciiLower(rawName);
  const spec = FUNCTIONS.get(name);
  if (!isMathFunction(name)) c.fail(`unsupported function "${rawName}()"`, at);
  enter(c, at);
  let result: Typed;
  if (spec === undefined) {
    result = sum(c);
    close(c, `${name}()`);
  } else {
    const [min, max, value, input, resultType] = spec;
    // Keywords in place of an argument: round()'s strategy, clamp()'s open bound.
    const keywords = name === 'round' ? STRATEGIES : name === 'clamp' ? ['none'] : [];
    const list: (Typed | string)[] = [];
    for (;;) {
      const t = peek(c);
      const keyword = t.type === 'ident' ? asciiLower(t.value) : '';
      if (keywords.includes(keyword)) {
        c.i++;
        list.push(keyword);
      } else list.push(sum(c));
      if (peek(c).type !== ',') break;
      c.i++;
    }
    close(c, `${name}()`);
    // round(strategy?, A, B?): the strategy becomes the first value, B defaults to the number 1
    // (so A must be a number without it). clamp(none, V, none): `none` is an open bound.
    let strategy = 0;
    if (name === 'round' && typeof list[0] === 'string') {
      strategy = STRATEGIES.indexOf(list.shift() as string);
    }
    if (list.length < min || list.length > max)
      c.fail(`wrong number of arguments to ${name}()`, at);
    const middle = list[1];
    const args = list.map((a, k): Typed => {
      if (typeof a === 'object') return a;
      if (a !== 'none' || k === 1 || typeof middle !== 'object') {
        return c.fail(`unexpected "${a}" in ${name}()`, at);
      }
      const value = k === 0 ? -INF : INF;
      return { value, type: middle.type, font: false };
    });
    if (name === 'round' && args.length === 1) {
      if (!sameType((args[0] as Typed).type, NUMBER)) {
        c.fail('round() needs a step for a value that is not a number', at);
      }
      args.push({ value: 1, type: NUMBER, font: false });
    }
    const type = (args[0] as Typed).type;
    const angle = sameType(type, ANGLE);
    const number = sameType(type, NUMBER);
    if (!args.every((a) => sameType(a.type, type))) {
      c.fail(`the arguments of ${name}() must have one type`, at);
    }
    if (input === 'number' && !number)
      c.fail(`${name}() takes numbers, got ${describeType(type)}`, at);
    if (input === 'trig' && !number && !angle) {
      c.fail(`${name}() takes a number or an angle, got ${describeType(type)}`, at);
    }
    const v = args.map((a) => (input === 'trig' && !angle ? a.value * DEG_PER_RAD : a.value));
    if (name === 'round') v.unshift(strategy);
    result = { value: value(v), type: resultType ?? type, font: args.some((a) => a.font) };
  }
  c.depth--;
  return result;
}

/**
 * The value of the math function at the cursor, with Blink's final fix-up (NaN → 0, ±Infinity →
 * ±Number.MAX_VALUE); undefined, consuming nothing, when the cursor is not at a math function.
 */
export function mathValue(c: Cursor): Typed | undefined {
  const t = peek(c);
  if (t.type !== 'function' || !isMathFunction(asciiLower(t.value))) return undefined;
  c.i++;
  const r = mathFunction(c, t.value, t.start);
  const v = r.value;
  const value = Number.isNaN(v) ? 0 : Math.max(-Number.MAX_VALUE, Math.min(Number.MAX_VALUE, v));
  return { value, type: r.type, font: r.font };
}
