import { describe, expect, it } from 'vitest';
import { continuity } from '../../src/bezier/continuity';
import type { BezierPath, Cubic, Point2 } from '../../src/bezier/types';

const P = (x: number, y: number): Point2 => ({ x, y });
const raw = (segments: Cubic<Point2>[], closed = false): BezierPath<Point2> => ({
  segments,
  closed,
  modes: segments.map(() => 'free' as const).concat(closed ? [] : ['free']),
});

describe('continuity', () => {
  it('detects each level from crafted joins', () => {
    const s0: Cubic<Point2> = [P(0, 0), P(1, 1), P(2, 1), P(3, 0)];
    // C2: the second segment continues the same cubic (subdivision of one curve at t = 1 of s0
    // extended): d1 = 3(P3 − P2) = (3, −3), d2 = 6(P3 − 2P2 + P1) = (0, −6).
    const c2: Cubic<Point2> = [P(3, 0), P(4, -1), P(5, -3), P(6, -6)];
    const c1: Cubic<Point2> = [P(3, 0), P(4, -1), P(6, 0), P(7, 1)];
    const g1: Cubic<Point2> = [P(3, 0), P(5, -2), P(6, 0), P(7, 1)];
    const c0: Cubic<Point2> = [P(3, 0), P(4, 1), P(6, 0), P(7, 1)];
    const none: Cubic<Point2> = [P(3.5, 0), P(4, 1), P(6, 0), P(7, 1)];
    expect(continuity(raw([s0, c2]))[0].level).toBe('C2');
    expect(continuity(raw([s0, c1]))[0].level).toBe('C1');
    expect(continuity(raw([s0, g1]))[0].level).toBe('G1');
    expect(continuity(raw([s0, c0]))[0].level).toBe('C0');
    const n = continuity(raw([s0, none]))[0];
    expect(n.level).toBe('none');
    expect(n.c0).toBe(false);
  });

  it('uses the first non-vanishing derivative for G1 at a collapsed handle', () => {
    const s0: Cubic<Point2> = [P(0, 0), P(1, 0), P(2, 0), P(3, 0)];
    const s1: Cubic<Point2> = [P(3, 0), P(3, 0), P(5, 0), P(6, 0)];
    const j = continuity(raw([s0, s1]))[0];
    expect(j.c1).toBe(false);
    expect(j.g1).toBe(true);
  });

  it('is relative to the path scale (the same verdicts at 1e10)', () => {
    const s0: Cubic<Point2> = [P(0, 0), P(1, 1), P(2, 1), P(3, 0)];
    const c1: Cubic<Point2> = [P(3, 0), P(4, -1), P(6, 0), P(7, 1)];
    const big = [s0, c1].map(
      (s) => s.map((p) => P(p.x * 1e10, p.y * 1e10)) as unknown as Cubic<Point2>,
    );
    expect(continuity(raw(big))[0].level).toBe('C1');
  });

  it('includes the closing join of a closed path and rejects non-paths', () => {
    const s0: Cubic<Point2> = [P(0, 0), P(1, 1), P(2, 1), P(3, 0)];
    const s1: Cubic<Point2> = [P(3, 0), P(4, -1), P(-1, -1), P(0, 0)];
    const joins = continuity(raw([s0, s1], true));
    expect(joins.map((j) => j.knot)).toEqual([1, 0]);
    expect(() => continuity([s0] as never)).toThrow(TypeError);
  });
});
