/**
 * `animate(element, keyframes, timing)`: CSS properties, transform channels, colors, custom
 * properties and numbers inside strings, on the tween runtime's Scheduler, with one batched
 * write pass per frame.
 *
 * ## Per frame
 * 1. The scheduler samples every tween. A DOM effect's `apply` computes its values and stores
 *    them in the element's record; it writes nothing. Start values that were not given are read
 *    here, on the effect's first `apply` (once), so every read of a frame happens before any
 *    write of that frame.
 * 2. The write pass (a `SchedulerSystem`, run after all tweens have applied) writes every
 *    changed property of every element, and one composed `transform` per element.
 *
 * ## Ownership
 * A property (or a transform channel) of an element is written by the newest casteljau
 * animation of it: a new animation takes it over from an older one (which stops writing that
 * property and keeps its others), and starts from its current value when no start is given.
 * That is the interrupt: `animate(panel, { x: 0 }, 300)` in the middle of a slide-in reverses it
 * from where it is.
 *
 * ## Ending
 * When the effect stops being in effect (fill `none` after the end, or `cancel()`), each
 * property it still owns gets back the inline value it had before the effect's first write
 * (written immediately). With `commit: true`, an effect that reached its end instead leaves its
 * final values in the inline style.
 */
import { computeTiming } from '../timing/compute';
import type { NormalizedTiming } from '../timing/types';
import { type Clock, rafClock } from '../tween/clock';
import { documentScheduler } from '../tween/document';
import type { Effect } from '../tween/effect';
import type { AnimateOptions, Scheduler, SchedulerSystem, Tween } from '../tween/scheduler';
import type { ColorSpace } from './color';
import { complexInterpolator } from './complex';
import {
  CHANNEL_BIT,
  CHANNEL_UNIT,
  composeParts,
  identityParts,
  isTransformChannel,
  type TransformChannel,
  type TransformParts,
} from './transform';
import { type Dimension, dimensionInterpolator, parseDimension } from './units';

/** What `animate` needs of an element: its inline style (and, to read start values, its window). */
export interface AnimatableElement {
  readonly style: CSSStyleDeclaration;
  readonly ownerDocument?: Document | null;
}

/** A keyframe value: a number (px for lengths, deg for angles, unitless where CSS is) or CSS text. */
export type DomValue = number | string;

/**
 * Property-indexed keyframes: `{ x: [0, 100], opacity: [0, 1], backgroundColor: 'red' }`.
 * A list gives evenly spaced keyframes (`null` as the first one: the current value); a single
 * value is the end, starting from the current value. Property names are camelCase
 * (`backgroundColor`), kebab-case (`background-color`), custom properties (`--accent`) or one
 * of the transform channels `x`, `y`, `z`, `scale`, `scaleX`, `scaleY`, `rotate`, `skewX`,
 * `skewY`.
 */
export type DomKeyframes = Readonly<Record<string, DomValue | readonly (DomValue | null)[]>>;

/** The options of {@link animate}: Web Animations timing, playback, callbacks, plus: */
export interface DomAnimateOptions extends AnimateOptions {
  /**
   * The scheduler that plays it (default: the element's document's `documentScheduler`, created
   * on first use and driven by `document.timeline` time).
   */
  readonly scheduler?: Scheduler;
  /** Leave the final values in the inline style once the end is reached (default false). */
  readonly commit?: boolean;
  /** Where colors are mixed: `srgb` (default; what CSS does) or `oklab`. */
  readonly colorSpace?: ColorSpace;
}

/** CSS properties whose bare numbers have no unit. */
const UNITLESS: ReadonlySet<string> = new Set([
  'opacity',
  'z-index',
  'font-weight',
  'line-height',
  'flex-grow',
  'flex-shrink',
  'order',
  'zoom',
  'fill-opacity',
  'stroke-opacity',
  'flood-opacity',
  'stop-opacity',
  'stroke-miterlimit',
  'orphans',
  'widows',
  'columns',
  'column-count',
  'tab-size',
  'aspect-ratio',
]);

function kebab(name: string): string {
  if (name.startsWith('--') || name.includes('-')) return name;
  return name.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
}

type Interp = (p: number) => string;

