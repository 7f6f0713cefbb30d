import { describe, expect, it } from 'vitest';
import { stagger } from '../../src/tween/stagger';

describe('stagger', () => {
  const offsets = (fn: (i: number, n: number) => number, n: number) =>
    Array.from({ length: n }, (_, i) => fn(i, n));
  it('from start, end, center, edges and an index', () => {
    expect(offsets(stagger(100), 4)).toEqual([0, 100, 200, 300]);
    expect(offsets(stagger(100, { from: 'end' }), 4)).toEqual([300, 200, 100, 0]);
    expect(offsets(stagger(100, { from: 'center' }), 5)).toEqual([200, 100, 0, 100, 200]);
    expect(offsets(stagger(100, { from: 'center' }), 4)).toEqual([150, 50, 50, 150]);
    expect(offsets(stagger(100, { from: 'edges' }), 5)).toEqual([0, 100, 200, 100, 0]);
    expect(offsets(stagger(10, { from: 1, start: 5 }), 4)).toEqual([15, 5, 15, 25]);
  });
  it('validates', () => {
    expect(() => stagger(Number.NaN)).toThrow(RangeError);
    expect(() => stagger(1, { from: 'middle' as never })).toThrow(TypeError);
  });
});
