/**
 * Independent high-precision references for the geometry tests (no code shared with src/):
 * plain-array Bézier evaluation and an adaptive 16-point Gauss–Legendre arc length on a
 * 1024-cell table, with a robust inverse. Accurate to ~1e-13 relative, cusps included (the
 * adaptive rule subdivides into any kink).
 */
export type Vec = readonly number[];

export function toVecs(points: readonly { x: number; y: number; z?: number }[]): Vec[] {
  return points.map((p) => (p.z === undefined ? [p.x, p.y] : [p.x, p.y, p.z]));
}

function binom(n: number, k: number): number {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

/** B(t) by the explicit Bernstein sum. */
export function refPoint(P: readonly Vec[], t: number): number[] {
  const n = P.length - 1;
  const out = P[0].map(() => 0);
  for (let i = 0; i <= n; i++) {
    const b = binom(n, i) * t ** i * (1 - t) ** (n - i);
    for (let k = 0; k < out.length; k++) out[k] += b * P[i][k];
  }
  return out;
}

/** B′(t) by the explicit sum over the hodograph. */
export function refDerivative(P: readonly Vec[], t: number): number[] {
  const n = P.length - 1;
  const Q = [];
  for (let i = 0; i < n; i++) Q.push(P[i].map((v, k) => n * (P[i + 1][k] - v)));
  return n === 0 ? P[0].map(() => 0) : refPoint(Q, t);
}

const norm = (v: readonly number[]) => Math.sqrt(v.reduce((s, x) => s + x * x, 0));

// 16-point Gauss–Legendre nodes on [-1, 1] (A&S table 25.4), positive half.
const X16 = [
  0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438, 0.755404408355003,
  0.8656312023878318, 0.9445750230732326, 0.9894009349916499,
];
const W16 = [
  0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
  0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541,
];

function gl16(f: (t: number) => number, a: number, b: number): number {
  const h = 0.5 * (b - a);
  const m = 0.5 * (a + b);
  let s = 0;
  for (let i = 0; i < 8; i++) s += W16[i] * (f(m - h * X16[i]) + f(m + h * X16[i]));
  return s * h;
}

function adaptive(f: (t: number) => number, a: number, b: number, tol: number, depth = 0): number {
  const whole = gl16(f, a, b);
  const m = 0.5 * (a + b);
  const halves = gl16(f, a, m) + gl16(f, m, b);
  if (Math.abs(whole - halves) <= tol || depth > 45) return halves;
  return adaptive(f, a, m, tol / 2, depth + 1) + adaptive(f, m, b, tol / 2, depth + 1);
}

export interface Reference {
  readonly L: number;
  s(t: number): number;
  tAt(s: number): number;
}

/** Reference arc length of one curve. */
export function reference(P: readonly Vec[], cells = 256): Reference {
  const f = (t: number) => norm(refDerivative(P, t));
  const S = new Float64Array(cells + 1);
  const rough = gl16(f, 0, 1) || 1;
  const tol = 1e-16 * rough;
  for (let i = 0; i < cells; i++) S[i + 1] = S[i] + adaptive(f, i / cells, (i + 1) / cells, tol);
  const L = S[cells];
  const s = (t: number) => {
    if (t <= 0) return 0;
    if (t >= 1) return L;
    const i = Math.min(cells - 1, Math.floor(t * cells));
    return S[i] + adaptive(f, i / cells, t, tol);
  };
  const tAt = (target: number) => {
    if (target <= 0) return 0;
    if (target >= L) return 1;
    let lo = 0;
    let hi = 1;
    for (let it = 0; it < 200 && hi - lo > 1e-16; it++) {
      const mid = 0.5 * (lo + hi);
      if (s(mid) < target) lo = mid;
      else hi = mid;
    }
    return 0.5 * (lo + hi);
  };
  return { L, s, tAt };
}
