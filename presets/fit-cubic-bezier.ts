/**
 * The cubic-bezier() closest to an easing, in the minimax sense: minimise
 * max over x in [0, 1] of |bezier(x) − easing(x)|.
 *
 * Method: Nelder–Mead on (x1, y1, x2, y2), with x1 and x2 mapped through x = (1 + sin u)/2 so the
 * search is unconstrained while the CSS constraint x ∈ [0, 1] always holds; the objective is the
 * largest error at 129 sample points. Starts: the Hermite guess from the end slopes
 * (x1, y1) = (⅓, f′(0)/3), (x2, y2) = (⅔, 1 − f′(1)/3) (slopes capped at ±30), the four CSS
 * keyword curves and (0.5, 0, 0.5, 1); the best two are polished. The winner is rounded to
 * 3 decimals and its error re-measured at 20 001 points (plus a golden-section refinement around
 * the worst one), so the `maxError` reported is that of the printed CSS.
 */
import type { EasingFunction } from '../src/easing/index';
import { cubicBezier, easingDerivative } from '../src/easing/index';
import { assertPositive, typeError } from '../src/internal/assert';

/** fitCubicBezier's options. */
export interface FitCubicBezierOptions {
  /** The largest acceptable max |bezier(x) − easing(x)| on [0, 1], progress units; default 0.01. */
  readonly accuracy?: number;
}

/** A fitted cubic-bezier: the CSS text, its control values and its measured maximum error. */
export interface CubicBezierFit {
  /** e.g. `cubic-bezier(0.121, 0, 0.394, 0.006)`, ready to paste. */
  readonly text: string;
  readonly x1: number;
  readonly y1: number;
  readonly x2: number;
  readonly y2: number;
  /** max |bezier(x) − easing(x)| over [0, 1], measured on the rounded values in `text`. */
  readonly maxError: number;
  /** The fitted curve itself, `cubicBezier(x1, y1, x2, y2)`. */
  readonly easing: EasingFunction;
}

type Params = [number, number, number, number];

const toX = (u: number) => (1 + Math.sin(u)) / 2;
const toU = (x: number) => Math.asin(Math.min(1, Math.max(-1, 2 * x - 1)));

/** Nelder–Mead minimisation of g from p (standard coefficients 1, 2, ½, ½). */
function nelderMead(g: (p: Params) => number, p: Params, scale: number, iterations: number) {
  const simplex: { p: Params; v: number }[] = [{ p, v: g(p) }];
  for (let i = 0; i < 4; i++) {
    const q: Params = [...p];
    q[i] += scale;
    simplex.push({ p: q, v: g(q) });
  }
  const mix = (a: Params, b: Params, t: number) => a.map((v, j) => v + t * (b[j] - v)) as Params;
  for (let k = 0; k < iterations; k++) {
    simplex.sort((a, b) => a.v - b.v);
    const best = simplex[0];
    const worst = simplex[4];
    const second = simplex[3];
    if (worst.v - best.v <= 1e-12 * (1 + best.v)) break;
    const c: Params = [0, 0, 0, 0];
    for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) c[j] += simplex[i].p[j] / 4;
    const r = mix(c, worst.p, -1);
    const vr = g(r);
    if (vr < best.v) {
      const e = mix(c, worst.p, -2);
      const ve = g(e);
      simplex[4] = ve < vr ? { p: e, v: ve } : { p: r, v: vr };
    } else if (vr < second.v) {
      simplex[4] = { p: r, v: vr };
    } else {
      const ct = mix(c, worst.p, 0.5);
      const vc = g(ct);
      if (vc < worst.v) simplex[4] = { p: ct, v: vc };
      else {
        for (let i = 1; i < 5; i++) {
          const q = mix(best.p, simplex[i].p, 0.5);
          simplex[i] = { p: q, v: g(q) };
        }
      }
    }
  }
  simplex.sort((a, b) => a.v - b.v);
  return simplex[0];
}

const round3 = (v: number) => Math.round(v * 1000) / 1000 + 0;

