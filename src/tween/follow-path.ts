/**
 * Motion along a curve or path at constant speed: the easing is applied to the distance
 * travelled, not to the curve parameter, so a linear easing moves at exactly uniform speed
 * whatever the spacing of the control points. Built on the geometry module's arc-length table
 * and rotation-minimizing frames (`arcLength`, `frames`).
 */
import { type Frame, type Frames, frames, type MutableFrame } from '../bezier/frames';
import type { BezierPath, Curve, Point, Point3 } from '../bezier/types';
import { rangeError, typeError } from '../internal/assert';
import { normalizeTiming } from '../timing/normalize';
import type { EffectTiming, NormalizedTiming } from '../timing/types';
import type { Effect } from './effect';

/** What a follower writes each frame (one object, reused: copy what you keep). */
export interface PathSample {
  /** Distance along the path (curve units). */
  s: number;
  /** Position, including `offset`. */
  readonly point: { x: number; y: number; z: number };
  /** Unit tangent (direction of travel). */
  readonly tangent: { x: number; y: number; z: number };
  /** Unit normal: in 2D the left normal; in 3D the rotation-minimizing "up" (with roll). */
  readonly normal: { x: number; y: number; z: number };
  /** tangent × normal in 3D; (0, 0, 0) in 2D. */
  readonly binormal: { x: number; y: number; z: number };
  /** 2D: the tangent's angle atan2(ty, tx) in degrees, plus `angleOffset`. 0 in 3D. */
  angle: number;
}

/**
 * The target of `followPath`: a function that receives the sample every frame, or an object
 * whose numeric `x`, `y` (and `z` for a 3D path) are written; with `rotate: 'auto'` in 2D its
 * `rotate` (degrees) too. An object's values from before the first write are put back when the
 * effect stops being in effect (fill `none` after the end, or cancel).
 */
export type PathTarget =
  | ((sample: PathSample) => void)
  | { x: number; y: number; z?: number; rotate?: number };

/** Options of {@link followPath}. */
export interface FollowPathOptions {
  /** `'auto'`: 2D targets turn with the tangent (the object's `rotate`, in degrees). Default off. */
  readonly rotate?: 'auto' | false;
  /** Degrees added to the automatic angle (e.g. 90 for a sprite drawn pointing up). Default 0. */
  readonly angleOffset?: number;
  /** 3D: the initial up vector the rotation-minimizing frame starts from (default y up). */
  readonly up?: Point3;
  /**
   * 3D: roll about the tangent in radians, on top of the rotation-minimizing frame: one number,
   * or one per knot (segments + 1 when open, segments when closed), interpolated by distance.
   */
  readonly roll?: number | readonly number[];
  /**
   * An offset in the moving frame: `x` along the tangent, `y` along the normal, `z` along the
   * binormal (e.g. a camera 2 units above its rail: `{ x: 0, y: 2, z: 0 }`). Default none.
   */
  readonly offset?: { readonly x?: number; readonly y?: number; readonly z?: number };
  /**
   * `'distance'` (default): eased progress × length is the distance travelled, constant speed.
   * `'parameter'`: eased progress × segments is the curve parameter, for curves whose
   * parameter is time (a `projectileArc` curve followed physically).
   */
  readonly by?: 'distance' | 'parameter';
  /** Accuracy of the arc-length table (relative to the length; default that of `arcLength`). */
  readonly accuracy?: number;
  /** Largest distance between precomputed frames (curve units; default 20 frames per segment). */
  readonly spacing?: number;
}

function finiteOption(name: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    typeError('followPath', `options.${name}`, 'a finite number', value);
  }
  return value;
}

/**
 * A path follower: an `Effect` for `scheduler.play(effect)` (or a timeline). `apply(progress)`
 * computes s = progress × length (clamped, or wrapped on a closed path), reads the frame at s
 * and writes the target. Allocation-free per frame.
 */
export class PathEffect<P extends Point = Point> implements Effect {
  readonly timing: NormalizedTiming;
  /** The precomputed frames (and, as `frames.arc`, the arc-length table). */
  readonly frames: Frames<P>;
  /** The last sample written. */
  readonly sample: PathSample;
  private readonly target: PathTarget;
  private readonly out: MutableFrame<P>;
  private readonly dim: 2 | 3;
  private readonly rotate: boolean;
  private readonly angleOffset: number;
  private readonly ox: number;
  private readonly oy: number;
  private readonly oz: number;
  private readonly byParameter: boolean;
  private saved:
    | { x: number; y: number; z: number | undefined; rotate: number | undefined }
    | undefined;

