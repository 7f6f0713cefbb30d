/**
 * A CSS Syntax 3 tokenizer, reduced to what an easing string can contain. Every token carries
 * its start offset in the original text so that parse errors can point at the fault.
 *
 * Covered exactly as the spec (and Blink's `CSSTokenizer`) does it: input preprocessing (CR, CRLF
 * and FF are newlines, NUL is U+FFFD; offsets stay those of the text as given), comments (an
 * unclosed comment runs to the end), whitespace, identifiers and functions with escapes, numbers
 * (`.5`, `+1`, `1e-1`, the integer flag), percentages, dimensions, `(`, `)`, `,` and delimiters.
 * Everything else (a quote, `#`, `@`, `[`, …) is a one-character `delim`: no easing grammar
 * accepts it, so the parser stops at its first character and what follows never matters.
 * @see https://drafts.csswg.org/css-syntax-3/#tokenization
 */

/** Numeric token values are clamped to ±FLT_MAX, as Blink does when it builds the value. */
const FLT_MAX = 3.4028234663852886e38;

export type Token =
  | {
      readonly type: 'ident' | 'function' | 'delim';
      readonly value: string;
      readonly start: number;
    }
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
  | { readonly type: 'whitespace' | '(' | ')' | ',' | 'eof'; readonly start: number };

/** ASCII-only lower case: CSS keyword matching folds A–Z and nothing else (not the Kelvin sign). */
export const asciiLower = (s: string): string => s.replace(/[A-Z]+/g, (m) => m.toLowerCase());

/** A valid escape: a backslash not followed by a newline (at the end of input it is U+FFFD). */
const ESCAPE = String.raw`\\(?:[\da-fA-F]{1,6}(?:\r\n|[ \t\n\r\f])?|[^\n\r\f]|$)`;
const IDENT = String.raw`(?:--|-?(?:[a-zA-Z_\u0080-\uffff]|${ESCAPE}))(?:[\w\-\u0080-\uffff]|${ESCAPE})*`;
const NUMBER = String.raw`[+-]?(?:\d*\.\d+|\d+)([eE][+-]?\d+)?`;
/**
 * One token per match, tried in the tokenizer's order: whitespace (1), a comment, a number (2,
 * with its exponent 3 and a `%` or unit 4), an ident-like token (5, with the `(` of a function 6),
 * any other code unit.
 */
const TOKEN = new RegExp(
  String.raw`([ \t\n\r\f]+)|/\*[\s\S]*?(?:\*/|$)|(${NUMBER})(%|${IDENT})?|(${IDENT})(\()?|[\s\S]`,
  'y',
);

/** The code point of an escape (CSS Syntax §4.3.7): zero, surrogates and overflow are U+FFFD. */
const decodeEscapes = (name: string): string =>
  name.replace(
    /\\(?:([\da-fA-F]{1,6})(?:\r\n|[ \t\n\r\f])?|([\s\S]?))/g,
    (_: string, hex: string | undefined, char: string) => {
      if (hex === undefined) return char || '\ufffd';
      const code = Number.parseInt(hex, 16);
      const valid = code > 0 && code <= 0x10ffff && !(code >= 0xd800 && code <= 0xdfff);
      return String.fromCodePoint(valid ? code : 0xfffd);
    },
  );

/** Tokenizes `text`; token offsets refer to `text` as given. */
export function tokenize(text: string): Token[] {
  // NUL → U+FFFD keeps every offset; the newlines are matched as written.
  const s = text.replace(/\0/g, '\ufffd');
  const tokens: Token[] = [];
  TOKEN.lastIndex = 0;
  for (let m = TOKEN.exec(s); m !== null; m = TOKEN.exec(s)) {
    const start = m.index;
    const [all, space, num, exponent, suffix, ident, paren] = m;
    if (space !== undefined) tokens.push({ type: 'whitespace', start });
    else if (num !== undefined) {
      const value = Math.max(-FLT_MAX, Math.min(FLT_MAX, Number(num)));
      if (suffix === '%') tokens.push({ type: 'percentage', value, start });
      else if (suffix !== undefined) {
        tokens.push({ type: 'dimension', value, unit: asciiLower(decodeEscapes(suffix)), start });
      } else {
        const integer = exponent === undefined && !num.includes('.');
        tokens.push({ type: 'number', value, integer, start });
      }
    } else if (ident !== undefined) {
      tokens.push({ type: paren ? 'function' : 'ident', value: decodeEscapes(ident), start });
    } else if (all === '(' || all === ')' || all === ',') tokens.push({ type: all, start });
    else if (!all.startsWith('/*')) tokens.push({ type: 'delim', value: all, start });
  }
  tokens.push({ type: 'eof', start: text.length });
  return tokens;
}
