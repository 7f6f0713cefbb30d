import { describe, expect, it } from 'vitest';
import { CubicBezier } from '../../src/bezier/cubic-bezier-class';
import { bezierLength } from '../../src/bezier/length';
import { bezierPoint } from '../../src/bezier/point';
import { gentleS, turn3d } from './curves';
import { reference, toVecs } from './reference';

describe('CubicBezier', () => {
  const c = new CubicBezier(gentleS[0], gentleS[1], gentleS[2], gentleS[3]);

  it('evaluates, measures and splits with the module functions', () => {
    expect(c.evaluate(0.3)).toEqual(bezierPoint(gentleS, 0.3));
    expect(Math.abs(c.length - bezierLength(gentleS)) / c.length).toBeLessThanOrEqual(1e-8);
    const [l, r] = c.split(0.4);
    expect(l.p3).toEqual(r.p0);
    expect(r.p3).toEqual(gentleS[3]);
    const t = c.tangent(0.5);
    expect(Math.abs(Math.hypot(t.x, t.y) - 1)).toBeLessThanOrEqual(1e-15);
  });

  it('evaluateArc(u) is at fraction u of the length', () => {
    const ref = reference(toVecs(gentleS));
    for (const u of [0, 0.25, 0.5, 0.9, 1]) {
      const p = c.evaluateArc(u);
      const q = bezierPoint(gentleS, ref.tAt(u * ref.L));
      expect(Math.hypot(p.x - q.x, p.y - q.y)).toBeLessThanOrEqual(1e-7 * ref.L);
    }
  });

  it('works in 3D, copies its points, and validates', () => {
    const d = new CubicBezier(turn3d[0], turn3d[1], turn3d[2], turn3d[3]);
    expect(d.p0).not.toBe(turn3d[0]);
    expect(d.evaluate(1)).toEqual(turn3d[3]);
    expect(() => new CubicBezier(gentleS[0], gentleS[1], gentleS[2], turn3d[3] as never)).toThrow(
      TypeError,
    );
    expect(() => c.evaluateArc(2)).toThrow(
      /CubicBezier\.evaluateArc: u must be a number in \[0, 1\], got 2/,
    );
  });
});
