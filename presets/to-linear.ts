/**
 * Export of any continuous easing to a CSS `linear()` function within a stated accuracy.
 *
 * Algorithm: greedy farthest reach over a certified grid.
 * 1. Grid. Nodes xⱼ start at every 1/1000; a cell [xⱼ, xⱼ₊₁] of width h is halved (up to 24
 *    times, down to 1/(1000·2²⁴)) while its *cell bound*
 *        rⱼ = max(h·|f′(xⱼ₊₁) − f′(xⱼ)|/4, |f(xⱼ₊₁) − f(xⱼ) − h·(f′(xⱼ) + f′(xⱼ₊₁))/2|)
 *    exceeds accuracy/4. rⱼ bounds how far f strays from its own chord inside the cell: the
 *    first term is exact for a kink (h·|Δf′|·u(1 − u) ≤ h·|Δf′|/4) and twice the exact value
 *    h²|f″|/8 for a parabola; the second (the trapezoid residual) catches higher-order terms and
 *    jumps, so a discontinuous easing never certifies and gets `undefined`. Nodes are decimals
 *    (k/1000/2ⁱ), so the printed percentages are the grid exactly. Where a finest cell still
 *    fails (an infinite slope, like circIn's at 1), rⱼ falls back to twice the largest chord
 *    deviation at 15 interior samples: an estimate there, not a certificate.
 * 2. Greedy. A vertex need not lie on the curve: from the current vertex (a, ŷₐ), for each end
 *    value f(x_b) + o with o in {0, ±0.35, ±0.7}·accuracy (0 at x = 1, so the end stays exact),
 *    the farthest node b is found by galloping then binary search such that the chord L from
 *    (a, ŷₐ) to (b, ŷ_b) — ŷ the printed, rounded outputs — satisfies on every cell j in [a, b)
 *        max(|f(xⱼ) − L(xⱼ)|, |f(xⱼ₊₁) − L(xⱼ₊₁)|) + rⱼ ≤ accuracy,
 *    and the farthest of those wins (ties to the smallest offset). Since f − L = (f − chordⱼ) +
 *    (chordⱼ − L) and chordⱼ − L is linear on the cell, this bounds |f − L| everywhere on [0, 1]
 *    (exactly for piecewise-quadratic f, with margin 2 for smooth f). An off-curve vertex that
 *    leaves no way on is placed again on the curve, from where the next cell always fits.
 *    Letting vertices leave the curve saves about a fifth of the points over interpolation.
 * 3. Print. Outputs with ⌈log₁₀(10/accuracy)⌉ decimals (rounding ≤ accuracy/20, included in the
 *    check above), a percentage only where the spec's fill-in (evenly spaced runs between known
 *    inputs, 0 and 100 % at the ends) would not give the same input.
 *
 * Greedy farthest reach is not proven minimal (a sub-chord of a good chord need not be good, and
 * the offsets are a fixed menu), but it needs far fewer points than uniform sampling at the same
 * accuracy (see docs/presets.md).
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

/** The coarse grid: 1/1000, i.e. percentages with one decimal. */
const BASE = 1000;
/**
 * At most 24 halvings: the finest cell is 1/(1000·2²⁴) ≈ 6e−11, fine enough for circIn's vertical
 * tangent at 1e−5; such a node prints with up to 25 decimals, ordinary ones with one.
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
/** Vertex output offsets tried, in units of accuracy (0 first: ties keep the curve's value). */
const OFFSETS = [0, -0.7, 0.7, -0.35, 0.35];

