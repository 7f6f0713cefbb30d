/**
 * Independent high-precision references for the geometry tests (no code shared with src/):
 * plain-array Bézier evaluation and an adaptive 16-point Gauss–Legendre arc length on a
 * 256-cell table (graded towards the speed minima), with a robust inverse. Accurate to ~1e-13 relative, cusps included (the
 * adaptive rule subdivides into any kink). The length is computed on a copy scaled by a power of
 * two (exact) to unit size, so squared speeds never underflow (subnormal coordinates) or overflow;
 * the adaptive rule stops at the rounding floor, and a call budget turns a pathological input
 * into a thrown error instead of a hang.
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

/** |whole − halves| below this fraction of the value is rounding: another split cannot help. */
const ROUNDING = 2e-16;
/** Adaptive calls allowed per integral (one table cell or one s(t) query). */
const BUDGET = 200_000;

function adaptive(
  f: (t: number) => number,
  a: number,
  b: number,
  tol: number,
  count: { calls: number },
  depth = 0,
): number {
  if (++count.calls > BUDGET) throw new Error('reference: arc length did not converge (budget)');
  const whole = gl16(f, a, b);
  const m = 0.5 * (a + b);
  const halves = gl16(f, a, m) + gl16(f, m, b);
  const diff = Math.abs(whole - halves);
  if (diff <= tol || diff <= ROUNDING * Math.abs(halves) || depth > 45) return halves;
  return (
    adaptive(f, a, m, tol / 2, count, depth + 1) + adaptive(f, m, b, tol / 2, count, depth + 1)
  );
}

/** ∫ₐᵇ f to `tol`, with a fresh call budget. */
function integrate(f: (t: number) => number, a: number, b: number, tol: number): number {
  return adaptive(f, a, b, tol, { calls: 0 });
}

/** 2^-k in two factors (a single 2^±1074 overflows) taking the largest |coordinate| near 1. */
function unitScale(P: readonly Vec[]): [number, number] {
  let big = 0;
  for (const p of P) for (const v of p) big = Math.max(big, Math.abs(v));
  if (!(big > 0) || !Number.isFinite(big)) return [1, 1];
  const k = Math.round(Math.log2(big));
  const h = Math.trunc(k / 2);
  return [2 ** -h, 2 ** (h - k)];
}

export interface Reference {
  readonly L: number;
  s(t: number): number;
  tAt(s: number): number;
}

/** Local minima of f on (0, 1): a dense scan, each bracket refined by golden-section search. */
function minima(f: (t: number) => number, samples = 4096): number[] {
  const out: number[] = [];
  const v = (i: number) => f(i / samples);
  let prev = v(0);
  let cur = v(1);
  for (let i = 1; i < samples; i++) {
    const next = v(i + 1);
    if (cur <= prev && cur <= next) {
      let lo = (i - 1) / samples;
      let hi = (i + 1) / samples;
      const g = (Math.sqrt(5) - 1) / 2;
      for (let it = 0; it < 100 && hi - lo > 1e-17; it++) {
        const m1 = hi - g * (hi - lo);
        const m2 = lo + g * (hi - lo);
        if (f(m1) <= f(m2)) hi = m2;
        else lo = m1;
      }
      out.push(0.5 * (lo + hi));
    }
    prev = cur;
    cur = next;
  }
  return out;
}

/**
 * Reference arc length of one curve. The integration mesh is the `cells` uniform cells refined
 * geometrically (p ± 2⁻ᵏ, k = 1 … 52) towards each end and local minimum p of the speed where the
 * speed is at most a quarter of its mean:
 * a near-cusp bends over a width that no rule resolves from cells much wider than it, and if the
 * bend sits on a cell boundary, whole and halves agree on either side. On the graded mesh every
 * cell is at least as far from each minimum as it is wide.
 */
export function reference(P: readonly Vec[], cells = 256): Reference {
  const [f1, f2] = unitScale(P);
  const Q = P.map((p) => p.map((v) => v * f1 * f2));
  const f = (t: number) => norm(refDerivative(Q, t));
  const rough = gl16(f, 0, 1) || 1;
  const cuts = new Set<number>();
  for (let i = 0; i <= cells; i++) cuts.add(i / cells);
  for (const p of [0, 1, ...minima(f)]) {
    // Only a dip towards zero hides a bend narrower than the rule's nodes.
    if (!(f(p) <= 0.25 * rough)) continue;
    cuts.add(p);
    for (let k = 1, d = 0.5; k <= 52; k++, d /= 2) {
      if (p + d < 1) cuts.add(p + d);
      if (p - d > 0) cuts.add(p - d);
    }
  }
  const mesh = [...cuts].sort((a, b) => a - b);
  const S = new Float64Array(mesh.length);
  const tol = 1e-16 * rough;
  for (let i = 0; i + 1 < mesh.length; i++) {
    S[i + 1] = S[i] + integrate(f, mesh[i], mesh[i + 1], tol);
  }
  const L = S[mesh.length - 1] / f1 / f2;
  const s = (t: number) => {
    if (t <= 0) return 0;
    if (t >= 1) return L;
    let lo = 0;
    let hi = mesh.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (mesh[mid] <= t) lo = mid;
      else hi = mid;
    }
    return (S[lo] + integrate(f, mesh[lo], t, tol)) / f1 / f2;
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
