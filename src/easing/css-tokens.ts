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

type TokenKind =
  | { readonly type: 'ident' | 'function' | 'delim'; readonly value: string }
  | { readonly type: 'number'; readonly value: number; readonly integer: boolean }
  | { readonly type: 'percentage'; readonly value: number }
  | { readonly type: 'dimension'; readonly value: number; readonly unit: string }
  | { readonly type: '(' | ')' | ',' | 'eof' };

/**
 * A token, where it starts in the text and where the whitespace before it starts (since the
 * previous token; comments are not whitespace), or −1. Whitespace is not a token of its own: the
 * only rule that looks at it is calc()'s `+`/`-`, which needs it on both sides (and an error in
 * its right operand points at the whitespace after it, as the first version did).
 */
export type Token = TokenKind & { readonly start: number; readonly space: number };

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
  let space = -1;
  // Every token is made by this one literal, so that all have one shape: an object spread of
  // the kinds' different shapes cost ≈ 2.5 µs a token (V8's generic clone path).
  const push = (
    type: Token['type'],
    value: string | number,
    start: number,
    unit = '',
    integer = false,
  ): void => {
    tokens.push({ type, value, unit, integer, start, space } as Token);
    space = -1;
  };
  TOKEN.lastIndex = 0;
  for (let m = TOKEN.exec(s); m !== null; m = TOKEN.exec(s)) {
    const [all, blank, num, exponent, suffix, ident, paren] = m;
    if (blank !== undefined) space = space < 0 ? m.index : space;
    else if (num !== undefined) {
      const value = Math.max(-FLT_MAX, Math.min(FLT_MAX, Number(num)));
      if (suffix === '%') push('percentage', value, m.index);
      else if (suffix !== undefined) {
        push('dimension', value, m.index, asciiLower(decodeEscapes(suffix)));
      } else {
        push('number', value, m.index, '', exponent === undefined && !num.includes('.'));
      }
    } else if (ident !== undefined) {
      push(paren ? 'function' : 'ident', decodeEscapes(ident), m.index);
    } else if (all === '(' || all === ')' || all === ',') push(all, '', m.index);
    else if (!all.startsWith('/*')) push('delim', all, m.index);
  }
  push('eof', '', text.length);
  return tokens;
}
