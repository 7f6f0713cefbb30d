/**
 * 10^5 random and mutated strings into parseEasing: it returns an easing or throws a
 * SyntaxError, nothing else, and every input is handled in bounded time (a seeded generator, so
 * a failure is reproducible from the printed index).
 */
import { describe, expect, it } from 'vitest';
import { parseEasing } from '../../src/easing/parse';
import { serializeEasing } from '../../src/easing/serialize';

/** mulberry32: a small seeded PRNG. */
function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const SEEDS = [
  'ease',
  'ease-in-out',
  'step-start',
  'linear',
  'cubic-bezier(0.1, 0.7, 1.0, 0.1)',
  'cubic-bezier(.5, -1e1, +1, calc(2 * (3 - 1)))',
  'steps(4, jump-both)',
  'steps(calc(5 / 2), start)',
  'steps(round(up, 2.1), jump-none)',
  'linear(0, 0.25 75%, 1)',
  'linear(0 0% 50%, 1 50% 100%)',
  'linear(0, calc(1in / 1px), sign(-1%) , 1 calc(100% / 3))',
  'Ease\\2d in-out /* c */',
  'steps(calc(clamp(1, mod(7, 3) * pow(2, 3), hypot(3, 4))), end',
];
const PIECES = [
  '(',
  ')',
  ',',
  ' ',
  '/*',
  '*/',
  '\\',
  '\\65 ',
  '-',
  '+',
  '*',
  '/',
  '.',
  'e',
  'E',
  '%',
  '1',
  '0',
  '.5',
  '1e3',
  '-0',
  'calc(',
  'min(',
  'clamp(',
  'round(',
  'sign(',
  'sin(',
  'pi',
  'infinity',
  'NaN',
  'px',
  'em',
  'deg',
  'ms',
  'vw',
  'steps(',
  'linear(',
  'cubic-bezier(',
  'ease',
  'start',
  'jump-none',
  '"',
  "'",
  '#',
  '@',
  '\u0000',
  '\r\n',
  '\f',
  '\u00e9',
  '\ud800',
  '😀',
  'url(',
  'var(--x)',
  '1e400',
  '9'.repeat(40),
];

describe('parseEasing fuzz', () => {
  it('only ever returns an easing or throws SyntaxError on 10^5 inputs', () => {
    const random = prng(20261213);
    const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)] as T;
    let accepted = 0;
    let longest = 0;
    for (let k = 0; k < 100_000; k++) {
      let text: string;
      const mode = random();
      if (mode < 0.35) {
        // Mutate a valid string: insert, delete or replace a few pieces.
        text = pick(SEEDS);
        const edits = 1 + Math.floor(random() * 4);
        for (let e = 0; e < edits; e++) {
          const at = Math.floor(random() * (text.length + 1));
          const op = random();
          if (op < 0.4) text = text.slice(0, at) + pick(PIECES) + text.slice(at);
          else if (op < 0.7)
            text = text.slice(0, at) + text.slice(at + 1 + Math.floor(random() * 3));
          else text = text.slice(0, at) + pick(PIECES) + text.slice(at + 1);
        }
      } else if (mode < 0.75) {
        // Concatenated grammar pieces.
        const n = Math.floor(random() * 16);
        text = '';
        for (let e = 0; e < n; e++) text += pick(PIECES);
      } else if (mode < 0.98) {
        // Random code units, ASCII-heavy.
        const n = Math.floor(random() * 30);
        text = '';
        for (let e = 0; e < n; e++) {
          text += String.fromCharCode(
            random() < 0.9 ? Math.floor(random() * 128) : Math.floor(random() * 0x10000),
          );
        }
      } else {
        // Deep nesting and long inputs (bounded work: nesting is capped at 100).
        const depth = Math.floor(random() * 3000);
        text = `steps(${'calc('.repeat(depth)}2${')'.repeat(Math.floor(random() * depth))}`;
      }
      longest = Math.max(longest, text.length);
      try {
        const easing = parseEasing(text);
        accepted++;
        expect(typeof easing(0.5), `#${k} ${JSON.stringify(text)}`).toBe('number');
        expect(typeof serializeEasing(easing)).toBe('string');
      } catch (error) {
        if (!(error instanceof SyntaxError)) {
          throw new Error(`#${k} ${JSON.stringify(text)} threw ${String(error)}`);
        }
      }
    }
    expect(accepted).toBeGreaterThan(1000);
    expect(longest).toBeGreaterThan(3000);
  });
});
