import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Point } from '../../src/bezier/types';
import { projectileArc } from '../../src/tween/projectile';

type V = { x: number; y: number; z?: number };
const quad = (c: readonly [V, V, V], t: number): V => {
  const u = 1 - t;
  const at = (k: 'x' | 'y' | 'z'): number =>
    u * u * (c[0][k] ?? 0) + 2 * u * t * (c[1][k] ?? 0) + t * t * (c[2][k] ?? 0);
  return c[0].z === undefined ? { x: at('x'), y: at('y') } : { x: at('x'), y: at('y'), z: at('z') };
};
const close = (a: number, b: number, tol: number, what: string): void => {
  expect(Math.abs(a - b), `${what}: ${a} vs ${b}, tolerance ${tol}`).toBeLessThanOrEqual(tol);
};

describe('projectileArc, apex form', () => {
  it('passes through from, to and the apex, and the apex is the top', () => {
    const from = { x: 0, y: 0 };
    const to = { x: 10, y: 2 };
    const arc = projectileArc(from, to, { apex: 5 });
    if (!arc) throw new Error('no arc');
    expect(arc.curve[0]).toBe(from);
    expect(arc.curve[2]).toBe(to);
    expect(quad(arc.curve, 0)).toEqual(from);
    expect(quad(arc.curve, 1)).toEqual(to);
    close(arc.apex.y, 5, 1e-14, 'apex height');
    const atApex = quad(arc.curve, arc.apexT);
    close(atApex.x, arc.apex.x, 1e-14, 'apex x');
    close(atApex.y, arc.apex.y, 1e-14, 'apex y');
    expect(arc.apexT).toBeGreaterThan(0);
    expect(arc.apexT).toBeLessThan(1);
    for (let k = 0; k <= 1000; k++)
      expect(quad(arc.curve, k / 1000).y).toBeLessThanOrEqual(5 + 1e-12);
    expect(arc.duration).toBeUndefined();
  });

  it('holds for random ends and apex heights (property)', () => {
    const coord = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(
        coord,
        coord,
        coord,
        coord,
        fc.double({ min: 0, max: 50, noNaN: true }),
        (x0, y0, x1, y1, extra) => {
          const H = Math.max(y0, y1) + extra;
          const arc = projectileArc({ x: x0, y: y0 }, { x: x1, y: y1 }, { apex: H });
          if (!arc) throw new Error('no arc');
          close(
            arc.apex.y,
            H,
            1e-12 * (1 + Math.abs(H) + Math.abs(y0) + Math.abs(y1)),
            'apex height',
          );
          expect(arc.apexT).toBeGreaterThanOrEqual(0);
          expect(arc.apexT).toBeLessThanOrEqual(1);
          // Horizontal motion is uniform in t: the control point sits at the horizontal midpoint.
          close(
            arc.curve[1].x,
            (x0 + x1) / 2,
            1e-12 * (1 + Math.abs(x0) + Math.abs(x1)),
            'control x',
          );
        },
      ),
      { numRuns: 300 },
    );
  });

  it('with gravity, t is physical time: matches p0 + v·τ + ½·g·τ²', () => {
    const g = 9.81;
    const arc = projectileArc({ x: 0, y: 1 }, { x: 20, y: 0 }, { apex: 6, gravity: g });
    if (!arc?.duration || !arc.velocity) throw new Error('no duration');
    const T = arc.duration / 1000;
    for (let k = 0; k <= 20; k++) {
      const tau = (k / 20) * T;
      const p = quad(arc.curve, k / 20);
      close(p.x, arc.velocity.x * tau, 1e-12, `x at τ=${tau}`);
      close(p.y, 1 + arc.velocity.y * tau - 0.5 * g * tau * tau, 1e-12, `y at τ=${tau}`);
    }
    // Time to the top is v_y / g.
    close(arc.apexT * T, arc.velocity.y / g, 1e-12, 'time of apex');
  });

  it('works in 3D along any up and rejects an apex below an end', () => {
    const up = { x: 0, y: 0, z: 2 };
    const arc = projectileArc({ x: 0, y: 0, z: 0 }, { x: 3, y: 4, z: 1 }, { apex: 7, up });
    if (!arc) throw new Error('no arc');
    close(arc.apex.z, 7, 1e-14, 'apex z');
    close(arc.curve[1].x, 1.5, 1e-15, 'control x');
    close(arc.curve[1].y, 2, 1e-15, 'control y');
    expect(() => projectileArc({ x: 0, y: 0 }, { x: 1, y: 3 }, { apex: 2 })).toThrow(
      /projectileArc: options.apex must be a height ≥ 3 \(the higher end\), got 2/,
    );
    expect(() =>
      projectileArc({ x: 0, y: 0 }, { x: 1, y: 0, z: 0 } as unknown as Point, { apex: 2 }),
    ).toThrow(TypeError);
    expect(() =>
      projectileArc({ x: 0, y: 0 }, { x: 1, y: 0 }, { apex: 2, up: { x: 0, y: 0 } }),
    ).toThrow(/options.up must be a non-zero vector/);
  });
});

describe('projectileArc, velocity form', () => {
  it('launches at the given speed and lands on the target, high and low', () => {
    const g = 9.81;
    const s = 15;
    const from = { x: 0, y: 0, z: 0 };
    const to = { x: 12, y: 3, z: -5 };
    const high = projectileArc(from, to, { velocity: s, gravity: g });
    const low = projectileArc(from, to, { velocity: s, gravity: g, arc: 'low' });
    if (!high?.velocity || !low?.velocity || !high.duration || !low.duration)
      throw new Error('unreachable');
    for (const arc of [high, low]) {
      const v = arc.velocity as { x: number; y: number; z: number };
      close(Math.hypot(v.x, v.y, v.z), s, 1e-12, 'launch speed');
      const T = (arc.duration as number) / 1000;
      close(v.x * T, 12, 1e-12, 'landing x');
      close(v.y * T - 0.5 * g * T * T, 3, 1e-12, 'landing y');
      close(v.z * T, -5, 1e-12, 'landing z');
      close(quad(arc.curve, arc.apexT).y, arc.apex.y, 1e-14, 'apex on curve');
    }
    expect(high.duration).toBeGreaterThan(low.duration);
    expect(high.apex.y).toBeGreaterThan(low.apex.y);
  });

  it('reaches exactly s²/g on flat ground and no further', () => {
    const s = 10;
    const g = 10;
    const edge = projectileArc(
      { x: 0, y: 0 },
      { x: (s * s) / g, y: 0 },
      { velocity: s, gravity: g },
    );
    if (!edge?.velocity) throw new Error('edge unreachable');
    close(
      Math.atan2(edge.velocity.y, edge.velocity.x),
      Math.PI / 4,
      1e-7,
      'launch angle at maximum range',
    );
    expect(
      projectileArc({ x: 0, y: 0 }, { x: (s * s) / g + 1e-6, y: 0 }, { velocity: s, gravity: g }),
    ).toBeUndefined();
    expect(
      projectileArc({ x: 1, y: 1 }, { x: 1, y: 1 }, { velocity: s, gravity: g }),
    ).toBeUndefined();
    expect(() =>
      projectileArc({ x: 0, y: 0 }, { x: 1, y: 0 }, { velocity: 0, gravity: g }),
    ).toThrow(/options.velocity must be a finite speed > 0/);
    expect(() =>
      projectileArc({ x: 0, y: 0 }, { x: 1, y: 0 }, { velocity: 1, gravity: -1 }),
    ).toThrow(/options.gravity must be a finite number > 0, got -1/);
  });
});
