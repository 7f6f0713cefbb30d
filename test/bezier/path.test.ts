import { describe, expect, it } from 'vitest';
import { arcLength } from '../../src/bezier/arc-length';
import { continuity } from '../../src/bezier/continuity';
import { moveKnot, path, setHandle, setMode } from '../../src/bezier/path';
import type { Cubic, Point2 } from '../../src/bezier/types';

const P = (x: number, y: number): Point2 => ({ x, y });
const a = P(0, 0);
const b = P(100, 0);
const c = P(200, 50);
const segs: Cubic<Point2>[] = [
  [a, P(30, 40), P(70, 30), b],
  [b, P(140, -20), P(180, 20), c],
];
const dist = (p: Point2, q: Point2) => Math.hypot(p.x - q.x, p.y - q.y);

describe('path', () => {
  it('keeps free handles as given and reports C0 only', () => {
    const p = path(segs);
    expect(p.modes).toEqual(['free', 'free', 'free']);
    expect(p.segments[1][1]).toEqual(P(140, -20));
    expect(continuity(p)[0].level).toBe('C0');
  });

  it('mirrored knots are C1 (the outgoing handle wins at construction)', () => {
    const p = path(segs, { modes: 'mirrored' });
    expect(p.segments[0][2]).toEqual(P(60, 20));
    const j = continuity(p)[0];
    expect(j.c1).toBe(true);
    expect(j.level === 'C1' || j.level === 'C2').toBe(true);
  });

  it('aligned knots are G1 and keep the incoming handle length', () => {
    const p = path(segs, { modes: 'aligned' });
    const inLen = dist(segs[0][2], b);
    expect(Math.abs(dist(p.segments[0][2], b) - inLen)).toBeLessThanOrEqual(1e-12);
    const j = continuity(p)[0];
    expect(j.g1).toBe(true);
    expect(j.c1).toBe(false);
    expect(j.level).toBe('G1');
  });

  it('setHandle updates the partner by mode, and leaves free partners alone', () => {
    const m = setHandle(path(segs, { modes: 'mirrored' }), 1, 'in', P(90, 10));
    expect(m.segments[0][2]).toEqual(P(90, 10));
    expect(m.segments[1][1]).toEqual(P(110, -10));
    const al = setHandle(path(segs, { modes: 'aligned' }), 1, 'out', P(100, 50));
    const inH = al.segments[0][2];
    expect(Math.abs(inH.x - 100)).toBeLessThanOrEqual(1e-12);
    expect(inH.y).toBeLessThan(0);
    const free = setHandle(path(segs), 1, 'out', P(100, 50));
    expect(free.segments[0][2]).toEqual(P(70, 30));
  });

  it('moveKnot carries both handles; setMode enforces the new mode', () => {
    const p = moveKnot(path(segs), 1, P(110, 10));
    expect(p.segments[0][3]).toEqual(P(110, 10));
    expect(p.segments[1][0]).toEqual(P(110, 10));
    expect(p.segments[0][2]).toEqual(P(80, 40));
    expect(p.segments[1][1]).toEqual(P(150, -10));
    const q = setMode(path(segs), 1, 'mirrored');
    expect(continuity(q)[0].c1).toBe(true);
    expect(path(segs).segments[0][2]).toEqual(P(70, 30));
  });

  it('edits never mutate: a table built before an edit stays valid (pitfall 7: stale caches)', () => {
    const before = path(segs);
    const table = arcLength(before);
    const L = table.length;
    const after = moveKnot(before, 2, P(400, 50));
    expect(before.segments[1][3]).toEqual(c);
    expect(arcLength(before).length).toBe(L);
    expect(table.pointAt(L)).toEqual(c);
    expect(arcLength(after).length).toBeGreaterThan(L + 150);
  });

  it('closed paths join the last segment to the first', () => {
    const loop: Cubic<Point2>[] = [...segs, [c, P(150, 100), P(-30, 60), a]];
    const p = path(loop, { closed: true, modes: 'mirrored' });
    expect(p.modes.length).toBe(3);
    const joins = continuity(p);
    expect(joins.length).toBe(3);
    for (const j of joins) expect(j.c1).toBe(true);
  });

  it('rejects gaps, bad segments, modes and knots', () => {
    expect(() => path([segs[0], [P(101, 0), P(1, 1), P(2, 2), c]])).toThrow(
      /path: segments\[1\]\[0\] must be the end point of segments\[0\]/,
    );
    expect(() => path([])).toThrow(/path: segments must be a non-empty array/);
    expect(() => path([[a, b, c] as never])).toThrow(/at least 4 points/);
    expect(() => path(segs, { modes: 'smooth' as never })).toThrow(RangeError);
    expect(() => path(segs, { modes: ['free'] })).toThrow(/one per knot/);
    expect(() => path(segs, { closed: true })).toThrow(
      /segments\[0\]\[0\] must be the end point of segments\[1\]/,
    );
    expect(() => setHandle(path(segs), 0, 'in', P(0, 0))).toThrow(
      /setHandle: side must be a side knot 0 has/,
    );
    expect(() => setHandle(path(segs), 5, 'in', P(0, 0))).toThrow(
      /setHandle: knot must be an integer in \[0, 2\], got 5/,
    );
    expect(() => moveKnot(path(segs), 1, { x: 0, y: 0, z: 0 } as never)).toThrow(TypeError);
  });
});
