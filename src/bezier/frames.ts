/**
 * Moving frames along a curve or path: rotation-minimizing frames by double reflection.
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { type ArcLength, arcLength } from './arc-length';
import { perpendicular } from './derivative';
import { zeros } from './kernel';
import type { AccuracyOptions, BezierPath, Curve, Mutable, Point, Point3 } from './types';
import { makePoint, pointDimension } from './validate';

/** One frame: an orthonormal basis (tangent, normal, binormal = tangent × normal) at a point. */
export interface Frame<P extends Point> {
  /** Distance along the path (curve units). */
  readonly s: number;
  readonly point: P;
  /** Unit tangent (direction of travel). */
  readonly tangent: P;
  /** Unit normal: in 3D the rotation-minimizing "up"; in 2D the left normal. */
  readonly normal: P;
  /** tangent × normal in 3D; `undefined` in 2D. */
  readonly binormal: P extends Point3 ? Point3 : undefined;
}

/** A writable frame for {@link Frames.frameAt}'s `out` (binormal needed in 3D only). */
export interface MutableFrame<P extends Point> {
  s: number;
  point: Mutable<P>;
  tangent: Mutable<P>;
  normal: Mutable<P>;
  binormal?: Mutable<Point3>;
}

/** Options of {@link frames}. */
export interface FramesOptions extends AccuracyOptions {
  /** Number of frames, ≥ 2 (default: 20 per segment + 1). Not with `spacing`. */
  readonly count?: number;
  /** Largest distance between frames (curve units, > 0); frames are spread evenly. Not with `count`. */
  readonly spacing?: number;
  /** 3D: the preferred initial normal (default {x: 0, y: 1, z: 0}); projected ⟂ to the first tangent. */
  readonly up?: Point3;
  /**
   * 3D: roll about the tangent, in radians, applied on top of the rotation-minimizing frame:
   * one number for all, or one per knot (segments + 1 when open, segments when closed),
   * interpolated linearly in distance between knots.
   */
  readonly roll?: number | readonly number[];
}

/** Frames sampled at equal distances, and an interpolating `frameAt`. */
export interface Frames<P extends Point> {
  /** Total length of the path. */
  readonly length: number;
  readonly closed: boolean;
  /** The frames at s = k·length/(count − 1). */
  readonly samples: readonly Frame<P>[];
  /** The arc-length table the frames were built on (reuse it for positions). */
  readonly arc: ArcLength<P>;
  /**
   * The frame at distance s (clamped, or wrapped when closed): exact point and tangent from the
   * table, normal interpolated between the two neighbouring samples and re-orthonormalized
   * against the tangent. Allocation-free when `out` is given.
   */
  frameAt(s: number, out?: MutableFrame<P>): Frame<P>;
}

const DEFAULT_PER_SEGMENT = 20;

/**
 * Rotation-minimizing frames along a curve or path, by the double-reflection method
 * (W. Wang, B. Jüttler, D. Zheng, Y. Liu, "Computation of rotation minimizing frames",
 * ACM TOG 27(1), 2008): per step, reflect the frame in the bisector plane of the chord
 * xᵢ → xᵢ₊₁, then in the plane that maps the reflected tangent onto tᵢ₊₁. Global error is
 * O(h⁴) (20 frames per cubic segment: under 1e-4°). Unlike Frenet frames it is defined on
 * straight parts and does not flip at inflections, and `up` is only used to seed the first
 * frame (a tangent parallel to `up` falls back to the axis least aligned with it), so no later
 * tangent can make it singular.
 *
 * Closed paths whose end tangent matches the start tangent get twist correction: the residual
 * angle φ between the transported last normal and the first is removed by rotating each frame by
 * −φ·s/length about its tangent (by distance, as Godot does). Then `roll` is applied.
 * In 2D each frame is the tangent and its left normal (`up` and `roll` do not apply).
 * Throws TypeError/RangeError for a bad path or option.
 */
