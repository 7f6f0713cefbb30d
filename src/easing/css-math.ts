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
export type CssType = readonly [number, number, number, number, number, number];

/** A typed intermediate value; `font` is true when it depends on the font size (em, rem). */
export interface Typed {
  readonly value: number;
  readonly type: CssType;
  readonly font: boolean;
}

export const NUMBER: CssType = [0, 0, 0, 0, 0, 0];
export const PERCENT: CssType = [0, 0, 0, 0, 0, 1];
const ANGLE: CssType = [0, 1, 0, 0, 0, 0];
const MAX_DEPTH = 100;

/** CSS pixels per centimetre; mm, Q and dpcm derive from it the way Blink's constants do. */
const PX_PER_CM = 96 / 2.54;
/** Degrees per radian and radians per degree, as the factors Blink's conversions multiply by. */
const DEG_PER_RAD = 180 / Math.PI;
const RAD_PER_DEG = Math.PI / 180;

/** Canonical factor and base type of each supported unit (canonical: px, deg, s, Hz, dppx). */
const UNITS = /*#__PURE__*/ unitTable();
function unitTable(): Map<string, readonly [number, number]> {
  return new Map<string, readonly [number, number]>(
    Object.entries({
      px: [1, 0],
      cm: [PX_PER_CM, 0],
      mm: [PX_PER_CM / 10, 0],
      q: [PX_PER_CM / 40, 0],
      in: [96, 0],
      pt: [96 / 72, 0],
      pc: [16, 0],
      em: [16, 0],
      rem: [16, 0],
      deg: [1, 1],
      grad: [0.9, 1],
      rad: [DEG_PER_RAD, 1],
      turn: [360, 1],
      s: [1, 2],
      ms: [0.001, 2],
      hz: [1, 3],
      khz: [1000, 3],
      dppx: [1, 4],
      x: [1, 4],
      dpi: [1 / 96, 4],
      dpcm: [1 / PX_PER_CM, 4],
    }),
  );
}
/** The math constants (CSS Values 4 §10.7.1), matched ASCII case-insensitively. */
const CONSTANTS = /*#__PURE__*/ new Map<string, number>([
  ['e', Math.E],
  ['pi', Math.PI],
  ['infinity', Number.POSITIVE_INFINITY],
  ['-infinity', Number.NEGATIVE_INFINITY],
  ['nan', Number.NaN],
]);
const DOCUMENT_UNITS = /^(r?(ex|ch|cap|ic|lh)|[sld]?(vw|vh|vi|vb|vmin|vmax)|cq(w|h|i|b|min|max))$/;

