import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bezierCurvature,
  bezierDerivative,
  bezierNormal,
  bezierTangent,
} from '../../src/bezier/derivative';
import { bezierPoint } from '../../src/bezier/point';
import type { Point3 } from '../../src/bezier/types';
import { collapsed, cusp, gentleS, quarter, turn3d } from './curves';

const coord = fc.double({ min: -100, max: 100, noNaN: true, noDefaultInfinity: true });
const pt3 = fc.record({ x: coord, y: coord, z: coord });
const interior = fc.double({ min: 0.01, max: 0.99, noNaN: true });
const len = (p: { x: number; y: number; z?: number }) => Math.hypot(p.x, p.y, p.z ?? 0);

describe('bezierDerivative', () => {
  it('is the hodograph n(Pᵢ₊₁ − Pᵢ), and matches central differences', () => {
    expect(bezierDerivative(gentleS)).toEqual([
      { x: 300, y: 600 },
      { x: 600, y: -900 },
      { x: 300, y: 600 },
    ]);
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 2, maxLength: 7 }), interior, (pts, t) => {
        const d = bezierPoint(bezierDerivative(pts), t);
        const h = 1e-6;
        const a = bezierPoint(pts, t - h);
        const b = bezierPoint(pts, t + h);
        const fd = { x: (b.x - a.x) / (2 * h), y: (b.y - a.y) / (2 * h), z: (b.z - a.z) / (2 * h) };
        const err = Math.hypot(d.x - fd.x, d.y - fd.y, d.z - fd.z);
        expect(err, `|B′ − finite difference| = ${err}, tol 1e-4`).toBeLessThanOrEqual(1e-4);
      }),
    );
  });

  it('of a single point is the zero curve', () => {
    expect(bezierDerivative([{ x: 3, y: 4 }])).toEqual([{ x: 0, y: 0 }]);
  });
});

describe('bezierTangent (pitfall 1: zero derivative at an end point and cusps)', () => {
  it('is a unit vector along B′ where B′ ≠ 0', () => {
    fc.assert(
      fc.property(fc.array(pt3, { minLength: 2, maxLength: 6 }), interior, (pts, t) => {
        const d = bezierPoint(bezierDerivative(pts), t);
        fc.pre(len(d) > 1e-3);
        const u = bezierTangent(pts, t);
        expect(Math.abs(len(u) - 1)).toBeLessThanOrEqual(1e-14);
        expect(
          Math.abs(u.x - d.x / len(d)) +
            Math.abs(u.y - d.y / len(d)) +
            Math.abs(u.z - d.z / len(d)),
        ).toBeLessThanOrEqual(1e-12);
      }),
    );
  });

  it('at a collapsed handle P0 = P1 points along P2 − P0 (bezier-js returns NaN)', () => {
    const u = bezierTangent(collapsed, 0);
    const m = Math.hypot(100, 100);
    expect(Math.abs(u.x - 100 / m) + Math.abs(u.y - 100 / m)).toBeLessThanOrEqual(1e-15);
    // Collapsed at the far end: the tangent arrives along P3 − P1.
    const rev = [collapsed[3], collapsed[2], collapsed[1], collapsed[0]];
    const w = bezierTangent(rev, 1);
    expect(Math.abs(w.x + 100 / m) + Math.abs(w.y + 100 / m)).toBeLessThanOrEqual(1e-15);
  });

  it('at a cusp is the limit from the right (direction of B″)', () => {
    const u = bezierTangent(cusp, 0.5);
    // B″(½) = 6·((P2 − P1)(½)·2 …): for this curve B″(½) = (0, −600)·… points straight down.
    expect(Number.isNaN(u.x) || Number.isNaN(u.y)).toBe(false);
    const after = bezierTangent(cusp, 0.5 + 1e-6);
    expect(u.x * after.x + u.y * after.y).toBeGreaterThan(0.999999);
  });

  it('of a single repeated point is the x axis', () => {
    const p = { x: 1, y: 2, z: 3 };
    expect(bezierTangent([p, p, p], 0.3)).toEqual({ x: 1, y: 0, z: 0 });
  });
});

