/**
 * Paths: chains of cubic segments with per-knot handle modes, and their edits.
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import type { BezierPath, Cubic, HandleMode, Point } from './types';
import { curveDimension, makePoint, pointDimension } from './validate';

/** Options of {@link path}. */
export interface PathOptions {
  /** The last segment ends where the first starts (default false). */
  readonly closed?: boolean;
  /** One mode for every knot, or one per knot (segments + 1 open, segments closed). Default `free`. */
  readonly modes?: HandleMode | readonly HandleMode[];
}

const MODES: readonly string[] = ['free', 'aligned', 'mirrored'];

/** Number of knots of a path with `n` segments. */
export function knotCount(n: number, closed: boolean): number {
  return closed ? n : n + 1;
}

function scaleOf(segments: readonly Cubic<Point>[]): number {
  const o = segments[0][0];
  let m = 0;
  for (const s of segments) {
    for (const p of s) m = Math.max(m, Math.hypot(p.x - o.x, p.y - o.y, (p.z ?? 0) - (o.z ?? 0)));
  }
  return m;
}

const same = (a: Point, b: Point, tol: number) =>
  Math.abs(a.x - b.x) <= tol &&
  Math.abs(a.y - b.y) <= tol &&
  Math.abs((a.z ?? 0) - (b.z ?? 0)) <= tol;

/**
 * Builds a path from cubic segments, each starting where the previous one ends (within 1e-12 of
 * the path's size; the shared knot is then taken from the earlier segment so joins are exact).
 * Each interior knot (and every knot of a closed path) gets a handle mode; modes other than
 * `free` are enforced at construction with the outgoing handle winning: `mirrored` sets the
 * incoming handle to 2·knot − out, `aligned` turns it onto the line through out and the knot,
 * keeping its length. Throws TypeError/RangeError for bad segments, gaps, or bad modes.
 */
export function path<P extends Point>(
  segments: readonly Cubic<P>[],
  options: PathOptions = {},
): BezierPath<P> {
  const fn = 'path';
  const input: unknown = segments;
  if (!Array.isArray(input)) typeError(fn, 'segments', 'an array of cubic segments', input);
  if (segments.length === 0) rangeError(fn, 'segments', 'a non-empty array', segments);
  let dim: 2 | 3 = 2;
  for (let i = 0; i < segments.length; i++) {
    const s = segments[i];
    const d = curveDimension(fn, `segments[${i}]`, s, 4);
    if (s.length !== 4) rangeError(fn, `segments[${i}]`, 'a cubic (4 points)', s);
    if (i === 0) dim = d;
    else if (d !== dim) typeError(fn, `segments[${i}]`, `${dim}D points like segments[0]`, s);
  }
  const closed = options.closed === true;
  const n = segments.length;
  const tol = 1e-12 * scaleOf(segments);
  const segs: P[][] = segments.map((s) => s.map((p) => makePoint<P>(dim, p.x, p.y, p.z ?? 0)));
  for (let i = 1; i <= n; i++) {
    if (i === n && !closed) break;
    const prev = segs[i - 1];
    const next = segs[i % n];
    if (!same(prev[3], next[0], tol)) {
      rangeError(
        fn,
        `segments[${i % n}][0]`,
        `the end point of segments[${i - 1}] (${prev[3].x}, ${prev[3].y}${dim === 3 ? `, ${prev[3].z}` : ''})`,
        next[0],
      );
    }
    next[0] = prev[3];
  }
  const k = knotCount(n, closed);
  const modes = readModes(fn, options.modes, k);
  let result: BezierPath<P> = { segments: segs as unknown as Cubic<P>[], closed, modes };
  for (let i = 0; i < k; i++) if (modes[i] !== 'free') result = enforce(result, i, 'out');
  return result;
}

function readModes(fn: string, modes: unknown, k: number): HandleMode[] {
  if (modes === undefined) return new Array<HandleMode>(k).fill('free');
  if (typeof modes === 'string') {
    if (!MODES.includes(modes))
      rangeError(fn, 'options.modes', "'free', 'aligned' or 'mirrored'", modes);
    return new Array<HandleMode>(k).fill(modes as HandleMode);
  }
  if (!Array.isArray(modes)) typeError(fn, 'options.modes', 'a mode or an array of modes', modes);
  if (modes.length !== k)
    rangeError(fn, 'options.modes', `an array of ${k} modes (one per knot)`, modes);
  modes.forEach((m, i) => {
    if (!MODES.includes(m))
      rangeError(fn, `options.modes[${i}]`, "'free', 'aligned' or 'mirrored'", m);
  });
  return modes.slice() as HandleMode[];
}

interface KnotRefs {
  /** Segment whose end is the knot, if any. */
  readonly before: number;
  /** Segment whose start is the knot, if any. */
  readonly after: number;
}

function refs(p: BezierPath<Point>, knot: number): KnotRefs {
  const n = p.segments.length;
  if (p.closed) return { before: (knot - 1 + n) % n, after: knot };
  return { before: knot - 1, after: knot < n ? knot : -1 };
}

