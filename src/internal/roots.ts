/**
 * Real roots of low-degree polynomials, written to avoid the classic cancellations.
 *
 * - `solveQuadratic` uses q = −½(b + sign(b)·√D), roots q/a and c/q (Numerical Recipes §5.6),
 *   so a small root is not lost to cancellation, and a = 0 degrades to the linear root.
 * - `bernsteinRoots` isolates every root in [0, 1] of a polynomial given in Bernstein form (well
 *   conditioned on [0, 1], unlike the power basis) by De Casteljau subdivision, using the
 *   variation-diminishing property (a sequence of coefficients with no sign change has no root;
 *   with one sign change and opposite end values, exactly one), then polishes each isolated root
 *   by the Illinois variant of regula falsi inside its bracket.
 */

/** Appends the real roots of a·t² + b·t + c (any order) to `out` and returns it. */
export function solveQuadratic(a: number, b: number, c: number, out: number[] = []): number[] {
  if (a === 0) {
    if (b !== 0) out.push(-c / b);
    return out;
  }
  const disc = b * b - 4 * a * c;
  if (disc < 0) return out;
  const q = -0.5 * (b + (b >= 0 ? 1 : -1) * Math.sqrt(disc));
  if (q === 0) {
    out.push(0); // b = 0 and c = 0: double root at 0
    return out;
  }
  out.push(q / a);
  if (disc > 0) out.push(c / q);
  return out;
}

/** Sort comparator (top level: no closure per call). */
function ascending(p: number, q: number): number {
  return p - q;
}

/** Scratch for De Casteljau evaluation (grown on demand; JS is single-threaded here). */
const work: number[] = [];

/** f(u) of a Bernstein polynomial with coefficients c on [0, 1] (De Casteljau). */
export function bernsteinValue(c: ArrayLike<number>, u: number): number {
  const n = c.length - 1;
  const s = 1 - u;
  if (n === 0) return c[0];
  if (n === 1) return c[0] * s + c[1] * u;
  if (n === 2) return s * s * c[0] + 2 * s * u * c[1] + u * u * c[2];
  if (n === 3)
    return s * s * s * c[0] + 3 * s * s * u * c[1] + 3 * s * u * u * c[2] + u * u * u * c[3];
  const w = work;
  for (let i = 0; i <= n; i++) w[i] = c[i];
  for (let r = n; r > 0; r--) for (let i = 0; i < r; i++) w[i] = w[i] * s + w[i + 1] * u;
  return w[0];
}

/**
 * All roots in [0, 1] of the Bernstein polynomial with coefficients `c`, ascending, each to
 * about 1e-15 in u. Multiple roots (where isolation cannot separate them) are reported once, as
 * the midpoint of a bracket narrower than 1e-12 on which the polynomial is tiny. An identically
 * zero polynomial has no isolated roots: the result is empty (callers handle that case).
 * Noise floor: where every subdivided coefficient is ≤ 8ε(n + 1)·max|cᵢ| (rounding level of the
 * coefficients, which come from geometry with that much noise) the piece counts as zero and one
 * midpoint is reported, so a root is located to about that floor / |f′(root)|, no better.
 */
export function bernsteinRoots(c: ArrayLike<number>): number[] {
  let scale = 0;
  for (let i = 0; i < c.length; i++) scale = Math.max(scale, Math.abs(c[i]));
  const out: number[] = [];
  if (scale === 0 || c.length < 2) return out;
  if (c.length === 4) return cubicRoots01(c[0], c[1], c[2], c[3], out);
  budget.nodes = 0;
  isolate(Array.from(c as ArrayLike<number>), 0, 1, scale, out, 0);
  out.sort(ascending);
  const unique: number[] = [];
  for (const r of out) {
    const last = unique[unique.length - 1];
    if (last === undefined || r - last > 1e-12) unique.push(r);
  }
  return unique;
}

