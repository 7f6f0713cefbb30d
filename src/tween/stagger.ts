/**
 * Staggered offsets: the n-th of many targets starts a little after the previous one.
 */
import { assertFinite, typeError } from '../internal/assert';

/** Where the stagger starts: the first, the centre, the last, the edges, or an index. */
export type StaggerFrom = 'start' | 'center' | 'end' | 'edges' | number;

export interface StaggerOptions {
  /** The element that starts first (default `'start'`). */
  readonly from?: StaggerFrom;
  /** An offset (ms) added to every delay (default 0). */
  readonly start?: number;
}

/** `(index, count) → offset in ms` for element `index` of `count`. */
export type StaggerFunction = (index: number, count: number) => number;

/**
 * `stagger(each, { from, start })`: element i of n starts at `start + each · d(i)`, where d is
 * its distance (in elements) from the origin: `i` from `'start'`, `n − 1 − i` from `'end'`,
 * `|i − (n − 1)/2|` from `'center'` (halves for an even n), `(n − 1)/2 − |i − (n − 1)/2|`
 * from `'edges'`, `|i − k|` from index k. Use it as a delay (`{ delay: s(i, n) }`) or in
 * `timeline().stagger(…)`. Throws RangeError for a non-finite `each`/`start`, TypeError for a
 * bad `from`.
 */
export function stagger(each: number, options: StaggerOptions = {}): StaggerFunction {
  assertFinite('stagger', 'each', each);
  const start = options.start ?? 0;
  assertFinite('stagger', 'options.start', start);
  const from = options.from ?? 'start';
  if (
    typeof from === 'number'
      ? !Number.isFinite(from)
      : from !== 'start' && from !== 'center' && from !== 'end' && from !== 'edges'
  ) {
    typeError('stagger', 'options.from', '"start", "center", "end", "edges" or an index', from);
  }
  return (index: number, count: number): number => {
    let distance: number;
    const middle = (count - 1) / 2;
    if (from === 'start') distance = index;
    else if (from === 'end') distance = count - 1 - index;
    else if (from === 'center') distance = Math.abs(index - middle);
    else if (from === 'edges') distance = middle - Math.abs(index - middle);
    else distance = Math.abs(index - from);
    return start + each * distance;
  };
}
