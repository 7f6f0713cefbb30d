/**
 * The speed |B′(t)| of one flat segment and the parameters where it is stationary.
 */
import { bernsteinRoots, cubicRoots01 } from '../internal/roots';

const roots: number[] = [];

import type { Flat } from './flat';
import { bernsteinProduct, evalFlat, zeros } from './kernel';

const tmp = /*#__PURE__*/ zeros(3);

/** |B′(t)| from a hodograph of degree m stored at h[off …]. */
export function speedAt(h: number[], off: number, m: number, t: number): number {
  if (m === 2) {
    const s = 1 - t;
    const a = s * s;
    const b = 2 * s * t;
    const c = t * t;
    const x = a * h[off] + b * h[off + 3] + c * h[off + 6];
    const y = a * h[off + 1] + b * h[off + 4] + c * h[off + 7];
    const z = a * h[off + 2] + b * h[off + 5] + c * h[off + 8];
    return Math.sqrt(x * x + y * y + z * z);
  }
  evalFlat(h, off, m, t, tmp);
  return Math.sqrt(tmp[0] * tmp[0] + tmp[1] * tmp[1] + tmp[2] * tmp[2]);
}

/**
 * Piece boundaries of segment i: 0, every t in (0, 1) where d|B′|²/dt = 2·B′·B″ = 0 (speed minima
 * such as cusps and collapsed handles, and maxima), and 1. Quadrature is smooth inside each piece.
 */
export function speedBreaks(f: Flat, i: number): number[] {
  const n = f.deg[i];
  const out = [0];
  if (n === 3) {
    // Cubic: B′·B″ has Bernstein coefficients (Q the hodograph, R = 2ΔQ the second one)
    // Q₀·R₀, (2Q₁·R₀ + Q₀·R₁)/3, (Q₂·R₀ + 2Q₁·R₁)/3, Q₂·R₁.
    const h = f.hod;
    const o = f.hoff[i];
    const r = f.hod2;
    const p = f.h2off[i];
    const q0r0 = h[o] * r[p] + h[o + 1] * r[p + 1] + h[o + 2] * r[p + 2];
    const q0r1 = h[o] * r[p + 3] + h[o + 1] * r[p + 4] + h[o + 2] * r[p + 5];
    const q1r0 = h[o + 3] * r[p] + h[o + 4] * r[p + 1] + h[o + 5] * r[p + 2];
    const q1r1 = h[o + 3] * r[p + 3] + h[o + 4] * r[p + 4] + h[o + 5] * r[p + 5];
    const q2r0 = h[o + 6] * r[p] + h[o + 7] * r[p + 1] + h[o + 8] * r[p + 2];
    const q2r1 = h[o + 6] * r[p + 3] + h[o + 7] * r[p + 4] + h[o + 8] * r[p + 5];
    cubicRoots01(q0r0, (2 * q1r0 + q0r1) / 3, (q2r0 + 2 * q1r1) / 3, q2r1, roots);
    for (const t of roots) if (t > 1e-12 && t < 1 - 1e-12) out.push(t);
    roots.length = 0;
  } else if (n >= 2) {
    const ho = f.hoff[i];
    const h2o = f.h2off[i];
    let dot: number[] | undefined;
    for (let k = 0; k < 3; k++) {
      const a: number[] = [];
      const b: number[] = [];
      for (let j = 0; j < n; j++) a.push(f.hod[ho + 3 * j + k]);
      for (let j = 0; j < n - 1; j++) b.push(f.hod2[h2o + 3 * j + k]);
      const p = bernsteinProduct(a, b);
      if (dot === undefined) dot = p;
      else for (let j = 0; j < p.length; j++) dot[j] += p[j];
    }
    if (dot !== undefined) {
      for (const r of bernsteinRoots(dot)) if (r > 1e-12 && r < 1 - 1e-12) out.push(r);
    }
  }
  out.push(1);
  return out;
}