/** Subdivision work counter: isolation stops refining after 4096 intervals. */
const budget = { nodes: 0 };

function isolate(c: number[], a: number, b: number, scale: number, out: number[], depth: number) {
  const n = c.length - 1;
  if (c[0] === 0 && a === 0) out.push(0);
  if (c[n] === 0) out.push(b);
  // Coefficients at rounding level of the whole polynomial: f is indistinguishable from 0 here,
  // so report one candidate and stop (this also bounds the work on noise-level polynomials).
  let local = 0;
  for (let i = 0; i <= n; i++) local = Math.max(local, Math.abs(c[i]));
  if (local <= 8 * Number.EPSILON * (n + 1) * scale) {
    out.push(0.5 * (a + b));
    return;
  }
  let changes = 0;
  let sign = 0;
  for (let i = 0; i <= n; i++) {
    const v = c[i];
    if (v === 0) continue;
    const sv = v > 0 ? 1 : -1;
    if (sign !== 0 && sv !== sign) changes++;
    sign = sv;
  }
  if (changes === 0) return;
  if (changes === 1 && c[0] !== 0 && c[n] !== 0 && c[0] > 0 !== c[n] > 0) {
    out.push(a + (b - a) * illinois(c));
    return;
  }
  if (b - a < 1e-12 || depth > 60 || ++budget.nodes > 4096) {
    const mid = 0.5;
    if (Math.abs(bernsteinValue(c, mid)) <= 1e-9 * scale) out.push(a + (b - a) * mid);
    return;
  }
  const left: number[] = c.slice();
  const right: number[] = c.slice();
  const w: number[] = c.slice();
  left[0] = w[0];
  right[n] = w[n];
  for (let r = n; r > 0; r--) {
    for (let i = 0; i < r; i++) w[i] = 0.5 * (w[i] + w[i + 1]);
    left[n - r + 1] = w[0];
    right[r - 1] = w[r - 1];
  }
  const m = 0.5 * (a + b);
  isolate(left, a, m, scale, out, depth + 1);
  // A root exactly at the split point shows up as left[n] === 0 and is pushed there as `b`.
  isolate(right, m, b, scale, out, depth + 1);
}

/**
 * The single root in (0, 1) of a Bernstein polynomial whose end values differ in sign: Newton's
 * method kept inside the sign-change bracket, with a bisection step whenever Newton would leave
 * the bracket or has not halved it in four steps (so it cannot stall, even with very unequal
 * end values).
 * Stops one step after a Newton step below 1e-12·u (quadratic convergence), or on a bracket
 * below 1e-16.
 */
function illinois(c: number[]): number {
  const n = c.length - 1;
  const d: number[] = [];
  for (let i = 0; i < n; i++) d.push(n * (c[i + 1] - c[i]));
  let lo = 0;
  let hi = 1;
  // The sign at lo never changes; compare with it.
  const lowPositive = c[0] > 0;
  let u = 0.5;
  let width = 1;
  let since = 0;
  let polish = false;
  for (let it = 0; it < 200; it++) {
    const f = bernsteinValue(c, u);
    if (f === 0) return u;
    if (f > 0 === lowPositive) lo = u;
    else hi = u;
    const fp = bernsteinValue(d, u);
    let next = fp !== 0 ? u - f / fp : Number.NaN;
    if (polish) return next >= lo && next <= hi ? next : u;
    const newWidth = hi - lo;
    if (newWidth <= 0.5 * width) {
      width = newWidth;
      since = 0;
    } else since++;
    if (!(next > lo && next < hi) || since >= 4) {
      next = 0.5 * (lo + hi);
      since = 0;
    }
    const step = Math.abs(next - u);
    u = next;
    // Newton converges quadratically: one more step after a step of 1e-12·u lands on the root
    // to rounding.
    if (hi - lo <= 1e-16) return u;
    polish = step <= 1e-12 * Math.max(u, 1e-300);
  }
  return u;
}