function checkKnot(fn: string, p: BezierPath<Point>, knot: number) {
  assertFinite(fn, 'knot', knot);
  const k = knotCount(p.segments.length, p.closed);
  if (!Number.isInteger(knot) || knot < 0 || knot >= k)
    rangeError(fn, 'knot', `an integer in [0, ${k - 1}]`, knot);
}

function clone<P extends Point>(p: BezierPath<P>): P[][] {
  return p.segments.map((s) => s.slice());
}

/** Re-applies the knot's mode, moving the handle opposite to `winner`. */
function enforce<P extends Point>(
  p: BezierPath<P>,
  knot: number,
  winner: 'in' | 'out',
): BezierPath<P> {
  const mode = p.modes[knot];
  const { before, after } = refs(p, knot);
  if (mode === 'free' || before < 0 || after < 0) return p;
  const segs = clone(p);
  const k = segs[after][0];
  const dim = k.z === undefined ? 2 : 3;
  const moved = winner === 'out' ? segs[after][1] : segs[before][2];
  const other = winner === 'out' ? segs[before][2] : segs[after][1];
  const dx = moved.x - k.x;
  const dy = moved.y - k.y;
  const dz = (moved.z ?? 0) - (k.z ?? 0);
  let q: P;
  if (mode === 'mirrored') {
    q = makePoint<P>(dim, k.x - dx, k.y - dy, (k.z ?? 0) - dz);
  } else {
    const len = Math.hypot(dx, dy, dz);
    if (len === 0) return p;
    const keep = Math.hypot(other.x - k.x, other.y - k.y, (other.z ?? 0) - (k.z ?? 0)) / len;
    q = makePoint<P>(dim, k.x - dx * keep, k.y - dy * keep, (k.z ?? 0) - dz * keep);
  }
  if (winner === 'out') segs[before][2] = q;
  else segs[after][1] = q;
  return { segments: segs as unknown as Cubic<P>[], closed: p.closed, modes: p.modes };
}

/**
 * Moves one handle of a knot (`in`: the handle before it, `out`: the one after) and updates its
 * partner by the knot's mode (free: untouched; aligned: kept collinear, its length kept;
 * mirrored: kept opposite and equal). Returns a new path. Throws RangeError for a knot or side
 * that does not exist (the free ends of an open path have one handle), TypeError for a bad point.
 */
export function setHandle<P extends Point>(
  p: BezierPath<P>,
  knot: number,
  side: 'in' | 'out',
  to: P,
): BezierPath<P> {
  const fn = 'setHandle';
  checkKnot(fn, p, knot);
  if (side !== 'in' && side !== 'out') rangeError(fn, 'side', "'in' or 'out'", side);
  const dim = p.segments[0][0].z === undefined ? 2 : 3;
  if (pointDimension(fn, 'to', to) !== dim)
    typeError(fn, 'to', `a ${dim}D point like the path's`, to);
  const { before, after } = refs(p, knot);
  const seg = side === 'in' ? before : after;
  if (seg < 0)
    rangeError(fn, 'side', `a side knot ${knot} has (an end of an open path has one handle)`, side);
  const segs = clone(p);
  segs[seg][side === 'in' ? 2 : 1] = makePoint<P>(dim, to.x, to.y, to.z ?? 0);
  return enforce(
    { segments: segs as unknown as Cubic<P>[], closed: p.closed, modes: p.modes },
    knot,
    side,
  );
}

/** Moves a knot to `to`, carrying both of its handles by the same offset. Returns a new path. */
export function moveKnot<P extends Point>(p: BezierPath<P>, knot: number, to: P): BezierPath<P> {
  const fn = 'moveKnot';
  checkKnot(fn, p, knot);
  const dim = p.segments[0][0].z === undefined ? 2 : 3;
  if (pointDimension(fn, 'to', to) !== dim)
    typeError(fn, 'to', `a ${dim}D point like the path's`, to);
  const { before, after } = refs(p, knot);
  const segs = clone(p);
  const k = after >= 0 ? segs[after][0] : segs[before][3];
  const dx = to.x - k.x;
  const dy = to.y - k.y;
  const dz = (to.z ?? 0) - (k.z ?? 0);
  const shift = (q: P) => makePoint<P>(dim, q.x + dx, q.y + dy, (q.z ?? 0) + dz);
  const nk = shift(k);
  if (before >= 0) {
    segs[before][2] = shift(segs[before][2]);
    segs[before][3] = nk;
  }
  if (after >= 0) {
    segs[after][1] = shift(segs[after][1]);
    segs[after][0] = nk;
  }
  return { segments: segs as unknown as Cubic<P>[], closed: p.closed, modes: p.modes };
}

/** Changes a knot's handle mode and enforces it (the outgoing handle wins). Returns a new path. */
export function setMode<P extends Point>(
  p: BezierPath<P>,
  knot: number,
  mode: HandleMode,
): BezierPath<P> {
  checkKnot('setMode', p, knot);
  if (!MODES.includes(mode)) rangeError('setMode', 'mode', "'free', 'aligned' or 'mirrored'", mode);
  const modes = p.modes.slice();
  modes[knot] = mode;
  return enforce({ segments: p.segments, closed: p.closed, modes }, knot, 'out');
}
