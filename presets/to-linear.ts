/**
 * Export of any continuous easing to the CSS `linear()` with the fewest points within a stated
 * accuracy: breadth-first search over a certified discretization of the tube |p − f| ≤ accuracy.
 *
 * 1. Grid. Nodes xⱼ start at every 1/1000 (1/500 for accuracy above 0.005, 1/200 above 0.02:
 *    there segments are long, and the search is 5–15× faster for under 1 % more points); a cell
 *    [xⱼ, xⱼ₊₁] of width h is halved (down to 1/(1000·2²⁴), or 5 or 2 times that) while its
 *    *cell bound*
 *        rⱼ = max(h·|f′(xⱼ₊₁) − f′(xⱼ)|/4, |f(xⱼ₊₁) − f(xⱼ) − h·(f′(xⱼ) + f′(xⱼ₊₁))/2|)
 *    exceeds accuracy/4. rⱼ bounds how far f strays from its own chord inside the cell: the
 *    first term is exact for a kink (h·|Δf′|·u(1 − u) ≤ h·|Δf′|/4) and twice the exact value
 *    h²|f″|/8 for a parabola; the second (the trapezoid residual) catches higher-order terms and
 *    jumps, so a discontinuous easing never certifies and gets `undefined`. Nodes are decimals
 *    (k/1000/2ⁱ), so the printed percentages are the grid exactly. Where a finest cell still
 *    fails (an infinite slope, like circIn's at 1), rⱼ falls back to twice the largest chord
 *    deviation at 15 interior samples: an estimate there, not a certificate.
 * 2. Tube. Node j gets the window [f(xⱼ) − tⱼ, f(xⱼ) + tⱼ], tⱼ = accuracy − σ − max(rⱼ₋₁, rⱼ),
 *    with σ = accuracy/256 reserved for floating point (step 5). A polyline with its vertices at
 *    nodes that meets every window is within accuracy − σ of f everywhere on [0, 1]: on cell j
 *    it is a line L, f − L = (f − chordⱼ) + (chordⱼ − L), |f − chordⱼ| ≤ rⱼ, and the linear
 *    chordⱼ − L is largest at the cell's ends, where it is ≤ tⱼ, tⱼ₊₁ ≤ accuracy − σ − rⱼ.
 * 3. Fewest points. Outputs are taken on a print lattice qℤ, q the largest of 5, 2, 1 × 10⁻ᵈ
 *    that is ≤ accuracy/10, d = ⌈log₁₀(10/accuracy)⌉ (a window holds 15 to 50 of them), so the
 *    text is the polyline itself and rounding costs nothing. The ends are the lattice points
 *    nearest f(0) and f(1) (exactly 0 and 1 for every preset). On this discretization a
 *    `linear()` is a path in a graph: states (node, lattice output), an edge from (i, u) to
 *    (m, v), i < m, when that segment meets the windows i…m. Breadth-first search from the start
 *    state reaches the last node first along a path with the fewest edges (BFS finds shortest
 *    paths in an unweighted graph): the fewest points possible on the discretization. A state's
 *    edges are one sweep (O'Rourke's stabbing): the slopes through (xᵢ, u) that meet windows
 *    i+1…m form the interval [maxₗ (f(xₗ) − tₗ − u)/(xₗ − xᵢ), minₗ (f(xₗ) + tₗ − u)/(xₗ − xᵢ)],
 *    narrowed by one window per node until empty; the lattice outputs it covers at xₘ are the
 *    edges into node m. Each state is expanded once: O(states × reach). Keeping every reachable
 *    state matters: greedy farthest reach from one vertex is not optimal (a vertex short of the
 *    farthest can leave a better way on; the tests show cases).
 * 4. Fewest characters. Each layer of the search is expanded cheapest first (the length of the
 *    node's percentage, plus 1 unless the output is a multiple of 10 lattice steps), so among the
 *    shortest paths the search prefers short text (a tie-break, not an optimum). Outputs print
 *    with at most d decimals, trailing zeros dropped; a percentage only where the spec's fill-in
 *    (evenly spaced runs between known inputs, 0 and 100 % at the ends) would not give the same
 *    input.
 * 5. Floating point. Outputs are exact lattice decimals and inputs exact decimal percentages,
 *    which Chromium (and `parseEasing`) read to the nearest double; the sweep's arithmetic, that
 *    reading and Chromium's interpolation yₐ + ((x − xₐ)/(x_b − xₐ))·(y_b − yₐ) each err by a few
 *    units in the last place of the outputs and of slope × input, in all less than
 *    (|yₐ| + |y_b| + |slope|)·2⁻⁴⁹, which is checked to be ≤ σ on every segment. So the text as
 *    parsed is within tₗ + rₗ + σ ≤ accuracy of f everywhere on [0, 1].
 */