/** Interpolators between successive keyframes, evenly spaced; extrapolates beyond the ends. */
function piecewise(parts: readonly Interp[]): Interp {
  if (parts.length === 1) return parts[0] as Interp;
  const n = parts.length;
  return (p) => {
    const x = p * n;
    let k = Math.floor(x);
    if (k < 0) k = 0;
    else if (k >= n) k = n - 1;
    return (parts[k] as Interp)(x - k);
  };
}

function numericPiecewise(values: readonly number[]): (p: number) => number {
  const n = values.length - 1;
  return (p) => {
    const x = p * n;
    let k = Math.floor(x);
    if (k < 0) k = 0;
    else if (k >= n) k = n - 1;
    const u = x - k;
    return (values[k] as number) * (1 - u) + (values[k + 1] as number) * u;
  };
}

function styleInterp(name: string, a: DomValue, b: DomValue, space: ColorSpace): Interp {
  const unit = UNITLESS.has(name) || name.startsWith('--') ? '' : 'px';
  const da = tryDimension(a);
  const db = tryDimension(b);
  if (da && db) return dimensionInterpolator(da, db, unit);
  return complexInterpolator(String(a), String(b), space);
}

function tryDimension(value: DomValue): Dimension | undefined {
  if (typeof value === 'number') return { value, unit: '' };
  try {
    return parseDimension(value);
  } catch {
    return undefined;
  }
}

/** One element's animated state, shared by every casteljau animation of it. */
interface ElementRecord {
  readonly element: AnimatableElement;
  readonly parts: TransformParts;
  readonly owners: (DomEffect | undefined)[];
  /** The inline `transform` before casteljau first wrote it. */
  transformBefore: string | undefined;
  transformDirty: boolean;
  /** The last transform text casteljau wrote (undefined: none yet). */
  transformWritten: string | undefined;
  readonly slots: Map<string, StyleSlot>;
  readonly dirtySlots: StyleSlot[];
  queued: boolean;
}

interface StyleSlot {
  readonly name: string;
  value: string;
  owner: DomEffect | undefined;
  dirty: boolean;
  /** The last text casteljau wrote (undefined: none yet). */
  written: string | undefined;
}

const records = new WeakMap<AnimatableElement, ElementRecord>();

function recordOf(element: AnimatableElement): ElementRecord {
  let r = records.get(element);
  if (!r) {
    r = {
      element,
      parts: identityParts(),
      owners: [],
      transformBefore: undefined,
      transformDirty: false,
      transformWritten: undefined,
      slots: new Map(),
      dirtySlots: [],
      queued: false,
    };
    records.set(element, r);
  }
  return r;
}

function channelIndex(channel: TransformChannel): number {
  return Math.log2(CHANNEL_BIT[channel]);
}

/** Writes one element's pending values (the write pass, and immediate restores). */
function flushRecord(r: ElementRecord): void {
  const style = r.element.style;
  const dirty = r.dirtySlots;
  for (let i = 0; i < dirty.length; i++) {
    const slot = dirty[i] as StyleSlot;
    slot.dirty = false;
    const value = slot.value;
    // Text equal to what casteljau wrote last (a color that rounds the same) is not rewritten.
    if (value === slot.written) continue;
    slot.written = value;
    // The CSSOM attribute (style['background-color'] = …) takes Chromium's fast generated
    // setter; custom properties have none. Either way '' removes the declaration.
    if (slot.name.startsWith('--')) {
      if (value === '') style.removeProperty(slot.name);
      else style.setProperty(slot.name, value);
    } else (style as unknown as Record<string, string>)[slot.name] = value;
  }
  dirty.length = 0;
  if (r.transformDirty) {
    r.transformDirty = false;
    const before = r.transformBefore ?? '';
    const text = r.parts.used === 0 ? before : composeParts(r.parts);
    if (text === r.transformWritten) return;
    r.transformWritten = text;
    style.transform = text;
  }
}

/**
 * The write pass of one scheduler: attached while it has something to write, so it runs after
 * every tween of a tick has applied. Writes made outside a tick (`finish()`, which samples at
 * once) are drained by a microtask instead, still in one pass.
 */
class DomWriter implements SchedulerSystem {
  readonly scheduler: Scheduler;
  private readonly queue: ElementRecord[] = [];
  private detach: (() => void) | undefined;
  private drainQueued = false;
  private readonly drain = (): void => {
    this.drainQueued = false;
    this.write();
  };

  constructor(scheduler: Scheduler) {
    this.scheduler = scheduler;
  }

