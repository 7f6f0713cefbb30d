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
  return s.replace(/[A-Z]/g, (c) => String.fromCharCode(c.charCodeAt(0) + 32));
}

const isDigit = (c: number): boolean => c >= 48 && c <= 57;
const isHex = (c: number): boolean => isDigit(c) || (c >= 65 && c <= 70) || (c >= 97 && c <= 102);
const isNameStart = (c: number): boolean =>
  (c >= 65 && c <= 90) || (c >= 97 && c <= 122) || c === 95 || c >= 0x80;
const isName = (c: number): boolean => isNameStart(c) || isDigit(c) || c === 45;
const isWhitespace = (c: number): boolean => c === 10 || c === 9 || c === 32;

/**
 * Tokenizes `text`. Offsets refer to `text` as given (preprocessing maps CRLF to one LF, so the
 * code points are tracked against the original indices).
 */
export function tokenize(text: string): Token[] {
  // Preprocess, keeping for each code unit of `src` its index in `text`.
  const chars: number[] = [];
  const origin: number[] = [];
  for (let i = 0; i < text.length; i++) {
    let c = text.charCodeAt(i);
    if (c === 13) {
      if (text.charCodeAt(i + 1) === 10) {
        origin.push(i);
        chars.push(10);
        i++;
        continue;
      }
      c = 10;
    } else if (c === 12) c = 10;
    else if (c === 0) c = 0xfffd;
    chars.push(c);
    origin.push(i);
  }
  const n = chars.length;
  const at = (i: number): number => (i < n ? (chars[i] as number) : -1);
  const pos = (i: number): number => (i < n ? (origin[i] as number) : text.length);
  const tokens: Token[] = [];
  let i = 0;

  const validEscape = (j: number): boolean => at(j) === 92 && at(j + 1) !== 10;
  const startsIdent = (j: number): boolean => {
    const c = at(j);
    if (c === 45) return isNameStart(at(j + 1)) || at(j + 1) === 45 || validEscape(j + 1);
    return isNameStart(c) || validEscape(j);
  };
  const startsNumber = (j: number): boolean => {
    const c = at(j);
    if (c === 43 || c === 45) return isDigit(at(j + 1)) || (at(j + 1) === 46 && isDigit(at(j + 2)));
    if (c === 46) return isDigit(at(j + 1));
    return isDigit(c);
  };
  /** Consumes an escape after the backslash at i - 1; returns the code point. */
  const consumeEscape = (): number => {
    const c = at(i);
    if (c === -1) return 0xfffd;
    if (isHex(c)) {
      let hex = 0;
      let k = 0;
      while (k < 6 && isHex(at(i))) {
        hex = hex * 16 + Number.parseInt(String.fromCharCode(at(i)), 16);
        i++;
        k++;
      }
      if (isWhitespace(at(i))) i++;
      return hex === 0 || (hex >= 0xd800 && hex <= 0xdfff) || hex > 0x10ffff ? 0xfffd : hex;
    }
    i++;
    return c;
  };
  const name = (): string => {
    let out = '';
    for (;;) {
      const c = at(i);
      if (isName(c)) {
        out += String.fromCharCode(c);
        i++;
      } else if (validEscape(i)) {
        i++;
        out += String.fromCodePoint(consumeEscape());
      } else return out;
    }
  };
  const number = (): { value: number; integer: boolean } => {
    const begin = i;
    let integer = true;
    if (at(i) === 43 || at(i) === 45) i++;
    while (isDigit(at(i))) i++;
    if (at(i) === 46 && isDigit(at(i + 1))) {
      integer = false;
      i += 2;
      while (isDigit(at(i))) i++;
    }
    const e = at(i);
    if (e === 69 || e === 101) {
      const s = at(i + 1);
      if (isDigit(s) || ((s === 43 || s === 45) && isDigit(at(i + 2)))) {
        integer = false;
        i += isDigit(s) ? 1 : 2;
        while (isDigit(at(i))) i++;
      }
    }
    // A number contains no preprocessed code point, so its source text is the original slice.
    const value = Number(text.slice(pos(begin), pos(i)));
    return { value: Math.max(-FLT_MAX, Math.min(FLT_MAX, value)), integer };
  };

  while (i < n) {
    const start = pos(i);
    const c = at(i);
    if (c === 47 && at(i + 1) === 42) {
      i += 2;
      while (i < n && !(at(i) === 42 && at(i + 1) === 47)) i++;
      i = Math.min(n, i + 2);
      continue;
    }
    if (isWhitespace(c)) {
      while (isWhitespace(at(i))) i++;
      tokens.push({ type: 'whitespace', start });
      continue;
    }
    if (startsNumber(i)) {
      const { value, integer } = number();
      if (at(i) === 37) {
        i++;
        tokens.push({ type: 'percentage', value, start });
      } else if (startsIdent(i)) {
        tokens.push({ type: 'dimension', value, unit: asciiLower(name()), start });
      } else tokens.push({ type: 'number', value, integer, start });
      continue;
    }
    if (startsIdent(i)) {
      const value = name();
      if (at(i) === 40) {
        i++;
        tokens.push({ type: 'function', value, start });
      } else tokens.push({ type: 'ident', value, start });
      continue;
    }
    i++;
    if (c === 40 || c === 41 || c === 44) {
      tokens.push({ type: c === 40 ? '(' : c === 41 ? ')' : ',', start });
    } else if (c === 34 || c === 39) {
      // A string token: never part of an easing.
      while (i < n && at(i) !== c && at(i) !== 10) i += at(i) === 92 ? 2 : 1;
      if (at(i) === c) i++;
      tokens.push({ type: 'other', value: 'string', start });
    } else {
      tokens.push({ type: 'delim', value: String.fromCodePoint(c), start });
    }
  }
  tokens.push({ type: 'eof', start: text.length });
  return tokens;
}