import type { EasingFunction } from '../src/easing/index';
import { easingDerivative } from '../src/easing/index';
import { assertPositive, rangeError, typeError } from '../src/internal/assert';

/** toLinear's options. */
export interface ToLinearOptions {
  /** Maximum |linear(x) − easing(x)| on [0, 1], in progress units; default 0.001. */
  readonly accuracy?: number;
  /** The most points allowed; when more are needed the result is `undefined`. Default unlimited. */
  readonly maxPoints?: number;
}

/** The finest coarse grid: 1/1000, i.e. percentages with one decimal. */
const BASE = 1000;
/**
 * Cells halve while their width in units of 1/(1000·2²⁴) ≈ 6e−11 is even: 24 halvings of 1/1000,
 * fine enough for circIn's vertical tangent at 1e−5; such a node prints with up to 25 decimals,
 * ordinary ones with one.
 */
const DEPTH = 24;

interface Grid {
  /** Node numerators over BASE·2^DEPTH: exact integers, so spacing compares exactly. */
  readonly n: number[];
  readonly x: number[];
  readonly y: number[];
  /** Cell bounds rⱼ for [xⱼ, xⱼ₊₁]. */
  readonly r: number[];
}

const UNIT = BASE * 2 ** DEPTH;

function buildGrid(f: EasingFunction, df: EasingFunction, limit: number, cells: number): Grid {
  const n: number[] = [];
  const x: number[] = [];
  const y: number[] = [];
  const r: number[] = [];
  // Subdivide [k0, k1] (in UNIT numerators) recursively; push every node but the last.
  const cell = (k0: number, y0: number, d0: number, k1: number, y1: number, d1: number) => {
    const h = (k1 - k0) / UNIT;
    const bound = Math.max((h * Math.abs(d1 - d0)) / 4, Math.abs(y1 - y0 - (h * (d0 + d1)) / 2));
    if (!(bound <= limit) && (k1 - k0) % 2 === 0) {
      const km = (k0 + k1) / 2;
      const xm = km / UNIT;
      const ym = f(xm);
      const dm = df(xm);
      cell(k0, y0, d0, km, ym, dm);
      cell(km, ym, dm, k1, y1, d1);
      return;
    }
    n.push(k0);
    x.push(k0 / UNIT);
    y.push(y0);
    r.push(bound <= limit ? bound : Math.min(bound, sampled(f, k0, y0, k1, y1)));
  };
  const step = UNIT / cells;
  let y0 = f(0);
  let d0 = df(0);
  for (let i = 0; i < cells; i++) {
    const k1 = (i + 1) * step;
    const y1 = f(k1 / UNIT);
    const d1 = df(k1 / UNIT);
    cell(i * step, y0, d0, k1, y1, d1);
    y0 = y1;
    d0 = d1;
  }
  n.push(UNIT);
  x.push(1);
  y.push(y0);
  return { n, x, y, r };
}

/**
 * Twice the largest deviation of f from its chord at 15 interior points of a finest cell: the
 * fallback bound where the derivative bound is useless (an infinite slope, as circIn has at 1),
 * an estimate rather than a certificate. A jump still shows (as a large deviation).
 */