  constructor(
    target: PathTarget,
    path: Curve<P> | BezierPath<P>,
    timing: NormalizedTiming,
    options: FollowPathOptions,
  ) {
    const fn = 'followPath';
    if (typeof target !== 'function' && (typeof target !== 'object' || target === null)) {
      typeError(fn, 'target', 'a function or an object with x and y', target);
    }
    if (typeof options !== 'object' || options === null)
      typeError(fn, 'options', 'an object', options);
    if (options.rotate !== undefined && options.rotate !== false && options.rotate !== 'auto') {
      rangeError(fn, 'options.rotate', '"auto" or false', options.rotate);
    }
    if (options.by !== undefined && options.by !== 'distance' && options.by !== 'parameter') {
      rangeError(fn, 'options.by', '"distance" or "parameter"', options.by);
    }
    const offset = options.offset ?? {};
    this.ox = finiteOption('offset.x', offset.x ?? 0);
    this.oy = finiteOption('offset.y', offset.y ?? 0);
    this.oz = finiteOption('offset.z', offset.z ?? 0);
    this.angleOffset = finiteOption('angleOffset', options.angleOffset ?? 0);
    this.timing = timing;
    this.target = target;
    this.frames = frames<P>(path, {
      ...(options.accuracy === undefined ? {} : { accuracy: options.accuracy }),
      ...(options.spacing === undefined ? {} : { spacing: options.spacing }),
      ...(options.up === undefined ? {} : { up: options.up }),
      ...(options.roll === undefined ? {} : { roll: options.roll }),
    });
    this.dim = this.frames.arc.dimension;
    if (typeof target === 'object') {
      for (const key of this.dim === 3 ? ['x', 'y', 'z'] : ['x', 'y']) {
        const v = (target as Record<string, unknown>)[key];
        if (typeof v !== 'number') typeError(fn, `target.${key}`, 'a number', v);
      }
    }
    this.rotate = options.rotate === 'auto';
    this.byParameter = options.by === 'parameter';
    const zero = (): P => (this.dim === 3 ? { x: 0, y: 0, z: 0 } : { x: 0, y: 0 }) as P;
    this.out = {
      s: 0,
      point: zero(),
      tangent: zero(),
      normal: zero(),
      ...(this.dim === 3 ? { binormal: { x: 0, y: 0, z: 0 } } : {}),
    } as MutableFrame<P>;
    this.sample = {
      s: 0,
      point: { x: 0, y: 0, z: 0 },
      tangent: { x: 0, y: 0, z: 0 },
      normal: { x: 0, y: 0, z: 0 },
      binormal: { x: 0, y: 0, z: 0 },
      angle: 0,
    };
  }

  /** Writes the target at eased progress p (distance p × length, or parameter p × segments). */
  apply(progress: number): void {
    const arc = this.frames.arc;
    let s: number;
    if (this.byParameter) {
      const t = progress * arc.segments;
      s = arc.sAt(Math.min(Math.max(t, 0), arc.segments));
    } else s = progress * arc.length;
    const f = this.frames.frameAt(s, this.out) as Frame<P>;
    const sample = this.sample;
    const { point, tangent, normal, binormal } = sample;
    sample.s = f.s;
    tangent.x = f.tangent.x;
    tangent.y = f.tangent.y;
    tangent.z = f.tangent.z ?? 0;
    normal.x = f.normal.x;
    normal.y = f.normal.y;
    normal.z = f.normal.z ?? 0;
    const b = this.out.binormal;
    binormal.x = b ? b.x : 0;
    binormal.y = b ? b.y : 0;
    binormal.z = b ? b.z : 0;
    const ox = this.ox;
    const oy = this.oy;
    const oz = this.oz;
    point.x = f.point.x + ox * tangent.x + oy * normal.x + oz * binormal.x;
    point.y = f.point.y + ox * tangent.y + oy * normal.y + oz * binormal.y;
    point.z = (f.point.z ?? 0) + ox * tangent.z + oy * normal.z + oz * binormal.z;
    sample.angle =
      this.dim === 2 ? (Math.atan2(tangent.y, tangent.x) * 180) / Math.PI + this.angleOffset : 0;
    const target = this.target;
    if (typeof target === 'function') {
      target(sample);
      return;
    }
    if (!this.saved) {
      this.saved = { x: target.x, y: target.y, z: target.z, rotate: target.rotate };
    }
    target.x = point.x;
    target.y = point.y;
    if (this.dim === 3) target.z = point.z;
    if (this.rotate && this.dim === 2) target.rotate = sample.angle;
  }

  /** Puts back an object target's values from before the first write. */
  clear(): void {
    const saved = this.saved;
    const target = this.target;
    if (!saved || typeof target === 'function') return;
    this.saved = undefined;
    target.x = saved.x;
    target.y = saved.y;
    if (this.dim === 3) target.z = saved.z as number;
    if (this.rotate && this.dim === 2) {
      if (saved.rotate === undefined) delete target.rotate;
      else target.rotate = saved.rotate;
    }
  }
}

/**
 * Moves `target` along a curve (any degree) or path, 2D or 3D, at constant speed: the easing
 * is applied to the distance, s(progress) = progress × length, through the arc-length table
 * (along-path error ≤ accuracy × length; default 1e-8). `rotate: 'auto'` turns a 2D target with
 * the tangent (plus `angleOffset`); in 3D every sample carries the rotation-minimizing frame
 * (tangent, normal, binormal; double reflection, seeded by `up`, plus `roll`), which does not
 * flip on straight or vertical parts. `timing` is a duration (ms) or an `EffectTiming`.
 * Returns the effect: play it with `scheduler.play(effect, { onComplete, … })` or add it to a
 * timeline.
 *
 * @example
 * const rail = followPath((f) => camera.position.set(f.point.x, f.point.y, f.point.z),
 *   track, { duration: 8000, easing: 'ease-in-out' }, { up: { x: 0, y: 1, z: 0 } });
 * scheduler.play(rail);
 * @throws TypeError/RangeError for a bad target, path, timing or option.
 */
export function followPath<P extends Point>(
  target: PathTarget,
  path: Curve<P> | BezierPath<P>,
  timing: EffectTiming | number,
  options: FollowPathOptions = {},
): PathEffect<P> {
  const normalized = normalizeTiming(typeof timing === 'number' ? { duration: timing } : timing);
  return new PathEffect<P>(target, path, normalized, options);
}
