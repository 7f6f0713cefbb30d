/**
 * CSS colors: parsing (hex, `rgb()`/`rgba()`, `hsl()`/`hsla()`, named colors, legacy comma and
 * modern space syntax), interpolation as the browser does it for CSS transitions and Web
 * Animations (sRGB, premultiplied alpha, Chromium's rounding), and OKLab interpolation on
 * request. Pure: no DOM global is touched.
 */
import { namedColor } from './named-colors';

/**
 * A color in the sRGB space as CSS stores a legacy color: r, g and b in [0, 255] (real numbers
 * for `hsl()`, integers for hex and `rgb()`), alpha in [0, 1].
 */
export interface RgbaColor {
  readonly r: number;
  readonly g: number;
  readonly b: number;
  readonly alpha: number;
}

/** The space a color is interpolated in: `srgb` (what CSS does for legacy colors) or `oklab`. */
export type ColorSpace = 'srgb' | 'oklab';

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?/;

function fail(text: string, position: number, expected: string): never {
  throw new SyntaxError(`parseColor: expected ${expected} at position ${position} in "${text}"`);
}

/** Round half up, as Chromium converts a color channel to an integer. */
function round(value: number): number {
  return Math.floor(value + 0.5);
}

function clamp(value: number, min: number, max: number): number {
  return Math.min(Math.max(value, min), max);
}

/** Alpha as Chromium stores it: clamped to [0, 1], then quantized to steps of 1/255. */
function quantizeAlpha(alpha: number): number {
  return round(clamp(alpha, 0, 1) * 255) / 255;
}

interface Token {
  readonly kind: 'number' | 'percent' | 'dimension' | 'none' | 'comma' | 'slash';
  readonly value: number;
  readonly unit: string;
  readonly position: number;
}

function tokenize(text: string, start: number, end: number): Token[] {
  const tokens: Token[] = [];
  let i = start;
  while (i < end) {
    const c = text[i];
    if (c === ' ' || c === '\t' || c === '\n' || c === '\r' || c === '\f') {
      i++;
    } else if (c === ',') {
      tokens.push({ kind: 'comma', value: 0, unit: '', position: i++ });
    } else if (c === '/') {
      tokens.push({ kind: 'slash', value: 0, unit: '', position: i++ });
    } else if (text.startsWith('none', i)) {
      tokens.push({ kind: 'none', value: 0, unit: '', position: i });
      i += 4;
    } else {
      const match = NUMBER.exec(text.slice(i, end));
      if (!match) fail(text, i, 'a number');
      const position = i;
      const value = Number(match[0]);
      i += match[0].length;
      if (text[i] === '%') {
        tokens.push({ kind: 'percent', value, unit: '%', position });
        i++;
      } else {
        let j = i;
        while (j < end && /[a-z]/.test(text[j] ?? '')) j++;
        const unit = text.slice(i, j);
        tokens.push({ kind: unit ? 'dimension' : 'number', value, unit, position });
        i = j;
      }
    }
  }
  return tokens;
}

/**
 * Splits a function's arguments into three channels and an optional alpha. Legacy syntax
 * separates every argument by commas; modern syntax uses spaces and `/ alpha`.
 */
function channels(text: string, tokens: Token[], end: number): { args: Token[]; legacy: boolean } {
  const legacy = tokens.some((t) => t.kind === 'comma');
  const args: Token[] = [];
  if (legacy) {
    for (let k = 0; k < tokens.length; k++) {
      const token = tokens[k] as Token;
      if (k % 2 === 1) {
        if (token.kind !== 'comma') fail(text, token.position, '","');
        continue;
      }
      if (token.kind === 'comma' || token.kind === 'slash' || token.kind === 'none') {
        fail(text, token.position, 'a number or a percentage');
      }
      args.push(token);
    }
    if (tokens.length % 2 === 0) fail(text, end, 'a number after ","');
    if (args.length !== 3 && args.length !== 4) fail(text, end, '3 or 4 arguments');
    return { args, legacy };
  }
  let slash = -1;
  for (let k = 0; k < tokens.length; k++) {
    const token = tokens[k] as Token;
    if (token.kind === 'slash') {
      if (slash >= 0 || k !== 3) fail(text, token.position, 'three channels before "/"');
      slash = k;
    } else {
      args.push(token);
    }
  }
  const expected = slash >= 0 ? 4 : 3;
  if (args.length !== expected) {
    fail(text, (tokens[expected]?.position ?? end) as number, `${expected} channels`);
  }
  return { args, legacy };
}