/** max |c − f| on [0, 1]: 20 001 samples, then golden-section refinement around the worst. */
function measure(c: EasingFunction, f: EasingFunction): number {
  const n = 20000;
  let worst = 0;
  let at = 0;
  for (let i = 0; i <= n; i++) {
    const e = Math.abs(c(i / n) - f(i / n));
    if (!(e <= worst)) {
      worst = e;
      at = i / n;
    }
  }
  let lo = Math.max(0, at - 1 / n);
  let hi = Math.min(1, at + 1 / n);
  const err = (x: number) => Math.abs(c(x) - f(x));
  for (let i = 0; i < 40; i++) {
    const m1 = lo + (hi - lo) * 0.382;
    const m2 = lo + (hi - lo) * 0.618;
    if (err(m1) > err(m2)) hi = m2;
    else lo = m1;
  }
  return Math.max(worst, err((lo + hi) / 2));
}

/**
 * The best cubic-bezier() for `easing` and its maximum error, or `undefined` when even the best
 * one found misses `accuracy` (an elastic or a bounce has no cubic-bezier within 0.01).
 * Deterministic; costs about 50 000 easing evaluations and as many cubicBezier constructions
 * (tens to hundreds of ms): meant for build time and the CLI, not per frame.
 * @example fitCubicBezier(sineIn) // { text: 'cubic-bezier(0.361, 0, 0.674, 0.488)', maxError: 0.00038, … }
 * @throws {TypeError} if `easing` is not a function. {RangeError} if `accuracy` is not a finite
 * number > 0.
 */
export function fitCubicBezier(
  easing: EasingFunction,
  { accuracy = 0.01 }: FitCubicBezierOptions = {},
): CubicBezierFit | undefined {
  if (typeof easing !== 'function') typeError('fitCubicBezier', 'easing', 'a function', easing);
  assertPositive('fitCubicBezier', 'accuracy', accuracy);
  const xs = Array.from({ length: 129 }, (_, i) => i / 128);
  const ys = xs.map(easing);
  const curve = (p: Params) => cubicBezier(toX(p[0]), p[1], toX(p[2]), p[3]);
  const objective = (p: Params): number => {
    const c = curve(p);
    let worst = 0;
    for (let i = 0; i < xs.length; i++) {
      const e = Math.abs(c(xs[i]) - ys[i]);
      if (!(e <= worst)) worst = e;
    }
    return Number.isNaN(worst) ? Number.POSITIVE_INFINITY : worst;
  };
  const slope = easingDerivative(easing);
  const cap = (s: number) =>
    Number.isFinite(s) ? Math.max(-30, Math.min(30, s)) : 30 * Math.sign(s);
  const starts: [number, number, number, number][] = [
    [1 / 3, cap(slope(0)) / 3, 2 / 3, 1 - cap(slope(1)) / 3],
    [0.25, 0.1, 0.25, 1],
    [0.42, 0, 1, 1],
    [0, 0, 0.58, 1],
    [0.42, 0, 0.58, 1],
    [0.5, 0, 0.5, 1],
  ];
  const tried = starts
    .map(([a, b, c, d]) => nelderMead(objective, [toU(a), b, toU(c), d], 0.2, 300))
    .sort((a, b) => a.v - b.v)
    .slice(0, 2)
    .map((r) => nelderMead(objective, r.p, 0.02, 600))
    .sort((a, b) => a.v - b.v);
  const best = tried[0];
  const [x1, y1, x2, y2] = [toX(best.p[0]), best.p[1], toX(best.p[2]), best.p[3]].map(
    round3,
  ) as Params;
  const fitted = cubicBezier(x1, y1, x2, y2);
  const maxError = measure(fitted, easing);
  if (!(maxError <= accuracy)) return undefined;
  return {
    text: `cubic-bezier(${x1}, ${y1}, ${x2}, ${y2})`,
    x1,
    y1,
    x2,
    y2,
    maxError,
    easing: fitted,
  };
}