describe('bezierNormal', () => {
  it('is the left normal in 2D', () => {
    const t = bezierTangent(gentleS, 0.3);
    expect(bezierNormal(gentleS, 0.3)).toEqual({ x: -t.y, y: t.x });
  });

  it('is the principal normal in 3D: unit, ⟂ tangent, towards the centre of curvature', () => {
    for (const t of [0, 0.2, 0.5, 0.9, 1]) {
      const n = bezierNormal(turn3d, t);
      const u = bezierTangent(turn3d, t);
      expect(Math.abs(len(n) - 1)).toBeLessThanOrEqual(1e-14);
      expect(Math.abs(n.x * u.x + n.y * u.y + n.z * u.z)).toBeLessThanOrEqual(1e-14);
      const a = bezierPoint(bezierDerivative(bezierDerivative(turn3d)), t);
      expect(a.x * n.x + a.y * n.y + a.z * n.z).toBeGreaterThan(0);
    }
  });

  it('is defined on a straight 3D line (bezier-js returns NaN)', () => {
    const line: Point3[] = [
      { x: 0, y: 0, z: 0 },
      { x: 100, y: 0, z: 0 },
      { x: 200, y: 0, z: 0 },
      { x: 300, y: 0, z: 0 },
    ];
    const n = bezierNormal(line, 0.5);
    expect(Math.abs(len(n) - 1)).toBeLessThanOrEqual(1e-15);
    expect(n.x).toBe(0);
  });
});

describe('bezierCurvature', () => {
  it('matches the end-point closed form κ(0) = (2/3)·(P₁−P₀)×(P₂−P₁)/|P₁−P₀|³', () => {
    for (const c of [quarter, gentleS]) {
      const [p0, p1, p2] = c;
      const ax = p1.x - p0.x;
      const ay = p1.y - p0.y;
      const cr = ax * (p2.y - p1.y) - ay * (p2.x - p1.x);
      const expected = ((2 / 3) * cr) / Math.hypot(ax, ay) ** 3;
      const k = bezierCurvature(c, 0);
      expect(Math.abs(k - expected), `κ(0) = ${k}, expected ${expected}`).toBeLessThanOrEqual(
        1e-15,
      );
    }
    // The quarter-circle cubic's curvature stays within 2.2 % of 1/r (0.62 % at the middle).
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      const kr = bezierCurvature(quarter, t) * 100;
      expect(Math.abs(kr - 1), `κ·r = ${kr} at t = ${t}`).toBeLessThanOrEqual(0.022);
    }
  });

  it('is signed in 2D: positive turning left, negative turning right', () => {
    expect(bezierCurvature(quarter, 0.5)).toBeGreaterThan(0);
    const mirrored = quarter.map((p) => ({ x: p.x, y: -p.y }));
    expect(bezierCurvature(mirrored, 0.5)).toBeCloseTo(-bezierCurvature(quarter, 0.5), 15);
  });

  it('matches (x′y″ − y′x″)/|B′|³ for a parabola (closed form 2/(1+4x²)^{3/2})', () => {
    const parabola = [
      { x: -1, y: 1 },
      { x: 0, y: -1 },
      { x: 1, y: 1 },
    ];
    for (const t of [0, 0.3, 0.5, 0.8]) {
      const x = 2 * t - 1;
      const expected = 2 / (1 + 4 * x * x) ** 1.5;
      expect(Math.abs(bezierCurvature(parabola, t) - expected)).toBeLessThanOrEqual(1e-14);
    }
  });

  it('scales as 1/scale (no absolute epsilon)', () => {
    const big = gentleS.map((p) => ({ x: p.x * 1e10, y: p.y * 1e10 }));
    const k = bezierCurvature(gentleS, 0.4);
    expect(Math.abs(bezierCurvature(big, 0.4) * 1e10 - k)).toBeLessThanOrEqual(1e-12 * Math.abs(k));
  });

  it('is ±Infinity at a cusp and never NaN', () => {
    const k = bezierCurvature(cusp, 0.5);
    expect(Math.abs(k)).toBe(Number.POSITIVE_INFINITY);
    expect(Number.isNaN(bezierCurvature(collapsed, 0))).toBe(false);
    const p = { x: 1, y: 1 };
    expect(bezierCurvature([p, p, p, p], 0.5)).toBe(0);
  });

  it('is non-negative in 3D', () => {
    for (const t of [0, 0.5, 1]) expect(bezierCurvature(turn3d, t)).toBeGreaterThan(0);
  });
});
