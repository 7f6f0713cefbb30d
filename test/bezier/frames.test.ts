import { describe, expect, it } from 'vitest';
import { frames } from '../../src/bezier/frames';
import type { Point3 } from '../../src/bezier/types';
import { turn3d } from './curves';
import { refDerivative, toVecs } from './reference';

type V = [number, number, number];
const dot = (a: Point3 | V, b: Point3 | V) => {
  const [ax, ay, az] = Array.isArray(a) ? a : [a.x, a.y, a.z];
  const [bx, by, bz] = Array.isArray(b) ? b : [b.x, b.y, b.z];
  return ax * bx + ay * by + az * bz;
};
const unit = (v: number[]): V => {
  const m = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / m, v[1] / m, v[2] / m];
};
const deg = (c: number) => (Math.acos(Math.min(1, Math.max(-1, c))) * 180) / Math.PI;

/** Second derivative by the explicit sum (independent of src/). */
function second(P: readonly number[][], t: number): number[] {
  const n = P.length - 1;
  const Q = P.slice(0, n).map((p, i) => p.map((v, k) => n * (P[i + 1][k] - v)));
  return refDerivative(Q, t);
}

/**
 * Independent reference RMF: the defining ODE dr/dt = −(r·T′(t))·T(t), with
 * T′ = (B″ − (B″·T)T)/|B′|, integrated by classical RK4 in 1000 steps of t per target interval
 * (fourth order; error far below 1e-9 rad here).
 */
function referenceNormals(P: readonly number[][], r0: V, ts: readonly number[]): V[] {
  const rhs = (t: number, r: number[]): number[] => {
    const d1 = refDerivative(P, t);
    const sp = Math.hypot(d1[0], d1[1], d1[2]);
    const T = d1.map((v) => v / sp);
    const d2 = second(P, t);
    const a = d2[0] * T[0] + d2[1] * T[1] + d2[2] * T[2];
    const Tp = d2.map((v, k) => (v - a * T[k]) / sp);
    const c = r[0] * Tp[0] + r[1] * Tp[1] + r[2] * Tp[2];
    return T.map((v) => -c * v);
  };
  const out: V[] = [];
  let r: number[] = [...r0];
  let t = ts[0];
  out.push(unit(r));
  for (let j = 1; j < ts.length; j++) {
    const steps = 1000;
    const h = (ts[j] - t) / steps;
    for (let k = 0; k < steps; k++) {
      const k1 = rhs(t, r);
      const k2 = rhs(
        t + h / 2,
        r.map((v, i) => v + (h / 2) * k1[i]),
      );
      const k3 = rhs(
        t + h / 2,
        r.map((v, i) => v + (h / 2) * k2[i]),
      );
      const k4 = rhs(
        t + h,
        r.map((v, i) => v + h * k3[i]),
      );
      r = r.map((v, i) => v + (h / 6) * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]));
      t += h;
    }
    t = ts[j];
    out.push(unit(r));
  }
  return out;
}