export function frames<P extends Point>(
  input: Curve<P> | BezierPath<P>,
  options: FramesOptions = {},
): Frames<P> {
  const fn = 'frames';
  if (typeof options !== 'object' || options === null)
    typeError(fn, 'options', 'an object', options);
  const arc = arcLength<P>(
    input,
    options.accuracy === undefined ? undefined : { accuracy: options.accuracy },
  );
  const L = arc.length;
  const dim = arc.dimension;
  const segments = arc.segments;
  const closed = arc.closed;
  let count = segments * DEFAULT_PER_SEGMENT + 1;
  if (options.count !== undefined && options.spacing !== undefined) {
    typeError(fn, 'options', 'an object with either count or spacing, not both', options);
  }
  if (options.count !== undefined) {
    const c = options.count;
    assertFinite(fn, 'options.count', c);
    if (!Number.isInteger(c) || c < 2) rangeError(fn, 'options.count', 'an integer ≥ 2', c);
    count = c;
  } else if (options.spacing !== undefined) {
    const sp = options.spacing;
    assertFinite(fn, 'options.spacing', sp);
    if (!(sp > 0)) rangeError(fn, 'options.spacing', 'a finite number greater than 0', sp);
    count = Math.max(1, Math.ceil(L / sp)) + 1;
  }
  let up: readonly number[] = [0, 1, 0];
  if (options.up !== undefined) {
    if (pointDimension(fn, 'options.up', options.up) !== 3) {
      typeError(fn, 'options.up', 'a 3D point {x, y, z}', options.up);
    }
    const u = options.up;
    up = [u.x, u.y, u.z];
  }
  const roll = readRoll(fn, options.roll, closed ? segments : segments + 1);

  // Samples at equal distances.
  const N = count - 1;
  const S = zeros(count);
  const X = zeros(3 * count);
  const T = zeros(3 * count);
  const R = zeros(3 * count);
  const tmp = makePoint<P>(dim, 0, 0, 0) as unknown as Mutable<P>;
  for (let i = 0; i <= N; i++) {
    const s = i === N ? L : (L * i) / N;
    S[i] = s;
    const p = arc.pointAt(s, tmp);
    X[3 * i] = p.x;
    X[3 * i + 1] = p.y;
    X[3 * i + 2] = p.z ?? 0;
    const t = arc.tangentAt(s, tmp);
    T[3 * i] = t.x;
    T[3 * i + 1] = t.y;
    T[3 * i + 2] = t.z ?? 0;
  }

  if (dim === 2) {
    for (let i = 0; i <= N; i++) {
      R[3 * i] = -T[3 * i + 1];
      R[3 * i + 1] = T[3 * i];
    }
  } else {
    seed(T, up, R);
    transport(X, T, R, N);
    if (closed && L > 0) closeTwist(T, R, S, N, L);
    if (roll !== undefined) applyRoll(T, R, S, N, roll, arc);
  }

  const samples: Frame<P>[] = [];
  for (let i = 0; i <= N; i++) samples.push(frameFrom<P>(dim, S[i], X, T, R, i));

  const t3 = zeros(3);
  return {
    length: L,
    closed,
    samples,
    arc,
    frameAt(s: number, out?: MutableFrame<P>): Frame<P> {
      if (!(s - s === 0)) rangeError('frames(…).frameAt', 's', 'a finite number', s);
      let w = s;
      if (closed && L > 0) {
        w = s % L;
        if (w < 0) w += L;
      } else w = Math.min(Math.max(s, 0), L);
      const fr: MutableFrame<P> = out ?? {
        s: 0,
        point: makePoint<P>(dim, 0, 0, 0) as unknown as Mutable<P>,
        tangent: makePoint<P>(dim, 0, 0, 0) as unknown as Mutable<P>,
        normal: makePoint<P>(dim, 0, 0, 0) as unknown as Mutable<P>,
        binormal: dim === 3 ? { x: 0, y: 0, z: 0 } : undefined,
      };
      fr.s = w;
      arc.pointAt(w, fr.point);
      const tg = arc.tangentAt(w, fr.tangent);
      const tx = tg.x;
      const ty = tg.y;
      const tz = tg.z ?? 0;
      const n = fr.normal as unknown as { x: number; y: number; z?: number };
      if (dim === 2) {
        n.x = -ty;
        n.y = tx;
        return fr as unknown as Frame<P>;
      }
      let k = L > 0 ? Math.floor((w / L) * N) : 0;
      if (k >= N) k = N - 1;
      if (k < 0) k = 0;
      const span = S[k + 1] - S[k];
      const a = span > 0 ? (w - S[k]) / span : 0;
      for (let j = 0; j < 3; j++) t3[j] = R[3 * k + j] * (1 - a) + R[3 * k + 3 + j] * a;
      const d = t3[0] * tx + t3[1] * ty + t3[2] * tz;
      let nx = t3[0] - d * tx;
      let ny = t3[1] - d * ty;
      let nz = t3[2] - d * tz;
      const m = Math.sqrt(nx * nx + ny * ny + nz * nz);
      if (m > 1e-12) {
        nx /= m;
        ny /= m;
        nz /= m;
      } else {
        t3[0] = tx;
        t3[1] = ty;
        t3[2] = tz;
        perpendicular(t3, t3);
        nx = t3[0];
        ny = t3[1];
        nz = t3[2];
      }
      n.x = nx;
      n.y = ny;
      n.z = nz;
      if (fr.binormal === undefined) fr.binormal = { x: 0, y: 0, z: 0 };
      const b = fr.binormal;
      b.x = ty * nz - tz * ny;
      b.y = tz * nx - tx * nz;
      b.z = tx * ny - ty * nx;
      return fr as unknown as Frame<P>;
    },
  };
}