/**
 * Alpha as Chromium stores it: a number is quantized to steps of 1/255 (round half up), a
 * percentage is kept as a real number; both clamped to [0, 1].
 */
function alphaOf(token: Token | undefined, text: string): number {
  if (!token) return 1;
  if (token.kind === 'number') return quantizeAlpha(token.value);
  if (token.kind === 'percent') return clamp(token.value / 100, 0, 1);
  if (token.kind === 'none') return 0;
  return fail(text, token.position, 'an alpha number or percentage');
}

const ANGLE: Readonly<Record<string, number>> = {
  deg: 1,
  grad: 360 / 400,
  rad: 180 / Math.PI,
  turn: 360,
};

/**
 * HSL to sRGB (CSS Color 4 §7.1): h in degrees, s and l in [0, 1]; returns channels in
 * [0, 255] as real numbers.
 */
export function hslToRgb(h: number, s: number, l: number): [number, number, number] {
  const hue = ((h % 360) + 360) % 360;
  const a = s * Math.min(l, 1 - l);
  const f = (n: number): number => {
    const k = (n + hue / 30) % 12;
    return (l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1))) * 255;
  };
  return [f(0), f(8), f(4)];
}

function parseFunction(text: string, name: string, open: number): RgbaColor {
  const end = text.length - 1;
  if (text[end] !== ')') fail(text, text.length, '")"');
  const tokens = tokenize(text, open + 1, end);
  const { args, legacy } = channels(text, tokens, end);
  const alpha = alphaOf(args[3], text);
  const [c0, c1, c2] = args as [Token, Token, Token];
  if (name === 'rgb' || name === 'rgba') {
    if (legacy && !(c0.kind === c1.kind && c1.kind === c2.kind)) {
      fail(text, c1.kind !== c0.kind ? c1.position : c2.position, 'all numbers or all percentages');
    }
    const channel = (t: Token): number => {
      if (t.kind === 'number') return round(clamp(t.value, 0, 255));
      if (t.kind === 'percent') return round(clamp((t.value / 100) * 255, 0, 255));
      if (t.kind === 'none') return 0;
      return fail(text, t.position, 'a number or a percentage');
    };
    return { r: channel(c0), g: channel(c1), b: channel(c2), alpha };
  }
  let hue = 0;
  if (c0.kind === 'number') hue = c0.value;
  else if (c0.kind === 'dimension' && ANGLE[c0.unit] !== undefined) hue = c0.value * ANGLE[c0.unit];
  else if (c0.kind !== 'none') fail(text, c0.position, 'a hue (number or angle)');
  const fraction = (t: Token): number => {
    if (t.kind === 'percent' || (!legacy && t.kind === 'number')) return t.value / 100;
    if (t.kind === 'none' && !legacy) return 0;
    return fail(text, t.position, 'a percentage');
  };
  const s = clamp(fraction(c1), 0, 1);
  const l = clamp(fraction(c2), 0, 1);
  const [r, g, b] = hslToRgb(hue, s, l);
  return { r, g, b, alpha };
}

function parseHex(text: string): RgbaColor {
  const hex = text.slice(1);
  if (!/^[0-9a-f]*$/.test(hex)) fail(text, 1 + hex.search(/[^0-9a-f]/), 'a hex digit');
  const n = hex.length;
  if (n === 3 || n === 4) {
    const d = (k: number): number => Number.parseInt((hex[k] as string).repeat(2), 16);
    return { r: d(0), g: d(1), b: d(2), alpha: n === 4 ? d(3) / 255 : 1 };
  }
  if (n === 6 || n === 8) {
    const d = (k: number): number => Number.parseInt(hex.slice(2 * k, 2 * k + 2), 16);
    return { r: d(0), g: d(1), b: d(2), alpha: n === 8 ? d(3) / 255 : 1 };
  }
  return fail(text, text.length, '3, 4, 6 or 8 hex digits');
}