describe('frames (3D rotation-minimizing)', () => {
  it('turning error ≤ 1e-4° at 20 frames per segment against a fine reference', () => {
    const fr = frames(turn3d, { count: 21 });
    const ts = fr.samples.map((f) => fr.arc.tAt(f.s));
    const n0 = fr.samples[0].normal;
    const ref = referenceNormals(toVecs(turn3d) as number[][], [n0.x, n0.y, n0.z], ts);
    let worst = 0;
    fr.samples.forEach((f, i) => {
      worst = Math.max(worst, deg(dot(f.normal, ref[i])));
    });
    expect(worst, `worst normal error ${worst}° > 1e-4°`).toBeLessThanOrEqual(1e-4);
  });

  it('every frame is orthonormal and right-handed', () => {
    const fr = frames(turn3d);
    for (const f of fr.samples) {
      const b = f.binormal;
      for (const [v, w, e] of [
        [f.tangent, f.tangent, 1],
        [f.normal, f.normal, 1],
        [b, b, 1],
        [f.tangent, f.normal, 0],
        [f.tangent, b, 0],
        [f.normal, b, 0],
      ] as const) {
        const d = dot(v, w);
        expect(Math.abs(d - e), `dot ${d}, expected ${e}, tol 1e-12`).toBeLessThanOrEqual(1e-12);
      }
    }
  });

  it('keeps a constant normal on a straight line (no Frenet singularity)', () => {
    const line: Point3[] = [
      { x: 0, y: 0, z: 0 },
      { x: 10, y: 0, z: 0 },
      { x: 20, y: 0, z: 0 },
      { x: 30, y: 0, z: 0 },
    ];
    const fr = frames(line, { count: 7 });
    for (const f of fr.samples) expect(f.normal).toEqual({ x: 0, y: 1, z: 0 });
  });

  it('does not flip at an inflection (a planar S in 3D)', () => {
    const s: Point3[] = [
      { x: 0, y: 0, z: 0 },
      { x: 100, y: 0, z: 200 },
      { x: 300, y: 0, z: -100 },
      { x: 400, y: 0, z: 100 },
    ];
    const fr = frames(s, { count: 200 });
    for (let i = 1; i < fr.samples.length; i++) {
      const d = dot(fr.samples[i].normal, fr.samples[i - 1].normal);
      expect(d, `consecutive normals dot ${d} < 0.999`).toBeGreaterThan(0.999);
    }
    // The curve lies in the xz plane: the RMF normal stays the plane's normal (y).
    for (const f of fr.samples) expect(Math.abs(f.normal.y - 1)).toBeLessThanOrEqual(1e-12);
  });

  it('is defined when the first tangent is parallel to up, and stays continuous', () => {
    const vertical: Point3[] = [
      { x: 0, y: 0, z: 0 },
      { x: 0, y: 100, z: 0 },
      { x: 50, y: 150, z: 0 },
      { x: 100, y: 150, z: 20 },
    ];
    const fr = frames(vertical, { count: 100, up: { x: 0, y: 1, z: 0 } });
    for (const f of fr.samples) {
      expect(Number.isFinite(f.normal.x + f.normal.y + f.normal.z)).toBe(true);
    }
    for (let i = 1; i < fr.samples.length; i++) {
      expect(dot(fr.samples[i].normal, fr.samples[i - 1].normal)).toBeGreaterThan(0.99);
    }
  });

  it('closes the twist of a closed loop (last frame equals the first)', () => {
    // A non-planar closed loop: two cubics forming a twisted ring.
    const a = { x: 100, y: 0, z: 0 };
    const b = { x: -100, y: 0, z: 0 };
    const path = {
      segments: [
        [a, { x: 100, y: 130, z: 80 }, { x: -100, y: 130, z: -80 }, b],
        [b, { x: -100, y: -130, z: 80 }, { x: 100, y: -130, z: -80 }, a],
      ] as const,
      closed: true,
      modes: ['mirrored', 'mirrored'] as const,
    };
    const fr = frames(path, { count: 401 });
    const first = fr.samples[0];
    const last = fr.samples[fr.samples.length - 1];
    expect(deg(dot(first.normal, last.normal))).toBeLessThanOrEqual(1e-9);
    for (let i = 1; i < fr.samples.length; i++) {
      expect(dot(fr.samples[i].normal, fr.samples[i - 1].normal)).toBeGreaterThan(0.99);
    }
  });

  it('applies a constant roll and a per-knot roll', () => {
    const base = frames(turn3d, { count: 11 });
    const rolled = frames(turn3d, { count: 11, roll: Math.PI / 2 });
    base.samples.forEach((f, i) => {
      // Rolling the normal by +90° about the tangent turns it into the binormal.
      const r = rolled.samples[i].normal;
      expect(Math.abs(dot(r, f.binormal) - 1)).toBeLessThanOrEqual(1e-12);
    });
    const ramp = frames(turn3d, { count: 11, roll: [0, Math.PI] });
    const mid = ramp.samples[5];
    const angle = deg(dot(mid.normal, base.samples[5].normal));
    expect(Math.abs(angle - 90), `roll at the middle ${angle}°, expected 90°`).toBeLessThanOrEqual(
      1e-6,
    );
  });

  it('frameAt matches the samples and interpolates orthonormally between them', () => {
    const fr = frames(turn3d, { count: 41 });
    const out = {
      s: 0,
      point: { x: 0, y: 0, z: 0 },
      tangent: { x: 0, y: 0, z: 0 },
      normal: { x: 0, y: 0, z: 0 },
      binormal: { x: 0, y: 0, z: 0 },
    };
    for (const f of fr.samples) {
      const g = fr.frameAt(f.s, out);
      expect(g).toBe(out);
      expect(deg(dot(g.normal, f.normal))).toBeLessThanOrEqual(1e-6);
    }
    const fine = frames(turn3d, { count: 4001 });
    for (let k = 0; k < 50; k++) {
      const s = ((k + 0.5) / 50) * fr.length;
      const g = fr.frameAt(s);
      const h = fine.frameAt(s);
      expect(Math.abs(dot(g.normal, g.tangent))).toBeLessThanOrEqual(1e-12);
      expect(deg(dot(g.normal, h.normal)), 'interpolated vs fine normal').toBeLessThanOrEqual(0.05);
    }
  });

  it('rejects bad options', () => {
    expect(() => frames(turn3d, { count: 1 })).toThrow(
      /frames: options\.count must be an integer ≥ 2, got 1/,
    );
    expect(() => frames(turn3d, { spacing: -1 })).toThrow(RangeError);
    expect(() => frames(turn3d, { count: 3, spacing: 1 })).toThrow(TypeError);
    expect(() => frames(turn3d, { roll: [1, 2, 3] })).toThrow(/one per knot/);
    expect(() => frames(turn3d, { up: { x: 0, y: 1 } as never })).toThrow(TypeError);
  });
});

describe('frames (2D)', () => {
  it('is the tangent and its left normal', () => {
    const fr = frames([
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 100 },
    ]);
    for (const f of fr.samples) {
      expect(f.normal.x).toBe(-f.tangent.y);
      expect(f.normal.y).toBe(f.tangent.x);
      expect(f.binormal).toBeUndefined();
    }
    expect(fr.samples[0].tangent).toEqual({ x: 1, y: 0 });
    expect(fr.samples[0].normal).toEqual({ x: -0, y: 1 });
  });
});