/**
 * Roots in [0, 1] of the cubic Bernstein polynomial c₀(1−u)³ + 3c₁(1−u)²u + 3c₂(1−u)u² + c₃u³,
 * ascending, appended to `out`. The stationary points (roots of the derivative, by the
 * cancellation-free quadratic formula) cut [0, 1] into monotone pieces; each piece with a sign
 * change holds exactly one root, found by Newton's method kept in the bracket. Allocation-free
 * apart from `out`; the fast path behind `bernsteinRoots` for cubics.
 */
export function cubicRoots01(
  c0: number,
  c1: number,
  c2: number,
  c3: number,
  out: number[],
): number[] {
  const scale = Math.max(Math.abs(c0), Math.abs(c1), Math.abs(c2), Math.abs(c3));
  if (scale === 0) return out;
  const a0 = c0 / scale;
  const a1 = c1 / scale;
  const a2 = c2 / scale;
  const a3 = c3 / scale;
  // f′/3 in Bernstein form: d0 = a1 − a0, d1 = a2 − a1, d2 = a3 − a2; power form A u² + B u + C.
  const d0 = a1 - a0;
  const d1 = a2 - a1;
  const d2 = a3 - a2;
  cuts.length = 0;
  solveQuadratic(d0 - 2 * d1 + d2, 2 * (d1 - d0), d0, cuts);
  let e1 = 2;
  let e2 = 2;
  for (const r of cuts) {
    if (r > 0 && r < 1) {
      if (r < e1) {
        e2 = e1;
        e1 = r;
      } else if (r < e2) e2 = r;
    }
  }
  K[0] = a0;
  K[1] = a1;
  K[2] = a2;
  K[3] = a3;
  let lo = 0;
  let flo = a0;
  if (flo === 0) out.push(0);
  for (let k = 0; k < 3; k++) {
    const hiEdge = k === 0 ? e1 : k === 1 ? e2 : 1;
    if (hiEdge > 1) continue;
    const fhi = cubicValue(hiEdge);
    if (fhi === 0) {
      if (hiEdge > lo || lo === 0) out.push(hiEdge);
    } else if (flo !== 0 && flo > 0 !== fhi > 0) {
      out.push(bracketedNewton(lo, hiEdge, flo > 0));
    }
    lo = hiEdge;
    flo = fhi;
  }
  return out;
}

/** Coefficients of the cubic being solved by `cubicRoots01` (no closures on the hot path). */
const K = [0, 0, 0, 0];

function cubicValue(u: number): number {
  const s = 1 - u;
  return s * s * s * K[0] + 3 * s * s * u * K[1] + 3 * s * u * u * K[2] + u * u * u * K[3];
}

function cubicSlope(u: number): number {
  const s = 1 - u;
  return 3 * (s * s * (K[1] - K[0]) + 2 * s * u * (K[2] - K[1]) + u * u * (K[3] - K[2]));
}

const cuts: number[] = [];

/** Newton on a monotone bracket [lo, hi] of the cubic in K, f(lo) of sign `lowPositive`, bisection fallback. */
function bracketedNewton(lo: number, hi: number, lowPositive: boolean): number {
  let u = 0.5 * (lo + hi);
  let polish = false;
  for (let it = 0; it < 100; it++) {
    const v = cubicValue(u);
    if (v === 0) return u;
    if (v > 0 === lowPositive) lo = u;
    else hi = u;
    const d = cubicSlope(u);
    const next = d !== 0 ? u - v / d : Number.NaN;
    if (polish) return next >= lo && next <= hi ? next : u;
    const inside = next > lo && next < hi;
    const step = Math.abs((inside ? next : 0.5 * (lo + hi)) - u);
    u = inside ? next : 0.5 * (lo + hi);
    if (hi - lo <= 1e-16) return u;
    polish = inside && step <= 1e-12 * Math.max(u, 1e-300);
  }
  return u;
}