/**
 * Parses a CSS color into sRGB channels, as Chromium stores it: hex, `rgb()`, `rgba()` and named
 * colors have integer channels (rounded half up, clamped to [0, 255]); `hsl()`/`hsla()` keep
 * real channels; alpha is clamped to [0, 1], and an alpha given as a number is quantized to
 * steps of 1/255 while a percentage alpha stays a real number.
 *
 * Accepts `#rgb`, `#rgba`, `#rrggbb`, `#rrggbbaa`, `rgb(r, g, b)`, `rgba(r, g, b, a)`,
 * `rgb(r g b / a)`, `hsl(h, s%, l%)`, `hsla(…)`, `hsl(h s l / a)` (hue as a number or with
 * `deg`/`rad`/`grad`/`turn`; `none` in modern syntax), the 148 named colors and `transparent`.
 * Case-insensitive; surrounding white space is ignored.
 *
 * @throws SyntaxError quoting the text and the position of the first bad character.
 * Source: CSS Color 4 §4–§7, https://www.w3.org/TR/css-color-4/
 */
export function parseColor(text: string): RgbaColor {
  if (typeof text !== 'string') {
    throw new TypeError(`parseColor: text must be a string, got ${typeof text}`);
  }
  const source = text.trim().toLowerCase();
  if (source.startsWith('#')) return parseHex(source);
  if (source === 'transparent') return { r: 0, g: 0, b: 0, alpha: 0 };
  const open = source.indexOf('(');
  if (open < 0) {
    const value = namedColor(source);
    if (value === undefined) fail(text, 0, 'a color');
    return { r: value >> 16, g: (value >> 8) & 255, b: value & 255, alpha: 1 };
  }
  const name = source.slice(0, open);
  if (name !== 'rgb' && name !== 'rgba' && name !== 'hsl' && name !== 'hsla') {
    fail(text, 0, 'rgb(), rgba(), hsl() or hsla()');
  }
  return parseFunction(source, name, open);
}

/** `parseColor` for untrusted text: `undefined` instead of a SyntaxError. */
export function tryParseColor(text: string): RgbaColor | undefined {
  try {
    return parseColor(text);
  } catch {
    return undefined;
  }
}

/**
 * Serializes alpha as Chromium does: quantize to 8 bits (a8 = round(255·α)), then print the
 * shortest of 2 or 3 decimals that maps back to the same a8.
 */
function formatAlpha(alpha: number): string {
  const a8 = round(clamp(alpha, 0, 1) * 255);
  const two = Math.round((a8 / 255) * 100) / 100;
  if (round(two * 255) === a8) return String(two);
  return String(Math.round((a8 / 255) * 1000) / 1000);
}

/**
 * Formats a color as Chromium's getComputedStyle prints it: `rgb(r, g, b)` when alpha is 1 (as
 * a float32), else `rgba(r, g, b, a)` with alpha quantized to 8 bits (2 or 3 decimals);
 * channels clamped to [0, 255] and rounded half up.
 */
export function formatColor(color: RgbaColor): string {
  const r = round(clamp(color.r, 0, 255));
  const g = round(clamp(color.g, 0, 255));
  const b = round(clamp(color.b, 0, 255));
  // Chromium keeps alpha as a float: rgb() only when it is exactly 1 there, so an interpolated
  // 0.9995 prints as rgba(…, 1).
  if (Math.fround(clamp(color.alpha, 0, 1)) === 1) return `rgb(${r}, ${g}, ${b})`;
  return `rgba(${r}, ${g}, ${b}, ${formatAlpha(color.alpha)})`;
}

/**
 * The CSS text casteljau writes for a color: lossless for Chromium, so reading it back gives
 * what the browser's own interpolation would print. Channels are rounded half up and clamped
 * (Chromium rounds `rgb()` channels when it parses them); alpha, when not 1, is written as a
 * percentage (`rgb(r g b / a%)`), the one form whose alpha Chromium does not quantize.
 */
