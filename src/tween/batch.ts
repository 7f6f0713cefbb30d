/**
 * The typed-array batch path: many one-number tweens (particles, instanced meshes) in a few
 * `Float64Array`s, updated by one tight loop with no per-item object.
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { resolveEasing } from '../timing/easing-input';
import type { EasingInput } from './keyframes';
import type { SchedulerSystem } from './scheduler';

/** Handles pack a slot id (22 bits) and a generation counter, so a stale handle is harmless. */
const ID_SPACE = 2 ** 22;

export interface TweenBatchOptions {
  /** The easing of every item (CSS text or a function; default linear). */
  readonly easing?: EasingInput;
  /** Remove items on the update that reaches their end (default false: they hold their end value). */
  readonly autoRemove?: boolean;
}

/**
 * A fixed-capacity batch of scalar tweens. Item k of the first `count` (dense, in no fixed
 * order) has its value in `values[k]` and its id in `ids[k]`; ids are stable for the item's
 * life and below `capacity`, so per-item data you keep can be indexed by id.
 *
 * Timing per item: value = lerp(from, to, easing(clamp((time − start) / duration, 0, 1)))
 * (one iteration, fill both); `duration` 0 jumps to `to` at `start`. Attach it to a
 * scheduler (`scheduler.attach(batch)`) or call `update(time)` yourself.
 * Throws RangeError for a capacity outside [1, 2^22] and on `add` when full.
 */
export class TweenBatch implements SchedulerSystem {
  readonly capacity: number;
  /** Current values, dense: `values[k]` for k < count. */
  readonly values: Float64Array;
  /** The id of the item at each dense index. */
  readonly ids: Int32Array;
  /** The time of the last update (ms); the default start of `add`. */
  time = 0;
  private _count = 0;
  private readonly from: Float64Array;
  private readonly to: Float64Array;
  private readonly start: Float64Array;
  private readonly inverse: Float64Array;
  private readonly dense: Int32Array; // id → dense index, or −1
  private readonly generation: Float64Array; // id → generation
  private readonly free: Int32Array; // stack of free ids
  private freeCount: number;
  private readonly easing: (x: number) => number;
  private readonly autoRemove: boolean;

  constructor(capacity: number, options: TweenBatchOptions = {}) {
    if (!Number.isInteger(capacity) || capacity < 1 || capacity > ID_SPACE) {
      rangeError('TweenBatch', 'capacity', `an integer in [1, ${ID_SPACE}]`, capacity);
    }
    this.capacity = capacity;
    this.values = new Float64Array(capacity);
    this.ids = new Int32Array(capacity);
    this.from = new Float64Array(capacity);
    this.to = new Float64Array(capacity);
    this.start = new Float64Array(capacity);
    this.inverse = new Float64Array(capacity);
    this.dense = new Int32Array(capacity).fill(-1);
    this.generation = new Float64Array(capacity);
    this.free = new Int32Array(capacity);
    for (let i = 0; i < capacity; i++) this.free[i] = capacity - 1 - i;
    this.freeCount = capacity;
    const easing = options.easing;
    if (easing !== undefined && typeof easing !== 'string' && typeof easing !== 'function') {
      typeError('TweenBatch', 'options.easing', 'a CSS easing string or a function', easing);
    }
    this.easing = resolveEasing(easing, undefined).easing;
    this.autoRemove = options.autoRemove ?? false;
  }

  /** How many items are in the batch. */
  get count(): number {
    return this._count;
  }

  /**
   * Adds an item going from `from` to `to` over `duration` ms, starting at `start` (default:
   * the last update time) plus `delay`. Writes its value at that start into `values` at once.
   * Returns its handle. Throws RangeError when full or for non-finite numbers / a negative
   * duration.
   */
  add(from: number, to: number, duration: number, delay = 0, start = this.time): number {
    assertFinite('TweenBatch.add', 'from', from);
    assertFinite('TweenBatch.add', 'to', to);
    assertFinite('TweenBatch.add', 'duration', duration);
    if (duration < 0) rangeError('TweenBatch.add', 'duration', 'a number ≥ 0', duration);
    assertFinite('TweenBatch.add', 'delay', delay);
    assertFinite('TweenBatch.add', 'start', start);
    if (this.freeCount === 0)
      rangeError('TweenBatch.add', 'count', `at most ${this.capacity}`, this._count + 1);
    const id = this.free[--this.freeCount] as number;
    const k = this._count++;
    this.dense[id] = k;
    this.ids[k] = id;
    this.from[k] = from;
    this.to[k] = to;
    this.start[k] = start + delay;
    this.inverse[k] = duration === 0 ? Number.POSITIVE_INFINITY : 1 / duration;
    this.values[k] = from;
    return (this.generation[id] as number) * ID_SPACE + id;
  }

  /** The dense index of a live handle, or −1 for a removed (stale) one. */
  indexOf(handle: number): number {
    const id = handle % ID_SPACE;
    if (!(id >= 0 && id < this.capacity) || this.generation[id] !== Math.floor(handle / ID_SPACE))
      return -1;
    return this.dense[id] as number;
  }

  /** Whether the handle is live. */
  has(handle: number): boolean {
    return this.indexOf(handle) >= 0;
  }

  /** The current value of a live handle, or undefined. */
  value(handle: number): number | undefined {
    const k = this.indexOf(handle);
    return k < 0 ? undefined : this.values[k];
  }

  /** Removes an item (swap-remove; O(1)); false for a stale handle. */
  remove(handle: number): boolean {
    const k = this.indexOf(handle);
    if (k < 0) return false;
    this.removeAt(k);
    return true;
  }

  private removeAt(k: number): void {
    const id = this.ids[k] as number;
    const last = --this._count;
    if (k !== last) {
      const moved = this.ids[last] as number;
      this.ids[k] = moved;
      this.dense[moved] = k;
      this.from[k] = this.from[last] as number;
      this.to[k] = this.to[last] as number;
      this.start[k] = this.start[last] as number;
      this.inverse[k] = this.inverse[last] as number;
      this.values[k] = this.values[last] as number;
    }
    this.dense[id] = -1;
    this.generation[id] = (this.generation[id] as number) + 1;
    this.free[this.freeCount++] = id;
  }

  /** Writes every item's value at `time` (ms). */
  update(time: number): void {
    this.time = time;
    const { from, to, start, inverse, values } = this;
    const easing = this.easing;
    const n = this._count;
    let done = 0;
    for (let k = 0; k < n; k++) {
      let p = (time - (start[k] as number)) * (inverse[k] as number);
      if (!(p > 0))
        p = 0; // also 0 · ∞ at the start of a zero-length item
      else if (p >= 1) {
        p = 1;
        done++;
      }
      const e = easing(p);
      values[k] = (from[k] as number) * (1 - e) + (to[k] as number) * e;
    }
    if (this.autoRemove && done > 0) {
      for (let k = this._count - 1; k >= 0; k--) {
        if ((time - (start[k] as number)) * (inverse[k] as number) >= 1) this.removeAt(k);
      }
    }
  }
}