  /** Queues an element for this frame's write pass. */
  mark(r: ElementRecord): void {
    if (!r.queued) {
      r.queued = true;
      this.queue.push(r);
    }
    // Picked up by the scheduler in this same tick: systems run after every tween has applied.
    if (!this.detach) this.detach = this.scheduler.attach(this);
    if (!this.drainQueued) {
      this.drainQueued = true;
      queueMicrotask(this.drain);
    }
  }

  update(): void {
    if (this.queue.length === 0) {
      // A frame with nothing to write: stop running until an effect writes again.
      const detach = this.detach;
      this.detach = undefined;
      detach?.();
      return;
    }
    this.write();
  }

  private write(): void {
    const queue = this.queue;
    for (let i = 0; i < queue.length; i++) {
      const r = queue[i] as ElementRecord;
      r.queued = false;
      flushRecord(r);
    }
    queue.length = 0;
  }
}

const writers = new WeakMap<Scheduler, DomWriter>();

function writerOf(scheduler: Scheduler): DomWriter {
  let w = writers.get(scheduler);
  if (!w) {
    w = new DomWriter(scheduler);
    writers.set(scheduler, w);
  }
  return w;
}

/** One animated property of one effect. */
interface Track {
  /** Kebab-case CSS name, or the channel. */
  readonly name: string;
  readonly channel: TransformChannel | undefined;
  /** The channel's index in the element's owner list (-1 for a style property). */
  readonly index: number;
  /** The keyframe values; a null first value is the current value. */
  readonly values: readonly (DomValue | null)[];
  interp: Interp | undefined;
  scale: ((p: number) => number) | undefined;
  slot: StyleSlot | undefined;
  /** What was there before the first write: CSS text, or the channel's text/number and used bit. */
  before: string | number;
  beforeUsed: boolean;
}

/**
 * A keyframe effect on one element (an `Effect` of the tween runtime). Created by
 * {@link animate}; exported for timelines that compose DOM effects.
 */
export class DomEffect implements Effect {
  readonly element: AnimatableElement;
  readonly timing: NormalizedTiming;
  private readonly tracks: Track[];
  private readonly writer: DomWriter;
  private readonly commit: boolean;
  private readonly space: ColorSpace;
  private readonly record: ElementRecord;
  private built = false;
  private owning = false;
  /** @internal The playing tween, to tell an end from a cancel. */
  tween: Tween | undefined;

  constructor(
    element: AnimatableElement,
    keyframes: DomKeyframes,
    timing: NormalizedTiming,
    scheduler: Scheduler,
    options: { readonly commit?: boolean; readonly colorSpace?: ColorSpace } = {},
  ) {
    if (typeof element !== 'object' || element === null || typeof element.style !== 'object') {
      throw new TypeError(
        `animate: element must be an element with a style, got ${element === null ? 'null' : typeof element}`,
      );
    }
    if (typeof keyframes !== 'object' || keyframes === null || Array.isArray(keyframes)) {
      throw new TypeError('animate: keyframes must be an object of property-indexed values');
    }
    const space = options.colorSpace ?? 'srgb';
    if (space !== 'srgb' && space !== 'oklab') {
      throw new RangeError(
        `animate: options.colorSpace must be "srgb" or "oklab", got ${JSON.stringify(space)}`,
      );
    }
    this.element = element;
    this.timing = timing;
    this.writer = writerOf(scheduler);
    this.commit = options.commit === true;
    this.space = space;
    this.record = recordOf(element);
    this.tracks = [];
    for (const key of Object.keys(keyframes)) {
      const raw = keyframes[key];
      const list: readonly (DomValue | null)[] = Array.isArray(raw) ? raw : [null, raw as DomValue];
      if (list.length === 0) throw new RangeError(`animate: keyframes.${key} must not be empty`);
      const values = list.length === 1 ? [null, list[0] as DomValue | null] : list;
      values.forEach((v, i) => {
        if (v === null && i === 0) return;
        if (typeof v === 'number' ? !Number.isFinite(v) : typeof v !== 'string') {
          throw new TypeError(
            `animate: keyframes.${key}[${i}] must be a finite number or CSS text, got ${String(v)}`,
          );
        }
      });
      const channel = isTransformChannel(key) ? key : undefined;
      if (channel) {
        for (const v of values) {
          if (v === null) continue;
          const d = parseDimension(v); // throws SyntaxError for bad text
          const scale = channel === 'scale' || channel === 'scaleX' || channel === 'scaleY';
          if (scale && d.unit !== '') {
            throw new RangeError(
              `animate: keyframes.${key} must be unitless numbers, got ${JSON.stringify(v)}`,
            );
          }
        }
      }
      this.tracks.push({
        name: channel ?? kebab(key),
        channel,
        index: channel ? channelIndex(channel) : -1,
        values,
        interp: undefined,
        scale: undefined,
        slot: undefined,
        before: '',
        beforeUsed: false,
      });
    }
  }