function sampled(f: EasingFunction, k0: number, y0: number, k1: number, y1: number): number {
  let worst = 0;
  for (let i = 1; i < 16; i++) {
    const u = i / 16;
    const e = Math.abs(f((k0 + (k1 - k0) * u) / UNIT) - (y0 * (1 - u) + y1 * u));
    worst = e > worst || Number.isNaN(e) ? e : worst;
  }
  return Number.isNaN(worst) ? Number.POSITIVE_INFINITY : 2 * worst;
}

/** Shortest decimal text of v with at most `digits` decimals; never "-0". */
function decimal(v: number, digits: number): string {
  const s = v.toFixed(digits).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/**
 * Node k's input in percent, k·100/UNIT = k/2^DEPTH/10: the division by 2^DEPTH is exact and the
 * one by 10 correctly rounded, so the shortest round-trip text is the exact decimal whenever it
 * has at most 17 digits (always, but for the deepest nodes), and without an exponent.
 */
function percent(k: number): string {
  const p = k / 2 ** DEPTH / 10;
  const s = String(p);
  return s.includes('e') ? decimal(p, DEPTH + 1) : s;
}

/**
 * The fewest-point polyline through the windows [lo[j], hi[j]] at the inputs x[j] (increasing),
 * in lattice units: vertices at nodes with integer outputs, from ⌈lo[0]⌉ to the first state
 * reached at the last node, as [node, output] pairs (step 3 above); `undefined` when there is
 * none. Each layer of the search is expanded cheapest first, by `cost[node]` plus 1 unless the
 * output is a multiple of 10, so that among the shortest paths it prefers short text (a
 * tie-break, not an optimum). Exported for the optimality test; not part of the presets entry.
 */
export function shortestPolyline(
  x: readonly number[],
  lo: readonly number[],
  hi: readonly number[],
  cost: readonly number[] = [],
): [number, number][] | undefined {
  const n = x.length;
  // State s = node·w + (output − ⌈lo[node]⌉); prev[s] − 1 is the state it was first reached from.
  const w = Math.ceil(lo.reduce((m, l, j) => Math.max(m, (hi[j] as number) - l), 0)) + 2;
  const prev = new Int32Array(n * w);
  const price = new Uint8Array(n * w);
  // Unvisited states per node (a node with none is only swept through).
  const left = hi.map((h, j) => Math.floor(h) - Math.ceil(lo[j] as number) + 1);
  const at = (s: number): [number, number] => {
    const j = Math.floor(s / w);
    return [j, Math.ceil(lo[j] as number) + (s % w)];
  };
  prev[0] = 1;
  let layer = [0];
  while (layer.length) {
    const next: number[] = [];
    layer.sort((a, b) => (price[a] as number) - (price[b] as number));
    for (const s of layer) {
      const [i, u] = at(s);
      const xi = x[i] as number;
      let low = Number.NEGATIVE_INFINITY;
      let high = Number.POSITIVE_INFINITY;
      for (let m = i + 1; m < n; m++) {
        const d = (x[m] as number) - xi;
        low = Math.max(low, ((lo[m] as number) - u) / d);
        high = Math.min(high, ((hi[m] as number) - u) / d);
        if (!(low <= high)) break;
        if (!left[m]) continue;
        const a = Math.ceil(lo[m] as number);
        const b = Math.min(hi[m] as number, u + high * d);
        for (let k = Math.max(a, Math.ceil(u + low * d)); k <= b; k++) {
          const t = m * w + k - a;
          if (prev[t]) continue;
          prev[t] = s + 1;
          price[t] = (cost[m] ?? 0) + (k % 10 ? 1 : 0);
          left[m]--;
          next.push(t);
          if (m === n - 1) {
            const path = [at(t)];
            for (let p = t; p; path.unshift(at(p))) p = (prev[p] as number) - 1;
            return path;
          }
        }
      }
    }
    layer = next;
  }
  return undefined;
}

/**
 * The CSS `linear()` text with the fewest points (on the discretization described above) whose
 * piecewise-linear curve, as Chromium parses and evaluates it, stays within `accuracy` of
 * `easing` everywhere on [0, 1], overshoot included; `undefined` when more than `maxPoints`
 * points are needed or the tube does not certify (a discontinuous or non-finite easing, or an
 * accuracy finer than the grid can certify).
 *
 * Uses the easing's exact registered derivative (every casteljau easing and preset has one), or a
 * central difference. Cost: about 1000–5000 easing evaluations plus the search, which expands
 * 15 to 50 states per node, each sweeping the nodes its segments can reach.
 * @example toLinear(bounceOut) // 'linear(0, 0.0119, …, 1)'
 * @throws {TypeError} if `easing` is not a function. {RangeError} if `accuracy` is not a finite
 * number > 0 or `maxPoints` is not an integer ≥ 2.
 */
export function toLinear(
  easing: EasingFunction,
  { accuracy = 0.001, maxPoints = Number.POSITIVE_INFINITY }: ToLinearOptions = {},
): string | undefined {
  if (typeof easing !== 'function') typeError('toLinear', 'easing', 'a function', easing);
  assertPositive('toLinear', 'accuracy', accuracy);
  if (
    !(maxPoints >= 2 && (Number.isInteger(maxPoints) || maxPoints === Number.POSITIVE_INFINITY))
  ) {
    rangeError('toLinear', 'maxPoints', 'an integer ≥ 2', maxPoints);
  }
  const {
    n: num,
    x,
    y,
    r,
  } = buildGrid(
    easing,
    easingDerivative(easing),
    accuracy / 4,
    accuracy > 0.02 ? 200 : accuracy > 0.005 ? 500 : BASE,
  );
  const sigma = accuracy / 256;
  const digits = Math.max(0, Math.ceil(Math.log10(10 / accuracy)));
  // Lattice step: the largest of 5, 2, 1 × 10^−digits that is ≤ accuracy/10.
  const scale =
    [2, 5, 10].map((m) => m * 10 ** (digits - 1)).find((s) => s * accuracy >= 10) ?? 10 ** digits;
  const last = x.length - 1;
  const tol = x.map((_, j) => accuracy - sigma - Math.max(r[j - 1] ?? 0, r[j] ?? 0));
  if (!tol.every((t) => t >= 0)) return undefined;
  const lo = y.map((v, j) => (v - (tol[j] as number)) * scale);
  const hi = y.map((v, j) => (v + (tol[j] as number)) * scale);
  for (const j of [0, last]) {
    const end = Math.round((y[j] as number) * scale);
    if (!(end >= (lo[j] as number) && end <= (hi[j] as number))) return undefined;
    lo[j] = hi[j] = end;
  }
  const path = shortestPolyline(
    x,
    lo,
    hi,
    num.map((k) => percent(k).length),
  );
  if (path === undefined || path.length > maxPoints) return undefined;
  const nodes = path.map((p) => p[0]);
  const values = path.map((p) => p[1] / scale);
  // Step 5: slopes small enough for the floating-point error to stay below σ.
  for (let i = 1; i < nodes.length; i++) {
    const ya = values[i - 1] as number;
    const yb = values[i] as number;
    const dx = (x[nodes[i] as number] as number) - (x[nodes[i - 1] as number] as number);
    if (!((Math.abs(ya) + Math.abs(yb) + Math.abs((yb - ya) / dx)) * 2 ** -49 <= sigma)) {
      return undefined;
    }
  }

  const parts = nodes.map((v, i) => {
    const out = decimal(values[i] as number, digits);
    const prev = nodes[i - 1];
    const next = nodes[i + 1];
    if (prev === undefined || next === undefined) return out; // 0 % and 100 % are the defaults
    const k = num[v] as number;
    if (k - (num[prev] as number) === (num[next] as number) - k) return out; // evenly spaced
    return `${out} ${percent(k)}%`;
  });
  return `linear(${parts.join(', ')})`;
}