export function colorToCss(color: RgbaColor): string {
  const r = round(clamp(color.r, 0, 255));
  const g = round(clamp(color.g, 0, 255));
  const b = round(clamp(color.b, 0, 255));
  const alpha = clamp(color.alpha, 0, 1);
  if (Math.fround(alpha) === 1) return `rgb(${r}, ${g}, ${b})`;
  return `rgb(${r} ${g} ${b} / ${alpha * 100}%)`;
}

/** sRGB transfer function: encoded [0, 1] → linear light. */
function toLinear(c: number): number {
  const a = Math.abs(c);
  return a <= 0.04045 ? c / 12.92 : Math.sign(c) * ((a + 0.055) / 1.055) ** 2.4;
}

/** Inverse sRGB transfer function: linear light → encoded [0, 1]. */
function fromLinear(c: number): number {
  const a = Math.abs(c);
  return a <= 0.0031308 ? c * 12.92 : Math.sign(c) * (1.055 * a ** (1 / 2.4) - 0.055);
}

/** Linear sRGB → LMS (Ottosson 2020, "A perceptual color space for image processing"). */
const M1: readonly number[] = [
  0.4122214708, 0.5363325363, 0.0514459929, 0.2119034982, 0.6806995451, 0.1073969566, 0.0883024619,
  0.2817188376, 0.6299787005,
];
/** Cube-rooted LMS → OKLab (same source). */
const M2: readonly number[] = [
  0.2104542553, 0.793617785, -0.0040720468, 1.9779984951, -2.428592205, 0.4505937099, 0.0259040371,
  0.7827717662, -0.808675766,
];

/** The inverse of a row-major 3×3 matrix (by cofactors). */
function invert3(m: readonly number[]): number[] {
  const [a, b, c, d, e, f, g, h, i] = m as [
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
    number,
  ];
  const A = e * i - f * h;
  const B = f * g - d * i;
  const C = d * h - e * g;
  const det = a * A + b * B + c * C;
  return [
    A / det,
    (c * h - b * i) / det,
    (b * f - c * e) / det,
    B / det,
    (a * i - c * g) / det,
    (c * d - a * f) / det,
    C / det,
    (b * g - a * h) / det,
    (a * e - b * d) / det,
  ];
}

let inverses: { readonly m1: number[]; readonly m2: number[] } | undefined;

function apply(m: readonly number[], x: number, y: number, z: number): [number, number, number] {
  return [
    (m[0] as number) * x + (m[1] as number) * y + (m[2] as number) * z,
    (m[3] as number) * x + (m[4] as number) * y + (m[5] as number) * z,
    (m[6] as number) * x + (m[7] as number) * y + (m[8] as number) * z,
  ];
}

/**
 * sRGB (channels in [0, 255]) to OKLab [L, a, b]: decode the sRGB transfer function, M1, cube
 * root, M2 (Ottosson 2020; CSS Color 4 §9.2). Black is exactly [0, 0, 0].
 */
export function rgbToOklab(r: number, g: number, b: number): [number, number, number] {
  const [l, m, s] = apply(M1, toLinear(r / 255), toLinear(g / 255), toLinear(b / 255));
  return apply(M2, Math.cbrt(l), Math.cbrt(m), Math.cbrt(s));
}

/**
 * OKLab to sRGB channels in [0, 255], the exact inverse of `rgbToOklab` (the inverse matrices
 * are computed from M1 and M2, so a round trip is exact to rounding). Unclamped: an
 * out-of-gamut color leaves [0, 255].
 */
export function oklabToRgb(L: number, a: number, b: number): [number, number, number] {
  if (!inverses) inverses = { m1: invert3(M1), m2: invert3(M2) };
  const [l, m, s] = apply(inverses.m2, L, a, b);
  const [lr, lg, lb] = apply(inverses.m1, l * l * l, m * m * m, s * s * s);
  return [255 * fromLinear(lr), 255 * fromLinear(lg), 255 * fromLinear(lb)];
}

