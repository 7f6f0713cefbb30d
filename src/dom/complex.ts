/**
 * Numbers and colors inside CSS strings (`box-shadow`, `filter`, `clip-path`, custom
 * properties…) interpolated piecewise: the text between them must match, every number is mixed
 * linearly, every color as `mixColor` does. Pure: no DOM global is touched.
 */
import {
  type ColorSpace,
  colorInterpolator,
  colorToCss,
  mixColor,
  parseColor,
  type RgbaColor,
} from './color';
import { namedColor } from './named-colors';

/**
 * A string split into literal text and the values between: `literals.length` is always
 * `values.length + 1`, and the text is `literals[0] + values[0] + literals[1] + …`.
 */
export interface ComplexValue {
  readonly literals: readonly string[];
  readonly values: readonly (number | RgbaColor)[];
}

const NUMBER = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;
const COLOR_FUNCTION = /(?:rgba?|hsla?)\(/y;
const HEX = /#[0-9a-fA-F]+/y;
const WORD = /[a-zA-Z-]+/y;

/**
 * Splits a CSS value into literal text, numbers and colors. A number is any CSS number token
 * (its unit stays in the following literal); a color is `#hex`, `rgb[a](…)`, `hsl[a](…)`, a
 * named color or `transparent`. A number glued to a word or `#` (as in `h1` or `a2b`) is text.
 *
 * @throws SyntaxError from `parseColor` when a color function is malformed.
 */
export function parseComplex(text: string): ComplexValue {
  const literals: string[] = [];
  const values: (number | RgbaColor)[] = [];
  let literal = '';
  let i = 0;
  while (i < text.length) {
    COLOR_FUNCTION.lastIndex = i;
    if (COLOR_FUNCTION.test(text)) {
      const close = text.indexOf(')', i);
      if (close < 0) parseColor(text.slice(i));
      literals.push(literal);
      literal = '';
      values.push(parseColor(text.slice(i, close + 1)));
      i = close + 1;
      continue;
    }
    const c = text[i] as string;
    if (c === '#') {
      HEX.lastIndex = i;
      const m = HEX.exec(text);
      const hex = m?.[0];
      if (hex && (hex.length === 4 || hex.length === 5 || hex.length === 7 || hex.length === 9)) {
        literals.push(literal);
        literal = '';
        values.push(parseColor(hex));
        i += hex.length;
        continue;
      }
    }
    if (/[a-zA-Z-]/.test(c)) {
      WORD.lastIndex = i;
      const word = (WORD.exec(text) as RegExpExecArray)[0];
      const lower = word.toLowerCase();
      if (lower === 'transparent' || namedColor(lower) !== undefined) {
        literals.push(literal);
        literal = '';
        values.push(parseColor(lower));
        i += word.length;
        continue;
      }
      // A hyphen followed by a digit starts a negative number, not a word.
      if (!(c === '-' && /[\d.]/.test(text[i + 1] ?? ''))) {
        literal += word;
        i += word.length;
        continue;
      }
    }
    const previous = text[i - 1] ?? '';
    if (!/[a-zA-Z0-9_#.]/.test(previous)) {
      NUMBER.lastIndex = i;
      const m = NUMBER.exec(text);
      if (m) {
        literals.push(literal);
        literal = '';
        values.push(Number(m[0]));
        i += m[0].length;
        continue;
      }
    }
    literal += c;
    i++;
  }
  literals.push(literal);
  return { literals, values };
}

function sameShape(a: ComplexValue, b: ComplexValue): boolean {
  if (a.values.length !== b.values.length) return false;
  for (let k = 0; k < a.literals.length; k++) if (a.literals[k] !== b.literals[k]) return false;
  for (let k = 0; k < a.values.length; k++) {
    if (typeof a.values[k] !== typeof b.values[k]) return false;
  }
  return true;
}

/**
 * A compiled interpolator between two CSS strings. When both have the same literal text and
 * the same sequence of numbers and colors, every number is mixed as `a·(1−p) + b·p` and every
 * color with `mixColor` (premultiplied; `space` chooses sRGB or OKLab), so p = 0 and p = 1 give
 * back the ends. Otherwise the value is discrete and flips at p = 0.5, as CSS does for values it
 * cannot interpolate (CSS Values 4 §3 "discrete").
 */
export function complexInterpolator(
  from: string,
  to: string,
  space: ColorSpace = 'srgb',
): (p: number) => string {
  const a = parseComplex(from);
  const b = parseComplex(to);
  if (!sameShape(a, b)) return (p) => (p < 0.5 ? from : to);
  if (a.values.length === 1 && a.literals[0] === '' && a.literals[1] === '') {
    const va = a.values[0] as number | RgbaColor;
    const vb = b.values[0] as number | RgbaColor;
    if (typeof va !== 'number') {
      const color = colorInterpolator(va, vb as RgbaColor, space);
      return (p) => (p === 0 ? from : p === 1 ? to : color(p));
    }
  }
  const literals = a.literals;
  const n = a.values.length;
  return (p) => {
    if (p === 0) return from;
    if (p === 1) return to;
    let out = literals[0] as string;
    for (let k = 0; k < n; k++) {
      const va = a.values[k] as number | RgbaColor;
      const vb = b.values[k] as number | RgbaColor;
      out +=
        typeof va === 'number'
          ? String(va * (1 - p) + (vb as number) * p)
          : colorToCss(mixColor(va, vb as RgbaColor, p, space));
      out += literals[k + 1] as string;
    }
    return out;
  };
}
