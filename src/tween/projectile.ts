/**
 * A lobbed projectile's trajectory baked as a quadratic Bézier: exact, because a trajectory
 * under constant gravity is a parabola and a quadratic Bézier whose parameter runs linearly in
 * time is exactly p(τ) = p₀ + v·τ + ½·g·τ².
 */

import type { Point, Point2, Point3 } from '../bezier/types';
import { rangeError, typeError } from '../internal/assert';

/** Either form of {@link projectileArc}'s options. */
export type ProjectileOptions<P extends Point> = ApexOptions<P> | VelocityOptions<P>;

/** Shared options: which way is up. */
interface UpOption<P extends Point> {
  /**
   * The up direction (any length; normalized): gravity pulls along −up and heights are measured
   * along it. Default `{ x: 0, y: 1 }` in 2D and `{ x: 0, y: 1, z: 0 }` in 3D ("y up"); pass
   * `{ x: 0, y: -1 }` for screen coordinates, where y grows downwards.
   */
  readonly up?: P;
}

/** Shape the arc by the height of its top. */
export interface ApexOptions<P extends Point> extends UpOption<P> {
  /**
   * Height of the apex, measured along `up` in the same coordinates as the points (not relative
   * to them): at least the height of both ends.
   */
  readonly apex: number;
  /**
   * Optional gravity (curve units per second², > 0): gives the arc a physical `duration`.
   */
  readonly gravity?: number;
}

/** Shape the arc by launch speed and gravity (the ballistic problem). */
export interface VelocityOptions<P extends Point> extends UpOption<P> {
  /** Launch speed, curve units per second (> 0). */
  readonly velocity: number;
  /** Gravity, curve units per second² (> 0). */
  readonly gravity: number;
  /**
   * Of the two launch angles that reach `to` at that speed, `'high'` (default: the lob of a
   * grenade, mortar or basketball) or `'low'` (the flatter, faster one).
   */
  readonly arc?: 'high' | 'low';
}

/** A baked trajectory. */
export interface ProjectileArc<P extends Point> {
  /**
   * The trajectory as a quadratic Bézier [from, control, to]. Its parameter t is proportional to
   * flight time (t = τ / duration), so following it by t is physical timing; follow it by
   * distance (`followPath`) for constant speed.
   */
  readonly curve: readonly [P, P, P];
  /** The highest point along `up` (may lie outside the flight when the arc only falls or only rises). */
  readonly apex: P;
  /** The curve parameter of the apex (in [0, 1] when the top is reached in flight). */
  readonly apexT: number;
  /** Flight time in ms; undefined for the apex form without gravity. */
  readonly duration: number | undefined;
  /** Launch velocity in curve units per second; undefined when duration is. */
  readonly velocity: P | undefined;
}

type V = [number, number, number];

function vec(fn: string, param: string, p: unknown, dim?: 2 | 3): { v: V; dim: 2 | 3 } {
  if (typeof p !== 'object' || p === null) typeError(fn, param, 'a point {x, y} or {x, y, z}', p);
  const q = p as { x?: unknown; y?: unknown; z?: unknown };
  const d: 2 | 3 = q.z === undefined ? 2 : 3;
  for (const k of d === 2 ? ['x', 'y'] : ['x', 'y', 'z']) {
    const value = q[k as 'x'];
    if (typeof value !== 'number' || !Number.isFinite(value)) {
      typeError(fn, `${param}.${k}`, 'a finite number', value);
    }
  }
  if (dim !== undefined && d !== dim) typeError(fn, param, `a ${dim}D point like from`, p);
  return { v: [q.x as number, q.y as number, d === 3 ? (q.z as number) : 0], dim: d };
}

function point<P extends Point>(dim: 2 | 3, v: V): P {
  return (
    dim === 2 ? ({ x: v[0], y: v[1] } as Point2) : ({ x: v[0], y: v[1], z: v[2] } as Point3)
  ) as P;
}

const dot = (a: V, b: V): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Bakes the trajectory of a projectile from `from` to `to` under constant gravity along −up, as
 * an exact quadratic Bézier (a parabola), in 2D or 3D.
 *
 * Apex form `{ apex, gravity? }`: the arc whose top is at height H = `apex` (along up). With
 * heights h₀, h₁ of the ends and k = H − h₀, the control point's height is
 * c = h₀ + k + √(k·(H − h₁)) (the root that puts the top inside the flight) and its horizontal
 * position is the ends' midpoint, so horizontal motion is uniform in t. The top is at
 * t* = (c − h₀) / (2c − h₀ − h₁) and equals H. With `gravity` g the flight time is
 * T = √(2(2c − h₀ − h₁)/g).
 *
 * Velocity form `{ velocity, gravity, arc }`: with displacement D, gravity vector G = −g·up and
 * speed s, the flight time T solves |D/T − G·T/2| = s, a quadratic in T²:
 * (g²/4)·T⁴ − (s² + D·G)·T² + |D|² = 0. `arc: 'high'` takes the larger root, `'low'` the
 * smaller. The launch velocity is v = D/T − G·T/2 and the control point from + v·T/2.
 *
 * Exactness: the curve passes through `from` and `to` exactly (they are its end points) and
 * through `apex` at `apexT` to rounding (about 1e-15 relative).
 *
 * @returns the arc, or `undefined` when `to` is out of reach at that speed (velocity form) or
 *   when from and to coincide (velocity form: no unique flight).
 * @throws TypeError for points that are not {x, y} or {x, y, z} with finite numbers, or mixed
 *   dimensions; RangeError for an apex below an end, a non-positive speed or gravity, or a zero
 *   `up`.
 */
