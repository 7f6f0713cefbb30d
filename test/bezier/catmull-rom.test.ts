import { describe, expect, it } from 'vitest';
import { arcLength } from '../../src/bezier/arc-length';
import { catmullRom } from '../../src/bezier/catmull-rom';
import { continuity } from '../../src/bezier/continuity';
import { bezierPoint } from '../../src/bezier/point';
import type { Point2, Point3 } from '../../src/bezier/types';
import { road } from './curves';
import { reference, toVecs } from './reference';

const pts2: Point2[] = [
  { x: 0, y: 0 },
  { x: 100, y: 40 },
  { x: 160, y: 160 },
  { x: 60, y: 200 },
  { x: -20, y: 120 },
];

describe('catmullRom', () => {
  it('passes through every point, one segment per pair', () => {
    for (const alpha of [0, 0.5, 1]) {
      const p = catmullRom(pts2, { alpha });
      expect(p.segments.length).toBe(4);
      p.segments.forEach((s, i) => {
        expect(s[0]).toEqual(pts2[i]);
        expect(s[3]).toEqual(pts2[i + 1]);
      });
    }
  });

  it('uniform (α = 0) has the classic handles P₁ + (P₂ − P₀)/6 and is C1', () => {
    const p = catmullRom(pts2, { alpha: 0 });
    const b1 = p.segments[1][1];
    expect(Math.abs(b1.x - (100 + (160 - 0) / 6))).toBeLessThanOrEqual(1e-13);
    expect(Math.abs(b1.y - (40 + (160 - 0) / 6))).toBeLessThanOrEqual(1e-13);
    for (const j of continuity(p)) expect(j.c1).toBe(true);
  });

  it('centripetal and chordal are G1 at every knot', () => {
    for (const alpha of [0.5, 1]) {
      for (const j of continuity(catmullRom(pts2, { alpha })))
        expect(j.g1, `knot ${j.knot}`).toBe(true);
    }
  });

  it('closed: wraps around, G1 everywhere including the closing knot', () => {
    const p = catmullRom(pts2, { closed: true });
    expect(p.closed).toBe(true);
    expect(p.segments.length).toBe(5);
    expect(p.segments[4][3]).toBe(p.segments[0][0]);
    const joins = continuity(p);
    expect(joins.length).toBe(5);
    for (const j of joins) expect(j.g1).toBe(true);
  });

  it('handles repeated points without NaN', () => {
    const rep = [pts2[0], pts2[1], pts2[1], pts2[2], pts2[2], pts2[3]];
    const p = catmullRom(rep);
    for (const s of p.segments) for (const q of s) expect(Number.isFinite(q.x + q.y)).toBe(true);
    expect(p.segments[1].every((q) => q.x === 100 && q.y === 40)).toBe(true);
  });

  it('is scale-invariant: 1e-10-sized input scaled by 1e10 gives the same shape (pitfall 6)', () => {
    const tiny: Point3[] = [
      { x: 0, y: 0, z: 0 },
      { x: 1e-10, y: 0, z: 0 },
      { x: 3e-10, y: 2e-10, z: 0 },
      { x: 4e-10, y: 0, z: 0 },
    ];
    const big = tiny.map((p) => ({ x: p.x * 1e10, y: p.y * 1e10, z: p.z * 1e10 }));
    const a = catmullRom(tiny);
    const b = catmullRom(big);
    a.segments.forEach((s, i) => {
      for (const t of [0.2, 0.4, 0.7]) {
        const p = bezierPoint(s, t);
        const q = bezierPoint(b.segments[i], t);
        const d = Math.hypot(p.x * 1e10 - q.x, p.y * 1e10 - q.y);
        expect(d, `|scaled tiny − big| = ${d}`).toBeLessThanOrEqual(1e-12);
      }
    });
  });

  it('rejects bad input', () => {
    expect(() => catmullRom([pts2[0]])).toThrow(
      /catmullRom: points must be an array of at least 2 points/,
    );
    expect(() => catmullRom(pts2, { alpha: 2 })).toThrow(
      /catmullRom: options\.alpha must be a number in \[0, 1\], got 2/,
    );
    expect(() => catmullRom([pts2[0], pts2[1]], { closed: true })).toThrow(RangeError);
  });
});

describe('arcLength on a 50-point centripetal Catmull-Rom road', () => {
  const p = catmullRom<Point3>(road(), { alpha: 0.5 });
  const refs = p.segments.map((s) => reference(toVecs(s), 16));
  const starts = [0];
  for (const r of refs) starts.push(starts[starts.length - 1] + r.L);
  const Lref = starts[starts.length - 1];
  const sRef = (g: number) => {
    const i = Math.min(Math.floor(g), refs.length - 1);
    return starts[i] + refs[i].s(g - i);
  };
  const table = arcLength(p);

  it('total length within 1e-8 relative (three.js 200-sample polyline: −9.2e-4)', () => {
    expect(Math.abs(table.length - Lref) / Lref).toBeLessThanOrEqual(1e-8);
  });

  it('along-path error ≤ 1e-7·L and wobble over 600 steps ≤ 0.01 % (three.js: 2.45 units, 43 %)', () => {
    let worst = 0;
    for (let k = 0; k <= 3000; k++) {
      const u = k / 3000;
      worst = Math.max(worst, Math.abs(sRef(table.tAt(u * table.length)) - u * Lref));
    }
    expect(worst, `worst along-path error ${worst}, tol ${1e-7 * Lref}`).toBeLessThanOrEqual(
      1e-7 * Lref,
    );
    let prev = 0;
    let wobble = 0;
    for (let k = 1; k <= 600; k++) {
      const s = sRef(table.tAt((k / 600) * table.length));
      wobble = Math.max(wobble, Math.abs((s - prev) / (Lref / 600) - 1));
      prev = s;
    }
    expect(wobble, `wobble ${wobble}`).toBeLessThanOrEqual(1e-4);
  });
});
