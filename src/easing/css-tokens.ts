/**
 * A CSS Syntax 3 tokenizer, reduced to what an easing string can contain. Every token carries
 * its start offset in the original text so that parse errors can point at the fault.
 *
 * Covered exactly as the spec (and Blink's `CSSTokenizer`) does it: input preprocessing (CR, CRLF,
 * FF → LF; NUL → U+FFFD), comments (an unclosed comment runs to the end), whitespace, identifiers
 * and functions with escapes, numbers (`.5`, `+1`, `1e-1`, the integer flag), percentages,
 * dimensions, `(`, `)`, `,` and delimiters. Strings, hashes, at-keywords, brackets and the like
 * become `other` tokens: no easing grammar accepts them, so their inner structure never matters.
 * @see https://drafts.csswg.org/css-syntax-3/#tokenization
 */

/** Numeric token values are clamped to ±FLT_MAX, as Blink does when it builds the value. */
const FLT_MAX = 3.4028234663852886e38;

export type Token =
  | { readonly type: 'ident'; readonly value: string; readonly start: number }
  | { readonly type: 'function'; readonly value: string; readonly start: number }
  | {
      readonly type: 'number';
      readonly value: number;
      readonly integer: boolean;
      readonly start: number;
    }
  | { readonly type: 'percentage'; readonly value: number; readonly start: number }
  | {
      readonly type: 'dimension';
      readonly value: number;
      readonly unit: string;
      readonly start: number;
    }
  | { readonly type: 'whitespace'; readonly start: number }
  | { readonly type: '(' | ')' | ','; readonly start: number }
  | { readonly type: 'delim'; readonly value: string; readonly start: number }
  | { readonly type: 'other'; readonly value: string; readonly start: number }
  | { readonly type: 'eof'; readonly start: number };

/** ASCII-only lower case, as CSS keyword matching is ASCII case-insensitive. */
export function asciiLower(s: string): string {
  // toLowerCase is exact for ASCII; beyond ASCII it would also fold letters CSS keeps apart
  // (the Kelvin sign K → k), so only then go code unit by code unit.
  if (!NON_ASCII.test(s)) return s.toLowerCase();
  let out = '';
  for (let i = 0; i < s.length; i++) {
    const c = s.charCodeAt(i);
    out += c >= 65 && c <= 90 ? String.fromCharCode(c + 32) : s[i];
  }
  return out;
}
const NON_ASCII = /[\u0080-\uffff]/;

