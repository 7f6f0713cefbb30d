import { describe, expect, it } from 'vitest';
import { arcLength } from '../../src/bezier/arc-length';
import type { Point } from '../../src/bezier/types';
import { rng } from './curves';

// 8-point Gauss–Legendre on [−1, 1], positive half (A&S table 25.4).
const X8 = [0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363];
const W8 = [0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];

/** |B′(t)| of a cubic by the explicit Bernstein sum of its hodograph (no code shared with src/). */
function speed(c: readonly Point[], t: number): number {
  const s = 1 - t;
  const a = 3 * s * s;
  const b = 6 * s * t;
  const d = 3 * t * t;
  const dx = a * (c[1].x - c[0].x) + b * (c[2].x - c[1].x) + d * (c[3].x - c[2].x);
  const dy = a * (c[1].y - c[0].y) + b * (c[2].y - c[1].y) + d * (c[3].y - c[2].y);
  const dz =
    a * ((c[1].z ?? 0) - (c[0].z ?? 0)) +
    b * ((c[2].z ?? 0) - (c[1].z ?? 0)) +
    d * ((c[3].z ?? 0) - (c[2].z ?? 0));
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

function gl8(c: readonly Point[], a: number, b: number): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  let sum = 0;
  for (let i = 0; i < 4; i++) sum += W8[i] * (speed(c, m - h * X8[i]) + speed(c, m + h * X8[i]));
  return sum * h;
}

/**
 * ∫ₐᵇ |B′| by adaptive 8-point Gauss–Legendre (whole against halves) to `tol` absolute, at most
 * 40 halvings deep (a near-cusp's kink is resolved by halving into it; the depth bounds the work).
 */
function integral(
  c: readonly Point[],
  a: number,
  b: number,
  whole: number,
  tol: number,
  depth = 0,
): number {
  const m = 0.5 * (a + b);
  const left = gl8(c, a, m);
  const right = gl8(c, m, b);
  if (Math.abs(left + right - whole) <= tol || depth >= 40) return left + right;
  return (
    integral(c, a, m, left, 0.5 * tol, depth + 1) + integral(c, m, b, right, 0.5 * tol, depth + 1)
  );
}

/**
 * Worst |s(tAt(uL)) − uL| / L over 257 uniform u, with s(t) accumulated by the adaptive rule
 * between consecutive parameters (each piece to 1e-14 of a first estimate of L).
 */
function sweepError(c: Point[]): number {
  const table = arcLength(c);
  let rough = 0;
  for (let k = 0; k < 16; k++) rough += gl8(c, k / 16, (k + 1) / 16);
  const tol = 1e-14 * rough;
  const M = 256;
  const ts: number[] = [];
  for (let i = 0; i <= M; i++) ts.push(table.tAt((i / M) * table.length));
  const s: number[] = [0];
  for (let i = 1; i <= M; i++) {
    const a = ts[i - 1];
    const b = ts[i];
    s.push(s[i - 1] + (b > a ? integral(c, a, b, gl8(c, a, b), tol) : 0));
  }
  const L = s[M] + (ts[M] < 1 ? integral(c, ts[M], 1, gl8(c, ts[M], 1), tol) : 0);
  let worst = 0;
  for (let i = 0; i <= M; i++) worst = Math.max(worst, Math.abs(s[i] - (i / M) * L));
  return worst / L;
}

describe('arcLength on a seeded sweep of random cubics (default accuracy)', () => {
  it('2400 random 2D and 3D cubics (plain, near-cusps, collapsed handles) stay within 1e-8·L', () => {
    // The families of the scratch sweeps (scratch/arc4/sweep.ts): 2D cubics whose speed keeps
    // clear of zero take the grid (`gridInterval`), the others and every 3D cubic the halving.
    const rnd = rng(20261213);
    const coord = () => Math.round((rnd() * 200 - 100) * 1000) / 1000;
    let worst = 0;
    let where = '';
    for (let k = 0; k < 2400; k++) {
      const d3 = k % 4 === 3;
      const p = (): Point =>
        d3 ? { x: coord(), y: coord(), z: coord() } : { x: coord(), y: coord() };
      const c = [p(), p(), p(), p()];
      const kind = (k >> 2) % 4;
      if (kind === 1) {
        // Near-cusp: the inner points swapped onto the ends, off by e ∈ [1e-7, 1e-1].
        const e = 10 ** (-1 - 6 * rnd());
        c[1] = { ...c[3], x: c[3].x + e * coord() };
        c[2] = { ...c[0], x: c[0].x + e * coord() };
      } else if (kind === 2) {
        if (rnd() < 0.5) c[1] = { ...c[0] };
        else c[2] = { ...c[3] };
      }
      const err = sweepError(c);
      if (err > worst) {
        worst = err;
        where = `cubic ${k} ${JSON.stringify(c)}`;
      }
    }
    expect(worst, `worst along-path error / L ${worst} (${where}) > tol 1e-8`).toBeLessThanOrEqual(
      1e-8,
    );
  });
});