export function projectileArc<P extends Point>(
  from: P,
  to: P,
  options: ProjectileOptions<P>,
): ProjectileArc<P> | undefined {
  const fn = 'projectileArc';
  const a = vec(fn, 'from', from);
  const dim = a.dim;
  const p0 = a.v;
  const p2 = vec(fn, 'to', to, dim).v;
  if (typeof options !== 'object' || options === null) {
    typeError(fn, 'options', 'an object with apex, or velocity and gravity', options);
  }
  const upRaw =
    options.up === undefined ? ([0, 1, 0] as V) : vec(fn, 'options.up', options.up, dim).v;
  const upLength = Math.hypot(upRaw[0], upRaw[1], upRaw[2]);
  if (!(upLength > 0)) rangeError(fn, 'options.up', 'a non-zero vector', options.up);
  const up: V = [upRaw[0] / upLength, upRaw[1] / upLength, upRaw[2] / upLength];
  const D: V = [p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]];

  if ('apex' in options && options.apex !== undefined) {
    const H = options.apex;
    if (typeof H !== 'number' || !Number.isFinite(H))
      typeError(fn, 'options.apex', 'a finite number', H);
    const h0 = dot(p0, up);
    const h1 = dot(p2, up);
    const top = Math.max(h0, h1);
    if (H < top) rangeError(fn, 'options.apex', `a height ≥ ${top} (the higher end)`, H);
    const k = H - h0;
    const c = h0 + k + Math.sqrt(k * (H - h1));
    // The control point: horizontal midpoint, raised to height c along up.
    const mid: V = [(p0[0] + p2[0]) / 2, (p0[1] + p2[1]) / 2, (p0[2] + p2[2]) / 2];
    const lift = c - dot(mid, up);
    const p1: V = [mid[0] + lift * up[0], mid[1] + lift * up[1], mid[2] + lift * up[2]];
    const curvature = 2 * c - h0 - h1; // −½ y″(t) along up
    // The apex parameter lies in [0, 1] exactly; when the apex is an end point, rounding of
    // (c − h0) / curvature can land one ulp outside, so it is pinned to the domain.
    const apexT = curvature > 0 ? Math.min(1, Math.max(0, (c - h0) / curvature)) : 0;
    let duration: number | undefined;
    let velocity: P | undefined;
    if (options.gravity !== undefined) {
      const g = options.gravity;
      if (typeof g !== 'number' || !(g > 0) || !Number.isFinite(g)) {
        rangeError(fn, 'options.gravity', 'a finite number > 0', g);
      }
      const T = Math.sqrt((2 * curvature) / g);
      duration = T * 1000;
      velocity =
        T > 0
          ? point<P>(dim, [
              (2 * (p1[0] - p0[0])) / T,
              (2 * (p1[1] - p0[1])) / T,
              (2 * (p1[2] - p0[2])) / T,
            ])
          : point<P>(dim, [0, 0, 0]);
    }
    return build(dim, p0, p1, p2, apexT, from, to, duration, velocity);
  }

  const opts = options as VelocityOptions<P>;
  const s = opts.velocity;
  const g = opts.gravity;
  if (typeof s !== 'number' || !(s > 0) || !Number.isFinite(s)) {
    rangeError(fn, 'options.velocity', 'a finite speed > 0 (or give options.apex)', s);
  }
  if (typeof g !== 'number' || !(g > 0) || !Number.isFinite(g)) {
    rangeError(fn, 'options.gravity', 'a finite number > 0', g);
  }
  const arc = opts.arc ?? 'high';
  if (arc !== 'high' && arc !== 'low') rangeError(fn, 'options.arc', '"high" or "low"', arc);
  const G: V = [-g * up[0], -g * up[1], -g * up[2]];
  const DD = dot(D, D);
  if (DD === 0) return undefined;
  const bq = s * s + dot(D, G);
  const disc = bq * bq - g * g * DD;
  if (disc < 0) return undefined;
  const root = Math.sqrt(disc);
  // T² = (b ± √disc) / (g²/2); the smaller root computed without cancellation.
  const big = (2 * (bq + root)) / (g * g);
  const T2 = arc === 'high' ? big : (4 * DD) / (g * g * big);
  const T = Math.sqrt(T2);
  const v: V = [D[0] / T - (G[0] * T) / 2, D[1] / T - (G[1] * T) / 2, D[2] / T - (G[2] * T) / 2];
  const p1: V = [p0[0] + (v[0] * T) / 2, p0[1] + (v[1] * T) / 2, p0[2] + (v[2] * T) / 2];
  const h0 = dot(p0, up);
  const c = dot(p1, up);
  const h1 = dot(p2, up);
  const curvature = 2 * c - h0 - h1;
  return build(dim, p0, p1, p2, (c - h0) / curvature, from, to, T * 1000, point<P>(dim, v));
}

function build<P extends Point>(
  dim: 2 | 3,
  p0: V,
  p1: V,
  p2: V,
  apexT: number,
  from: P,
  to: P,
  duration: number | undefined,
  velocity: P | undefined,
): ProjectileArc<P> {
  const t = apexT;
  const u = 1 - t;
  const raw: V = [
    u * u * p0[0] + 2 * u * t * p1[0] + t * t * p2[0],
    u * u * p0[1] + 2 * u * t * p1[1] + t * t * p2[1],
    u * u * p0[2] + 2 * u * t * p1[2] + t * t * p2[2],
  ];
  return {
    curve: [from, point<P>(dim, p1), to],
    apex: point<P>(dim, raw),
    apexT,
    duration,
    velocity,
  };
}
