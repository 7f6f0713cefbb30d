/**
 * Allocation-free kernels on flat coordinate arrays (plain packed number arrays) (three numbers per control point, z = 0 in
 * 2D). The public functions validate plain points once, flatten them, and run these.
 */

/**
 * A packed array of n zeros with double elements (plain arrays of doubles allocate far faster
 * than small typed arrays). It starts with a non-integer so V8 stores it as unboxed doubles from
 * the start: integer coordinates would otherwise leave it in small-integer form, and kernels fed
 * both forms become polymorphic and slower.
 */
export function zeros(n: number): number[] {
  const a: number[] = [];
  for (let i = 0; i < n; i++) a.push(0.5);
  for (let i = 0; i < n; i++) a[i] = 0;
  return a;
}

let scratch = zeros(3 * 16);

function scratchFor(points: number): number[] {
  if (scratch.length < 3 * points) scratch = zeros(3 * points);
  return scratch;
}

/**
 * Writes B(t) of the degree-n curve stored at `c[off …]` into `out[0..2]`.
 * Closed Bernstein forms up to cubic (exact end points), De Casteljau above.
 */
export function evalFlat(c: number[], off: number, n: number, t: number, out: number[]): void {
  const s = 1 - t;
  if (n === 3) {
    const a = s * s * s;
    const b = 3 * s * s * t;
    const d = 3 * s * t * t;
    const e = t * t * t;
    out[0] = a * c[off] + b * c[off + 3] + d * c[off + 6] + e * c[off + 9];
    out[1] = a * c[off + 1] + b * c[off + 4] + d * c[off + 7] + e * c[off + 10];
    out[2] = a * c[off + 2] + b * c[off + 5] + d * c[off + 8] + e * c[off + 11];
    return;
  }
  if (n === 2) {
    const a = s * s;
    const b = 2 * s * t;
    const e = t * t;
    out[0] = a * c[off] + b * c[off + 3] + e * c[off + 6];
    out[1] = a * c[off + 1] + b * c[off + 4] + e * c[off + 7];
    out[2] = a * c[off + 2] + b * c[off + 5] + e * c[off + 8];
    return;
  }
  if (n === 1) {
    out[0] = s * c[off] + t * c[off + 3];
    out[1] = s * c[off + 1] + t * c[off + 4];
    out[2] = s * c[off + 2] + t * c[off + 5];
    return;
  }
  if (n === 0) {
    out[0] = c[off];
    out[1] = c[off + 1];
    out[2] = c[off + 2];
    return;
  }
  const w = scratchFor(n + 1);
  for (let i = 0; i < 3 * (n + 1); i++) w[i] = c[off + i];
  for (let r = n; r > 0; r--) {
    for (let i = 0; i < r; i++) {
      const k = 3 * i;
      w[k] = w[k] * s + w[k + 3] * t;
      w[k + 1] = w[k + 1] * s + w[k + 4] * t;
      w[k + 2] = w[k + 2] * s + w[k + 5] * t;
    }
  }
  out[0] = w[0];
  out[1] = w[1];
  out[2] = w[2];
}

/** The hodograph (derivative curve, degree n − 1) of a flat degree-n curve: n·(P[i+1] − P[i]). */
export function hodograph(c: number[], n: number): number[] {
  const m = Math.max(n, 1);
  const d = zeros(3 * m);
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 3; k++) d[3 * i + k] = n * (c[3 * i + 3 + k] - c[3 * i + k]);
  }
  return d;
}

/** Largest distance of a control point from the first one: the curve's scale for tolerances. */
export function flatScale(c: number[], n: number): number {
  let m = 0;
  for (let i = 1; i <= n; i++) {
    const dx = c[3 * i] - c[0];
    const dy = c[3 * i + 1] - c[1];
    const dz = c[3 * i + 2] - c[2];
    m = Math.max(m, Math.sqrt(dx * dx + dy * dy + dz * dz));
  }
  return m;
}

/** Product of two Bernstein polynomials (degrees m and n) as a Bernstein polynomial of degree m+n. */
export function bernsteinProduct(f: ArrayLike<number>, g: ArrayLike<number>): number[] {
  const m = f.length - 1;
  const n = g.length - 1;
  const h = zeros(m + n + 1);
  for (let i = 0; i <= m; i++) {
    const ci = binomial(m, i);
    for (let j = 0; j <= n; j++) h[i + j] += ci * binomial(n, j) * f[i] * g[j];
  }
  for (let k = 0; k <= m + n; k++) h[k] /= binomial(m + n, k);
  return h;
}

/** Binomial coefficient C(n, k) as a float (exact for the small n used here). */
export function binomial(n: number, k: number): number {
  if (k < 0 || k > n) return 0;
  let r = 1;
  const kk = Math.min(k, n - k);
  // After step i, r = C(n − kk + i, i): an integer, exact below 2^53.
  for (let i = 1; i <= kk; i++) r = (r * (n - kk + i)) / i;
  return r;
}