export const MATH_FUNCTIONS = new Set([
  'calc',
  '-webkit-calc',
  'min',
  'max',
  'clamp',
  'round',
  'mod',
  'rem',
  'sin',
  'cos',
  'tan',
  'asin',
  'acos',
  'atan',
  'atan2',
  'pow',
  'sqrt',
  'hypot',
  'log',
  'exp',
  'abs',
  'sign',
  'progress',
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

export function skipWhitespace(c: Cursor): void {
  while (peek(c).type === 'whitespace') c.i++;
}

/** Consumes the `)` closing a block; the end of the input closes every open block. */
export function close(c: Cursor, what: string): void {
  skipWhitespace(c);
  const t = peek(c);
  if (t.type === ')') c.i++;
  else if (t.type !== 'eof') c.fail(`expected "," or ")" in ${what}`, t.start);
}

const sameType = (a: CssType, b: CssType): boolean => a.every((e, k) => e === b[k]);

function describeType(t: CssType): string {
  if (sameType(t, NUMBER)) return 'a number';
  if (sameType(t, PERCENT)) return 'a percentage';
  const names = ['length', 'angle', 'time', 'frequency', 'resolution', 'percentage'];
  return `a ${t
    .map((e, k) => (e === 0 ? '' : e === 1 ? names[k] : `${names[k]}^${e}`))
    .filter(Boolean)
    .join('·')}`;
}

function leaf(c: Cursor): Typed {
  skipWhitespace(c);
  const t = peek(c);
  switch (t.type) {
    case 'number':
      c.i++;
      return { value: t.value, type: NUMBER, font: false };
    case 'percentage':
      c.i++;
      return { value: t.value, type: PERCENT, font: false };
    case 'dimension': {
      const unit = UNITS.get(t.unit);
      if (unit === undefined) {
        if (DOCUMENT_UNITS.test(t.unit)) {
          c.fail(`the unit "${t.unit}" depends on the page's fonts or viewport`, t.start);
        }
        c.fail(`unknown unit "${t.unit}"`, t.start);
      }
      const type = NUMBER.map((_, k) => (k === unit[1] ? 1 : 0)) as unknown as CssType;
      c.i++;
      return { value: t.value * unit[0], type, font: t.unit === 'em' || t.unit === 'rem' };
    }
    case 'ident': {
      const value = CONSTANTS.get(asciiLower(t.value));
      if (value === undefined) c.fail(`unexpected "${t.value}" in a math expression`, t.start);
      c.i++;
      return { value, type: NUMBER, font: false };
    }
    case '(': {
      c.i++;
      enter(c, t.start);
      const inner = sum(c);
      close(c, 'parentheses');
      c.depth--;
      return inner;
    }
    case 'function': {
      c.i++;
      return mathFunction(c, t.value, t.start);
    }
    default:
      return c.fail('expected a value in a math expression', t.start);
  }
}

function enter(c: Cursor, at: number): void {
  if (++c.depth > MAX_DEPTH) c.fail(`math expressions nest deeper than ${MAX_DEPTH}`, at);
}

/**
 * The percent hint of CSS typed arithmetic: when a type mixes percentages and lengths, Blink
 * resolves it with the percentage counted as a length of the same raw value
 * (`calc(53% / 1px)` is the number 53, `calc(50% * 1px / 1px)` stays 50%).
 */
function percentAsLength(t: CssType): CssType {
  return [t[0] + t[5], t[1], t[2], t[3], t[4], 0];
}

/** Equal types, or equal once the percent hint applies; returns the common type. */
function unify(a: CssType, b: CssType): CssType | undefined {
  if (sameType(a, b)) return a;
  const fa = percentAsLength(a);
  return sameType(fa, percentAsLength(b)) ? fa : undefined;
}

function product(c: Cursor): Typed {
  let left = leaf(c);
  for (;;) {
    const save = c.i;
    skipWhitespace(c);
    const t = peek(c);
    if (t.type !== 'delim' || (t.value !== '*' && t.value !== '/')) {
      c.i = save;
      return left;
    }
    c.i++;
    const right = leaf(c);
    const type = left.type.map((e, k) =>
      t.value === '*' ? e + (right.type[k] as number) : e - (right.type[k] as number),
    ) as unknown as CssType;
    const value = t.value === '*' ? left.value * right.value : left.value / right.value;
    left = { value, type, font: left.font || right.font };
  }
}

function sum(c: Cursor): Typed {
  let left = product(c);
  for (;;) {
    const save = c.i;
    const spaced = peek(c).type === 'whitespace';
    skipWhitespace(c);
    const t = peek(c);
    if (t.type !== 'delim' || (t.value !== '+' && t.value !== '-')) {
      c.i = save;
      return left;
    }
    if (!spaced || c.tokens[c.i + 1]?.type !== 'whitespace') {
      c.fail(`"${t.value}" needs whitespace on both sides in a math expression`, t.start);
    }
    c.i++;
    const rightStart = peek(c).start;
    const right = product(c);
    const type = unify(left.type, right.type);
    if (type === undefined) {
      c.fail(`cannot add ${describeType(left.type)} and ${describeType(right.type)}`, rightStart);
    }
    const value = t.value === '+' ? left.value + right.value : left.value - right.value;
    left = { value, type, font: left.font || right.font };
  }
}

/** Comma-separated arguments, each a calc sum (or one of `idents`, returned as a string). */
function args(c: Cursor, name: string, idents: readonly string[] = []): (Typed | string)[] {
  const out: (Typed | string)[] = [];
  for (;;) {
    skipWhitespace(c);
    const t = peek(c);
    if (t.type === 'ident' && idents.includes(asciiLower(t.value))) {
      c.i++;
      out.push(asciiLower(t.value));
    } else out.push(sum(c));
    skipWhitespace(c);
    if (peek(c).type !== ',') break;
    c.i++;
  }
  close(c, `${name}()`);
  return out;
}

function typedArgs(
  c: Cursor,
  name: string,
  list: readonly (Typed | string)[],
  counts: readonly number[],
  at: number,
): Typed[] {
  if (!counts.includes(list.length) && !(counts[0] === -1 && list.length >= 1)) {
    c.fail(`wrong number of arguments to ${name}()`, at);
  }
  return list.map((a) => {
    if (typeof a === 'string') c.fail(`unexpected "${a}" in ${name}()`, at);
    return a;
  });
}

function requireSame(c: Cursor, name: string, list: readonly Typed[], at: number): CssType {
  const first = (list[0] as Typed).type;
  for (const a of list) {
    if (!sameType(a.type, first)) c.fail(`the arguments of ${name}() must have one type`, at);
  }
  return first;
}

function requireNumbers(c: Cursor, name: string, list: readonly Typed[], at: number): void {
  for (const a of list) {
    if (!sameType(a.type, NUMBER))
      c.fail(`${name}() takes numbers, got ${describeType(a.type)}`, at);
  }
}

const anyFont = (list: readonly Typed[]): boolean => list.some((a) => a.font);

/** CSS `round(strategy, A, B)` (CSS Values 4 §10.7.1), including its infinities and zeros. */
function round(strategy: string, a: number, b: number): number {
  if (b === 0 || Number.isNaN(a) || Number.isNaN(b)) return Number.NaN;
  if (!Number.isFinite(a)) return Number.isFinite(b) ? a : Number.NaN;
  const negative = a < 0 || Object.is(a, -0);
  if (!Number.isFinite(b)) {
    if (strategy === 'up') return a > 0 ? Number.POSITIVE_INFINITY : negative ? -0 : 0;
    if (strategy === 'down') return a < 0 ? Number.NEGATIVE_INFINITY : negative ? -0 : 0;
    return negative ? -0 : 0;
  }
  const step = Math.abs(b);
  const lower = Math.floor(a / step) * step;
  const upper = Math.ceil(a / step) * step;
  if (lower === upper) return a;
  let result: number;
  if (strategy === 'up') result = upper;
  else if (strategy === 'down') result = lower;
  else if (strategy === 'to-zero') result = Math.abs(lower) < Math.abs(upper) ? lower : upper;
  else result = a - lower < upper - a ? lower : upper;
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
  const h = Math.SQRT2 / 2;
  if (octant === eighths) {
    const table: [number, number][] = [
      [0, 1],
      [h, h],
      [1, 0],
      [h, -h],
      [0, -1],
      [-h, -h],
      [-1, 0],
      [-h, h],
    ];
    return table[octant & 7] as [number, number];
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
    return [0, 1, Number.POSITIVE_INFINITY, -1][((eighths % 4) + 4) % 4] as number;
  }
  return Math.tan((degrees % 180) * RAD_PER_DEG);
}

function mathFunction(c: Cursor, rawName: string, at: number): Typed {
  const name = asciiLower(rawName);
  if (!MATH_FUNCTIONS.has(name)) c.fail(`unsupported function "${rawName}()"`, at);
  enter(c, at);
  let result: Typed;
  if (name === 'calc' || name === '-webkit-calc') {
    skipWhitespace(c);
    result = sum(c);
    close(c, `${name}()`);
  } else if (name === 'round') {
    const list = args(c, name, ['nearest', 'up', 'down', 'to-zero']);
    const strategy = typeof list[0] === 'string' ? (list.shift() as string) : 'nearest';
    const [a, b] = typedArgs(c, name, list, [1, 2], at);
    const aa = a as Typed;
    if (b === undefined && !sameType(aa.type, NUMBER)) {
      c.fail('round() needs a step for a value that is not a number', at);
    }
    const bb = b ?? { value: 1, type: NUMBER, font: false };
    requireSame(c, name, [aa, bb], at);
    result = { value: round(strategy, aa.value, bb.value), type: aa.type, font: anyFont([aa, bb]) };
  } else if (name === 'clamp') {
    const list = args(c, name, ['none']);
    if (list.length !== 3 || typeof list[1] === 'string') c.fail('clamp() takes 3 arguments', at);
    const typed = list.filter((a): a is Typed => typeof a !== 'string');
    const type = requireSame(c, name, typed, at);
    const value = list[1] as Typed;
    const lo = typeof list[0] === 'string' ? Number.NEGATIVE_INFINITY : list[0]?.value;
    const hi = typeof list[2] === 'string' ? Number.POSITIVE_INFINITY : list[2]?.value;
    result = {
      value: Math.max(lo as number, Math.min(value.value, hi as number)),
      type,
      font: anyFont(typed),
    };
  } else {
    const list = args(c, name);
    const counts: Record<string, readonly number[]> = {
      min: [-1],
      max: [-1],
      hypot: [-1],
      mod: [2],
      rem: [2],
      atan2: [2],
      pow: [2],
      log: [1, 2],
      progress: [3],
    };
    const typed = typedArgs(c, name, list, counts[name] ?? [1], at);
    const v = typed.map((a) => a.value);
    const a0 = v[0] as number;
    const a1 = v[1] as number;
    const font = anyFont(typed);
    const first = (typed[0] as Typed).type;
    const number = (value: number): Typed => ({ value, type: NUMBER, font });
    const same = (value: number): Typed => ({
      value: value,
      type: requireSame(c, name, typed, at),
      font,
    });
    switch (name) {
      case 'min':
        result = same(v.reduce((m, x) => Math.min(m, x)));
        break;
      case 'max':
        result = same(v.reduce((m, x) => Math.max(m, x)));
        break;
      case 'hypot':
        result = same(v.reduce((h, x) => Math.hypot(h, x), 0));
        break;
      case 'mod':
        result = same(mod(a0, a1));
        break;
      case 'rem':
        result = same(Number.isFinite(a0) && a1 !== 0 ? a0 % a1 : Number.NaN);
        break;
      case 'abs':
        result = same(Math.abs(a0));
        break;
      case 'sign':
        result = number(Math.sign(a0));
        break;
      case 'progress':
        requireSame(c, name, typed, at);
        result = number(Math.max(0, Math.min(1, (a0 - a1) / ((v[2] as number) - a1))));
        break;
      case 'atan2':
        requireSame(c, name, typed, at);
        result = { value: Math.atan2(a0, a1) * DEG_PER_RAD, type: ANGLE, font };
        break;
      case 'sin':
      case 'cos':
      case 'tan': {
        const isAngle = sameType(first, ANGLE);
        if (!isAngle && !sameType(first, NUMBER))
          c.fail(`${name}() takes a number or an angle`, at);
        const degrees = isAngle ? a0 : a0 * DEG_PER_RAD;
        const [sin, cos] = sinCosDegrees(degrees);
        result = number(name === 'sin' ? sin : name === 'cos' ? cos : tanDegrees(degrees));
        break;
      }
      case 'asin':
      case 'acos':
      case 'atan': {
        requireNumbers(c, name, typed, at);
        const r = name === 'asin' ? Math.asin(a0) : name === 'acos' ? Math.acos(a0) : Math.atan(a0);
        result = { value: r * DEG_PER_RAD, type: ANGLE, font };
        break;
      }
      default: {
        requireNumbers(c, name, typed, at);
        const value =
          name === 'pow'
            ? a0 ** a1
            : name === 'sqrt'
              ? Math.sqrt(a0)
              : name === 'exp'
                ? Math.exp(a0)
                : typed.length === 2
                  ? Math.log(a0) / Math.log(a1)
                  : Math.log(a0);
        result = number(value);
      }
    }
  }
  c.depth--;
  return result;
}

/**
 * Parses the math function whose function token is at the cursor and applies Blink's final
 * fix-up (NaN → 0, ±Infinity → ±Number.MAX_VALUE).
 */
export function mathValue(c: Cursor): Typed {
  const t = peek(c);
  if (t.type !== 'function') return c.fail('expected a math function', t.start);
  c.i++;
  const r = mathFunction(c, t.value, t.start);
  const v = r.value;
  const value = Number.isNaN(v) ? 0 : Math.max(-Number.MAX_VALUE, Math.min(Number.MAX_VALUE, v));
  return { value, type: r.type, font: r.font };
}

/** Whether a result has `type`, directly or once the percent hint applies. */
export const isType = (t: Typed, type: CssType): boolean =>
  sameType(t.type, type) || sameType(percentAsLength(t.type), type);