  /**
   * Entering effect: take the properties over and record what was there; on the first entry
   * also read the missing start values (once) and build the interpolators.
   */
  private acquire(): void {
    const r = this.record;
    const parts = r.parts;
    const first = !this.built;
    this.built = true;
    this.owning = true;
    let computed: CSSStyleDeclaration | undefined;
    for (const track of this.tracks) {
      const channel = track.channel;
      if (channel) {
        if (r.transformBefore === undefined) {
          r.transformBefore = r.element.style.getPropertyValue('transform');
        }
        track.before = parts[channel];
        track.beforeUsed = (parts.used & CHANNEL_BIT[channel]) !== 0;
        r.owners[track.index] = this;
        if (!first) continue;
        const values = track.values.map((v) => (v === null ? parts[channel] : v));
        if (channel === 'scale' || channel === 'scaleX' || channel === 'scaleY') {
          track.scale = numericPiecewise(values.map((v) => parseDimension(v).value));
        } else {
          const unit = CHANNEL_UNIT[channel];
          const dims = values.map((v) => parseDimension(v));
          const segments: Interp[] = [];
          for (let k = 0; k + 1 < dims.length; k++) {
            segments.push(
              dimensionInterpolator(dims[k] as Dimension, dims[k + 1] as Dimension, unit),
            );
          }
          track.interp = piecewise(segments);
        }
        continue;
      }
      let slot = r.slots.get(track.name);
      if (!slot) {
        const value = r.element.style.getPropertyValue(track.name);
        slot = { name: track.name, value, owner: undefined, dirty: false, written: undefined };
        r.slots.set(track.name, slot);
      }
      track.slot = slot;
      track.before = slot.owner ? slot.value : r.element.style.getPropertyValue(track.name);
      const owned = slot.owner !== undefined;
      slot.owner = this;
      if (!first) continue;
      let from = track.values[0] ?? null;
      if (from === null) {
        if (owned) from = slot.value;
        else {
          computed ??= readComputed(r.element);
          from = computed ? computed.getPropertyValue(track.name) : '';
        }
      }
      const values = [from, ...track.values.slice(1)] as DomValue[];
      const segments: Interp[] = [];
      for (let k = 0; k + 1 < values.length; k++) {
        segments.push(
          styleInterp(track.name, values[k] as DomValue, values[k + 1] as DomValue, this.space),
        );
      }
      track.interp = piecewise(segments);
    }
  }

  apply(progress: number): void {
    if (!this.owning) this.acquire();
    const r = this.record;
    const parts = r.parts;
    const tracks = this.tracks;
    let wrote = false;
    for (let i = 0; i < tracks.length; i++) {
      const track = tracks[i] as Track;
      const channel = track.channel;
      if (channel) {
        const bit = CHANNEL_BIT[channel];
        if (r.owners[track.index] !== this) continue;
        if (track.scale)
          (parts as unknown as Record<string, number>)[channel] = track.scale(progress);
        else
          (parts as unknown as Record<string, string>)[channel] = (track.interp as Interp)(
            progress,
          );
        parts.used |= bit;
        r.transformDirty = true;
        wrote = true;
        continue;
      }
      const slot = track.slot as StyleSlot;
      if (slot.owner !== this) continue;
      slot.value = (track.interp as Interp)(progress);
      if (!slot.dirty) {
        slot.dirty = true;
        r.dirtySlots.push(slot);
      }
      wrote = true;
    }
    if (wrote) this.writer.mark(r);
  }