/**
 * Interpolates two colors at progress p, as CSS does (CSS Color 4 §12.3): channels are
 * premultiplied by alpha, mixed linearly, alpha is clamped to [0, 1] and the channels divided by
 * it, then clamped to the gamut. p outside [0, 1] (an overshooting easing) extrapolates before
 * the clamps, as Chromium does. `space: 'oklab'` mixes premultiplied OKLab instead and maps back
 * with a per-channel clip. p = 0 and p = 1 return the end colors' values exactly (for `srgb`).
 */
export function mixColor(
  from: RgbaColor,
  to: RgbaColor,
  p: number,
  space: ColorSpace = 'srgb',
): RgbaColor {
  if (p === 0 && space === 'srgb') return from;
  if (p === 1 && space === 'srgb') return to;
  const q = 1 - p;
  const alpha = clamp(from.alpha * q + to.alpha * p, 0, 1);
  if (alpha === 0) return { r: 0, g: 0, b: 0, alpha: 0 };
  if (space === 'oklab') {
    const [L0, a0, b0] = rgbToOklab(from.r, from.g, from.b);
    const [L1, a1, b1] = rgbToOklab(to.r, to.g, to.b);
    const wa = from.alpha * q;
    const wb = to.alpha * p;
    const [r, g, b] = oklabToRgb(
      (L0 * wa + L1 * wb) / alpha,
      (a0 * wa + a1 * wb) / alpha,
      (b0 * wa + b1 * wb) / alpha,
    );
    return { r: clamp(r, 0, 255), g: clamp(g, 0, 255), b: clamp(b, 0, 255), alpha };
  }
  const wa = from.alpha * q;
  const wb = to.alpha * p;
  return {
    r: clamp((from.r * wa + to.r * wb) / alpha, 0, 255),
    g: clamp((from.g * wa + to.g * wb) / alpha, 0, 255),
    b: clamp((from.b * wa + to.b * wb) / alpha, 0, 255),
    alpha,
  };
}

/**
 * A compiled color interpolator: progress → the CSS text of the interpolated color
 * (`colorToCss`), so writing it and reading it back agree exactly with a browser animation of
 * the same two colors. Validates once; the returned closure does not.
 *
 * @throws SyntaxError when either color does not parse.
 */
export function colorInterpolator(
  from: string | RgbaColor,
  to: string | RgbaColor,
  space: ColorSpace = 'srgb',
): (p: number) => string {
  const a = typeof from === 'string' ? parseColor(from) : from;
  const b = typeof to === 'string' ? parseColor(to) : to;
  if (space !== 'srgb' && space !== 'oklab') {
    throw new RangeError(
      `colorInterpolator: space must be "srgb" or "oklab", got ${JSON.stringify(space)}`,
    );
  }
  if (space === 'oklab') return (p) => colorToCss(mixColor(a, b, p, space));
  // sRGB, the per-frame path: mixColor and colorToCss inlined with no allocation, and the last
  // text reused while the rounded color does not change (a slow fade writes the same text for
  // many frames, and the DOM writer skips a write whose text is unchanged).
  const ar = a.r * a.alpha;
  const ag = a.g * a.alpha;
  const ab = a.b * a.alpha;
  const br = b.r * b.alpha;
  const bg = b.g * b.alpha;
  const bb = b.b * b.alpha;
  let lastKey = Number.NaN;
  let lastAlpha = Number.NaN;
  let lastText = '';
  return (p) => {
    if (p === 0) return colorToCss(a);
    if (p === 1) return colorToCss(b);
    const q = 1 - p;
    const alpha = clamp(a.alpha * q + b.alpha * p, 0, 1);
    let key = 0;
    if (alpha > 0) {
      const r = round(clamp((ar * q + br * p) / alpha, 0, 255));
      const g = round(clamp((ag * q + bg * p) / alpha, 0, 255));
      const bl = round(clamp((ab * q + bb * p) / alpha, 0, 255));
      key = (r << 16) | (g << 8) | bl;
    }
    if (key === lastKey && alpha === lastAlpha) return lastText;
    lastKey = key;
    lastAlpha = alpha;
    lastText = colorToCss(
      alpha > 0
        ? { r: key >> 16, g: (key >> 8) & 255, b: key & 255, alpha }
        : { r: 0, g: 0, b: 0, alpha: 0 },
    );
    return lastText;
  };
}