function readRoll(fn: string, roll: unknown, knots: number): number | number[] | undefined {
  if (roll === undefined) return undefined;
  if (typeof roll === 'number') {
    assertFinite(fn, 'options.roll', roll);
    return roll;
  }
  if (!Array.isArray(roll)) typeError(fn, 'options.roll', 'a number or an array of numbers', roll);
  if (roll.length !== knots) {
    rangeError(fn, 'options.roll', `an array of ${knots} angles (one per knot)`, roll);
  }
  for (let i = 0; i < roll.length; i++) assertFinite(fn, `options.roll[${i}]`, roll[i]);
  return roll as number[];
}

/** First normal: `up` projected ⟂ to the first tangent, or the least-aligned axis if parallel. */
function seed(T: number[], up: readonly number[], R: number[]): void {
  const d = up[0] * T[0] + up[1] * T[1] + up[2] * T[2];
  const x = up[0] - d * T[0];
  const y = up[1] - d * T[1];
  const z = up[2] - d * T[2];
  const m = Math.sqrt(x * x + y * y + z * z);
  const upLen = Math.sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
  if (m > 1e-6 * upLen) {
    R[0] = x / m;
    R[1] = y / m;
    R[2] = z / m;
    return;
  }
  const t0 = [T[0], T[1], T[2]];
  const r0 = [0, 0, 0];
  perpendicular(t0, r0);
  R[0] = r0[0];
  R[1] = r0[1];
  R[2] = r0[2];
}

/** Double reflection from frame i to i + 1 (Wang et al. 2008, Algorithm 1). */
function transport(X: number[], T: number[], R: number[], N: number): void {
  for (let i = 0; i < N; i++) {
    const o = 3 * i;
    const v1x = X[o + 3] - X[o];
    const v1y = X[o + 4] - X[o + 1];
    const v1z = X[o + 5] - X[o + 2];
    const c1 = v1x * v1x + v1y * v1y + v1z * v1z;
    let rx = R[o];
    let ry = R[o + 1];
    let rz = R[o + 2];
    let tx = T[o];
    let ty = T[o + 1];
    let tz = T[o + 2];
    if (c1 > 0) {
      const kr = (2 / c1) * (v1x * rx + v1y * ry + v1z * rz);
      rx -= kr * v1x;
      ry -= kr * v1y;
      rz -= kr * v1z;
      const kt = (2 / c1) * (v1x * tx + v1y * ty + v1z * tz);
      tx -= kt * v1x;
      ty -= kt * v1y;
      tz -= kt * v1z;
    }
    const v2x = T[o + 3] - tx;
    const v2y = T[o + 4] - ty;
    const v2z = T[o + 5] - tz;
    const c2 = v2x * v2x + v2y * v2y + v2z * v2z;
    if (c2 > 1e-30) {
      const k = (2 / c2) * (v2x * rx + v2y * ry + v2z * rz);
      rx -= k * v2x;
      ry -= k * v2y;
      rz -= k * v2z;
    }
    // Re-orthonormalize against the new tangent (removes rounding drift, O(ε) per step).
    const d = rx * T[o + 3] + ry * T[o + 4] + rz * T[o + 5];
    rx -= d * T[o + 3];
    ry -= d * T[o + 4];
    rz -= d * T[o + 5];
    let m = Math.sqrt(rx * rx + ry * ry + rz * rz);
    if (!(m > 1e-12)) {
      const t1 = [T[o + 3], T[o + 4], T[o + 5]];
      const r1 = [0, 0, 0];
      perpendicular(t1, r1);
      [rx, ry, rz] = r1 as [number, number, number];
      m = 1;
    }
    R[o + 3] = rx / m;
    R[o + 4] = ry / m;
    R[o + 5] = rz / m;
  }
}