  clear(): void {
    if (!this.owning) return;
    const r = this.record;
    const parts = r.parts;
    const end = this.commit ? this.boundaryProgress() : undefined;
    if (end !== undefined) this.apply(end);
    else {
      for (const track of this.tracks) {
        const channel = track.channel;
        if (channel) {
          if (r.owners[track.index] !== this) continue;
          r.owners[track.index] = undefined;
          (parts as unknown as Record<string, string | number>)[channel] = track.before;
          if (!track.beforeUsed) parts.used &= ~CHANNEL_BIT[channel];
          r.transformDirty = true;
          continue;
        }
        const slot = track.slot as StyleSlot;
        if (slot.owner !== this) continue;
        slot.owner = undefined;
        slot.value = track.before as string;
        if (!slot.dirty) {
          slot.dirty = true;
          r.dirtySlots.push(slot);
        }
      }
    }
    // Release the properties, then write now (a cancel outside a frame must show at once).
    this.owning = false;
    for (const track of this.tracks) {
      if (track.channel) {
        if (r.owners[track.index] === this) r.owners[track.index] = undefined;
      } else if (track.slot?.owner === this) track.slot.owner = undefined;
    }
    flushRecord(r);
  }

  /**
   * With `commit`: the progress at the boundary the tween reached (its end playing forwards,
   * its start backwards), or undefined when it stopped inside (a cancel mid-way).
   */
  private boundaryProgress(): number | undefined {
    const local = this.tween?.currentTime;
    if (local === null || local === undefined) return undefined;
    const t = this.timing;
    const after = Math.max(Math.min(t.delay + t.activeDuration, t.endTime), 0);
    const before = Math.max(Math.min(t.delay, t.endTime), 0);
    const rate = this.tween?.playbackRate ?? 1;
    let at: number;
    if (local >= after && rate >= 0) at = after;
    else if (local <= before && rate < 0) at = before;
    else return undefined;
    const held = computeTiming({ ...t, fill: 'both' }, at, { playbackRate: rate });
    return held.progress ?? undefined;
  }
}

function readComputed(element: AnimatableElement): CSSStyleDeclaration | undefined {
  const view = element.ownerDocument?.defaultView;
  if (!view || typeof view.getComputedStyle !== 'function') return undefined;
  return view.getComputedStyle(element as unknown as Element);
}

/**
 * A clock whose time is `document.timeline.currentTime`, read once per animation frame: the
 * time line CSS animations and Web Animations run on, so a casteljau animation and a CSS one
 * started in the same frame stay in step. Touches no DOM global until a scheduler starts it;
 * throws a TypeError then if there is no `requestAnimationFrame`.
 */
export function documentTimelineClock(): Clock {
  return rafClock({ source: 'document-timeline' });
}

/**
 * Animates CSS properties of an element, as CSS does, and returns the playing `Tween` (play,
 * pause, seek with `currentTime`, reverse, finish, cancel, `finished`, callbacks).
 *
 * `keyframes`: see {@link DomKeyframes}. Values: lengths in `px`, `%`, `em`, `rem`, `vw`, `vh`
 * (mixed units interpolate through `calc()`), unitless numbers, colors (hex, `rgb()`, `hsl()`,
 * named; mixed premultiplied in sRGB as CSS does, or in OKLab with `colorSpace: 'oklab'`),
 * and any text whose numbers and colors line up (`box-shadow`, `filter`, custom properties);
 * anything else flips at the halfway point, as CSS does for discrete values.
 * Transform channels are composed into one `transform` per element per frame, in the order
 * `translate rotate skewX skewY scale` (see `composeTransform`); a channel's start value is its
 * current casteljau value (identity at first), not a decomposition of the computed matrix.
 * `timing`: a duration in ms or {@link DomAnimateOptions}.
 *
 * @throws TypeError for a bad element, keyframe value or option; SyntaxError for a transform
 *   value that is not a number with a unit; whatever `normalizeTiming` throws for the timing.
 */
export function animate(
  element: AnimatableElement,
  keyframes: DomKeyframes,
  timing?: number | DomAnimateOptions,
): Tween {
  const options: DomAnimateOptions =
    typeof timing === 'number' ? { duration: timing } : (timing ?? {});
  const scheduler = options.scheduler ?? documentScheduler(element.ownerDocument ?? undefined);
  const effect = new DomEffect(
    element,
    keyframes,
    scheduler.normalize(options),
    scheduler,
    options,
  );
  const tween = scheduler.play(effect, options);
  effect.tween = tween;
  return tween;
}