const isDigit = (c: number): boolean => c >= 48 && c <= 57;
const isHex = (c: number): boolean => isDigit(c) || (c >= 65 && c <= 70) || (c >= 97 && c <= 102);
const isNameStart = (c: number): boolean =>
  (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c >= 0x80;
const isName = (c: number): boolean => isNameStart(c) || isDigit(c) || c === 45;
const isWhitespace = (c: number): boolean => c === 10 || c === 9 || c === 32;

/** The preprocessed input: code units, and where each sits in the original text. */
interface Lexer {
  readonly s: string;
  readonly n: number;
  /** Original offset of each code unit of `s`, or null when `s` is the original text. */
  readonly origin: readonly number[] | null;
  readonly length: number;
  i: number;
}

/** The code unit at j, or -1 past the end. */
const at = (l: Lexer, j: number): number => (j < l.n ? l.s.charCodeAt(j) : -1);
const pos = (l: Lexer, j: number): number =>
  j >= l.n ? l.length : l.origin === null ? j : (l.origin[j] as number);
const validEscape = (l: Lexer, j: number): boolean => at(l, j) === 92 && at(l, j + 1) !== 10;

function startsIdent(l: Lexer, j: number): boolean {
  const c = at(l, j);
  if (c === 45) {
    const d = at(l, j + 1);
    return isNameStart(d) || d === 45 || validEscape(l, j + 1);
  }
  return isNameStart(c) || validEscape(l, j);
}

function startsNumber(l: Lexer, j: number): boolean {
  const c = at(l, j);
  if (c === 43 || c === 45) {
    const d = at(l, j + 1);
    return isDigit(d) || (d === 46 && isDigit(at(l, j + 2)));
  }
  if (c === 46) return isDigit(at(l, j + 1));
  return isDigit(c);
}

/** Consumes an escape whose backslash is at l.i − 1; returns the code point. */
function consumeEscape(l: Lexer): number {
  const c = at(l, l.i);
  if (c === -1) return 0xfffd;
  if (!isHex(c)) {
    l.i++;
    return c;
  }
  const begin = l.i;
  while (l.i - begin < 6 && isHex(at(l, l.i))) l.i++;
  const hex = Number.parseInt(l.s.slice(begin, l.i), 16);
  if (isWhitespace(at(l, l.i))) l.i++;
  return hex === 0 || (hex >= 0xd800 && hex <= 0xdfff) || hex > 0x10ffff ? 0xfffd : hex;
}

function consumeName(l: Lexer): string {
  let out = '';
  let run = l.i;
  for (;;) {
    const c = at(l, l.i);
    if (isName(c)) l.i++;
    else if (validEscape(l, l.i)) {
      out += l.s.slice(run, l.i);
      l.i++;
      out += String.fromCodePoint(consumeEscape(l));
      run = l.i;
    } else return out + l.s.slice(run, l.i);
  }
}

function consumeNumber(l: Lexer): { value: number; integer: boolean } {
  const begin = l.i;
  let integer = true;
  if (at(l, l.i) === 43 || at(l, l.i) === 45) l.i++;
  while (isDigit(at(l, l.i))) l.i++;
  if (at(l, l.i) === 46 && isDigit(at(l, l.i + 1))) {
    integer = false;
    l.i += 2;
    while (isDigit(at(l, l.i))) l.i++;
  }
  const e = at(l, l.i);
  if (e === 69 || e === 101) {
    const sign = at(l, l.i + 1);
    if (isDigit(sign) || ((sign === 43 || sign === 45) && isDigit(at(l, l.i + 2)))) {
      integer = false;
      l.i += isDigit(sign) ? 1 : 2;
      while (isDigit(at(l, l.i))) l.i++;
    }
  }
  const value = Number(l.s.slice(begin, l.i));
  return { value: Math.max(-FLT_MAX, Math.min(FLT_MAX, value)), integer };
}

/** CSS input preprocessing (CR, CRLF, FF → LF; NUL → U+FFFD), keeping original offsets. */
function preprocess(text: string): Lexer {
  if (!/[\r\f\0]/.test(text)) {
    return { s: text, n: text.length, origin: null, length: text.length, i: 0 };
  }
  let s = '';
  const origin: number[] = [];
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    origin.push(i);
    if (c === 13 || c === 12) {
      s += '\n';
      if (c === 13 && text.charCodeAt(i + 1) === 10) i++;
    } else s += c === 0 ? '\ufffd' : text[i];
  }
  return { s, n: s.length, origin, length: text.length, i: 0 };
}

/** Tokenizes `text`; token offsets refer to `text` as given. */
export function tokenize(text: string): Token[] {
  const l = preprocess(text);
  const tokens: Token[] = [];
  while (l.i < l.n) {
    const start = pos(l, l.i);
    const c = at(l, l.i);
    if (c === 47 && at(l, l.i + 1) === 42) {
      const end = l.s.indexOf('*/', l.i + 2);
      l.i = end === -1 ? l.n : end + 2;
      continue;
    }
    if (isWhitespace(c)) {
      while (isWhitespace(at(l, l.i))) l.i++;
      tokens.push({ type: 'whitespace', start });
      continue;
    }
    if (startsNumber(l, l.i)) {
      const { value, integer } = consumeNumber(l);
      if (at(l, l.i) === 37) {
        l.i++;
        tokens.push({ type: 'percentage', value, start });
      } else if (startsIdent(l, l.i)) {
        tokens.push({ type: 'dimension', value, unit: asciiLower(consumeName(l)), start });
      } else tokens.push({ type: 'number', value, integer, start });
      continue;
    }
    if (startsIdent(l, l.i)) {
      const value = consumeName(l);
      if (at(l, l.i) === 40) {
        l.i++;
        tokens.push({ type: 'function', value, start });
      } else tokens.push({ type: 'ident', value, start });
      continue;
    }
    l.i++;
    if (c === 40 || c === 41 || c === 44) {
      tokens.push({ type: c === 40 ? '(' : c === 41 ? ')' : ',', start });
    } else if (c === 34 || c === 39) {
      // A string token: never part of an easing.
      while (l.i < l.n && at(l, l.i) !== c && at(l, l.i) !== 10) l.i += at(l, l.i) === 92 ? 2 : 1;
      if (at(l, l.i) === c) l.i++;
      tokens.push({ type: 'other', value: 'string', start });
    } else {
      tokens.push({ type: 'delim', value: String.fromCharCode(c), start });
    }
  }
  tokens.push({ type: 'eof', start: text.length });
  return tokens;
}