/** Rotates r (⟂ t) about unit t by angle a, in place at index o. */
function rotate(T: number[], R: number[], o: number, a: number): void {
  const c = Math.cos(a);
  const s = Math.sin(a);
  const tx = T[o];
  const ty = T[o + 1];
  const tz = T[o + 2];
  const rx = R[o];
  const ry = R[o + 1];
  const rz = R[o + 2];
  R[o] = rx * c + (ty * rz - tz * ry) * s;
  R[o + 1] = ry * c + (tz * rx - tx * rz) * s;
  R[o + 2] = rz * c + (tx * ry - ty * rx) * s;
}

function closeTwist(T: number[], R: number[], S: number[], N: number, L: number): void {
  const e = 3 * N;
  const align = T[0] * T[e] + T[1] * T[e + 1] + T[2] * T[e + 2];
  if (align < 1 - 1e-9) return; // the loop has a corner at its start: nothing to close
  // Signed angle φ from r_N to r_0 about t_0.
  const cx = R[e + 1] * R[2] - R[e + 2] * R[1];
  const cy = R[e + 2] * R[0] - R[e] * R[2];
  const cz = R[e] * R[1] - R[e + 1] * R[0];
  const phi = Math.atan2(
    cx * T[0] + cy * T[1] + cz * T[2],
    R[e] * R[0] + R[e + 1] * R[1] + R[e + 2] * R[2],
  );
  for (let i = 1; i <= N; i++) rotate(T, R, 3 * i, (phi * S[i]) / L);
}

function applyRoll<P extends Point>(
  T: number[],
  R: number[],
  S: number[],
  N: number,
  roll: number | number[],
  arc: ArcLength<P>,
): void {
  for (let i = 0; i <= N; i++) {
    let a: number;
    if (typeof roll === 'number') a = roll;
    else {
      const g = arc.tAt(S[i]);
      const k = Math.min(Math.floor(g), arc.segments - 1);
      const s0 = arc.sAt(k);
      const s1 = arc.sAt(k + 1);
      const u = s1 > s0 ? (S[i] - s0) / (s1 - s0) : 0;
      const r0 = roll[k];
      const r1 = roll[(k + 1) % roll.length];
      a = r0 * (1 - u) + r1 * u;
    }
    if (a !== 0) rotate(T, R, 3 * i, a);
  }
}

function frameFrom<P extends Point>(
  dim: 2 | 3,
  s: number,
  X: number[],
  T: number[],
  R: number[],
  i: number,
): Frame<P> {
  const o = 3 * i;
  const point = makePoint<P>(dim, X[o], X[o + 1], X[o + 2]);
  const tangent = makePoint<P>(dim, T[o], T[o + 1], T[o + 2]);
  const normal = makePoint<P>(dim, R[o], R[o + 1], R[o + 2]);
  const binormal =
    dim === 3
      ? {
          x: T[o + 1] * R[o + 2] - T[o + 2] * R[o + 1],
          y: T[o + 2] * R[o] - T[o] * R[o + 2],
          z: T[o] * R[o + 1] - T[o + 1] * R[o],
        }
      : undefined;
  return { s, point, tangent, normal, binormal } as unknown as Frame<P>;
}