function buildGrid(f: EasingFunction, df: EasingFunction, limit: number): Grid {
  const n: number[] = [];
  const x: number[] = [];
  const y: number[] = [];
  const r: number[] = [];
  // Subdivide [k0, k1] (in UNIT numerators) recursively; push every node but the last.
  const cell = (
    k0: number,
    y0: number,
    d0: number,
    k1: number,
    y1: number,
    d1: number,
    depth: number,
  ) => {
    const h = (k1 - k0) / UNIT;
    const bound = Math.max((h * Math.abs(d1 - d0)) / 4, Math.abs(y1 - y0 - (h * (d0 + d1)) / 2));
    if (!(bound <= limit) && depth < DEPTH) {
      const km = (k0 + k1) / 2;
      const xm = km / UNIT;
      const ym = f(xm);
      const dm = df(xm);
      cell(k0, y0, d0, km, ym, dm, depth + 1);
      cell(km, ym, dm, k1, y1, d1, depth + 1);
      return;
    }
    n.push(k0);
    x.push(k0 / UNIT);
    y.push(y0);
    r.push(bound <= limit ? bound : Math.min(bound, sampled(f, k0, y0, k1, y1)));
  };
  const step = UNIT / BASE;
  let y0 = f(0);
  let d0 = df(0);
  for (let i = 0; i < BASE; i++) {
    const k1 = (i + 1) * step;
    const y1 = f(k1 / UNIT);
    const d1 = df(k1 / UNIT);
    cell(i * step, y0, d0, k1, y1, d1, 0);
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
 * The shortest CSS `linear()` text (by the greedy algorithm above) whose piecewise-linear curve
 * stays within `accuracy` of `easing` everywhere on [0, 1], overshoot included; `undefined` when
 * more than `maxPoints` points are needed or no polyline on the grid certifies (a discontinuous
 * or non-finite easing, or an accuracy finer than the grid can certify).
 *
 * Uses the easing's exact registered derivative (every casteljau easing and preset has one), or a
 * central difference. Cost: about 1000–5000 easing evaluations plus the greedy scan.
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
  const g = buildGrid(easing, easingDerivative(easing), accuracy / 4);
  const digits = Math.max(0, Math.ceil(Math.log10(10 / accuracy)));
  const round = (v: number) => Number(decimal(v, digits));
  const last = g.x.length - 1;

  // Does the chord from (node a, value ya) to (node b, value yb) certify?
  const fits = (a: number, ya: number, b: number, yb: number): boolean => {
    const xa = g.x[a];
    const slope = (yb - ya) / (g.x[b] - xa);
    let prev = Math.abs(g.y[a] - ya);
    for (let j = a; j < b; j++) {
      const next = Math.abs(g.y[j + 1] - (ya + slope * (g.x[j + 1] - xa)));
      if (!(Math.max(prev, next) + g.r[j] <= accuracy)) return false;
      prev = next;
    }
    return true;
  };
  // The farthest node reachable from (a, ya) with the end value f(b) + offset (galloping, then
  // binary search); a if not even the next node is.
  const reach = (a: number, ya: number, offset: number): number => {
    const end = (b: number) => round(g.y[b] + (b === last ? 0 : offset));
    if (!fits(a, ya, a + 1, end(a + 1))) return a;
    let good = a + 1;
    let step = 1;
    let bad = -1;
    while (bad < 0) {
      const b = Math.min(a + step * 2, last);
      if (b === good) break;
      if (fits(a, ya, b, end(b))) good = b;
      else bad = b;
      step *= 2;
    }
    while (bad > good + 1) {
      const mid = (good + bad) >> 1;
      if (fits(a, ya, mid, end(mid))) good = mid;
      else bad = mid;
    }
    return good;
  };

  const vertices = [0];
  const values = [round(g.y[0])];
  // Greedy: from the last vertex, the offset whose chord reaches farthest. If a vertex placed off
  // the curve leaves no way on, it is placed again on the curve (offset 0), from where the next
  // cell always fits if the easing certifies at all.
  let retry = false;
  while (vertices[vertices.length - 1] < last) {
    const a = vertices[vertices.length - 1];
    const ya = values[values.length - 1];
    let bestB = a;
    let bestY = Number.NaN;
    for (const offset of retry ? [0] : OFFSETS) {
      const b = reach(a, ya, offset * accuracy);
      if (b > bestB) {
        bestB = b;
        bestY = round(g.y[b] + (b === last ? 0 : offset * accuracy));
      }
    }
    retry = false;
    if (bestB === a) {
      const placed = vertices.length - 1;
      if (placed === 0 || values[placed] === round(g.y[a])) return undefined;
      vertices.pop();
      values.pop();
      retry = true;
      continue;
    }
    vertices.push(bestB);
    values.push(bestY);
    if (vertices.length > maxPoints) return undefined;
  }

  const parts = vertices.map((v, i) => {
    const out = decimal(values[i], digits);
    const prev = vertices[i - 1];
    const next = vertices[i + 1];
    if (prev === undefined || next === undefined) return out; // 0 % and 100 % are the defaults
    const k = g.n[v];
    if (k - g.n[prev] === g.n[next] - k) return out; // the fill-in spaces it evenly
    return `${out} ${percent(k)}%`;
  });
  return `linear(${parts.join(', ')})`;
}
