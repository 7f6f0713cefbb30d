/**
 * Keyframe effects on plain objects: Web Animations keyframes (web-animations-1 §5.3, "the
 * effect value of a keyframe effect") for numeric properties and arrays of numbers.
 */
import type { BeforeFlagEasingFunction, EasingFunction } from '../easing/types';
import { typeError } from '../internal/assert';
import { resolveEasing } from '../timing/easing-input';
import type { NormalizedTiming } from '../timing/types';
import type { Effect } from './effect';
import { lerp } from './interpolate';

/** A keyframe value: a number, or an array of numbers animated element by element. */
export type KeyframeValue = number | readonly number[];

/** An easing as the user writes it: CSS text or a function. */
export type EasingInput = string | EasingFunction | BeforeFlagEasingFunction;

/** One keyframe of a keyframe list: property values plus an optional `offset` and `easing`. */
export interface Keyframe {
  /** Position in [0, 1] of this keyframe within the iteration; spaced evenly when omitted. */
  readonly offset?: number | null | undefined;
  /** Easing from this keyframe to the next (default linear). */
  readonly easing?: EasingInput | undefined;
  readonly [property: string]: KeyframeValue | EasingInput | null | undefined;
}

/**
 * Property-indexed keyframes: each property lists its values (`{ x: [0, 100] }`; a single value
 * is a "to" keyframe starting from the current value). `offset` and `easing` may be lists.
 */
export interface PropertyIndexedKeyframes {
  readonly offset?: number | readonly (number | null)[] | null | undefined;
  readonly easing?: EasingInput | readonly EasingInput[] | undefined;
  readonly [property: string]:
    | KeyframeValue
    | readonly KeyframeValue[]
    | EasingInput
    | readonly EasingInput[]
    | readonly (number | null)[]
    | null
    | undefined;
}

/** `{ from: { x: 0 }, to: { x: 100 } }`: either side may be omitted (it is then the current value). */
export interface FromTo {
  readonly from?: Readonly<Record<string, KeyframeValue>>;
  readonly to?: Readonly<Record<string, KeyframeValue>>;
}

/** Every keyframe form `animate` accepts. */
export type Keyframes = readonly Keyframe[] | PropertyIndexedKeyframes | FromTo;

const FN = 'animate';

/** A property's keyframe before the implicit ends are filled in. */
interface RawKeyframe {
  offset: number;
  value: KeyframeValue | undefined; // undefined: the underlying value
  easing: BeforeFlagEasingFunction | undefined;
}

function toEasing(input: unknown): BeforeFlagEasingFunction | undefined {
  if (input === undefined || input === 'linear') return undefined;
  if (typeof input !== 'string' && typeof input !== 'function') {
    typeError(FN, 'easing', 'a CSS easing string or an easing function', input);
  }
  return resolveEasing(input as EasingInput, undefined).easing;
}

function isVector(value: unknown): value is readonly number[] {
  return Array.isArray(value);
}

function checkValue(property: string, value: unknown): KeyframeValue {
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) typeError(FN, `keyframes.${property}`, 'a finite number', value);
    return value;
  }
  if (isVector(value)) {
    for (const v of value) {
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        typeError(FN, `keyframes.${property}`, 'an array of finite numbers', value);
      }
    }
    return value;
  }
  return typeError(FN, `keyframes.${property}`, 'a number or an array of numbers', value);
}

/**
 * web-animations-1 §5.3.3 "compute missing keyframe offsets": a missing first offset is 0, a
 * missing last one 1 (a lone keyframe: 1), and the missing ones between two known offsets are
 * spaced evenly. Throws a TypeError for offsets outside [0, 1] or out of order.
 */
function computeOffsets(offsets: readonly (number | null | undefined)[]): number[] {
  const n = offsets.length;
  const out: number[] = new Array(n);
  let previous = 0;
  for (let i = 0; i < n; i++) {
    const o = offsets[i];
    if (o === null || o === undefined) continue;
    if (typeof o !== 'number' || !(o >= 0 && o <= 1)) {
      typeError(FN, 'offset', 'a number in [0, 1]', o);
    }
    if (o < previous) typeError(FN, 'offset', `offsets in increasing order (≥ ${previous})`, o);
    previous = o;
  }
  const known: (number | undefined)[] = offsets.map((o) => (typeof o === 'number' ? o : undefined));
  if (known[n - 1] === undefined) known[n - 1] = 1;
  if (n > 1 && known[0] === undefined) known[0] = 0;
  let last = 0;
  for (let i = 1; i < n; i++) {
    if (known[i] === undefined) continue;
    const a = known[last] as number;
    const b = known[i] as number;
    for (let j = last + 1; j < i; j++) out[j] = a + ((b - a) * (j - last)) / (i - last);
    out[i] = b;
    last = i;
  }
  out[0] = known[0] as number;
  return out;
}

/** Splits any keyframe form into per-property keyframe lists. */
function perProperty(
  keyframes: Keyframes,
  target: Readonly<Record<string, unknown>>,
): Map<string, RawKeyframe[]> {
  const map = new Map<string, RawKeyframe[]>();
  const push = (property: string, frame: RawKeyframe) => {
    const list = map.get(property);
    if (list) list.push(frame);
    else map.set(property, [frame]);
  };
  if (typeof keyframes !== 'object' || keyframes === null) {
    typeError(FN, 'keyframes', 'a keyframe list or a property-indexed keyframes object', keyframes);
  }
  if (Array.isArray(keyframes)) {
    const list = keyframes as readonly Keyframe[];
    if (list.length === 0) return map;
    const offsets = computeOffsets(
      list.map((k, i) => {
        if (typeof k !== 'object' || k === null) typeError(FN, `keyframes[${i}]`, 'an object', k);
        return k.offset;
      }),
    );
    list.forEach((k, i) => {
      const easing = toEasing(k.easing);
      for (const property of Object.keys(k)) {
        if (property === 'offset' || property === 'easing' || property === 'composite') continue;
        const value = checkValue(property, k[property]);
        push(property, { offset: offsets[i] as number, value, easing });
      }
    });
    return map;
  }
  const record = keyframes as Readonly<Record<string, unknown>>;
  const from = record.from;
  const to = record.to;
  const isShorthand = (v: unknown) =>
    v === undefined || (typeof v === 'object' && v !== null && !Array.isArray(v));
  if ((from !== undefined || to !== undefined) && isShorthand(from) && isShorthand(to)) {
    const list: Keyframe[] = [];
    if (from !== undefined) list.push({ ...(from as object), offset: 0 });
    if (to !== undefined) list.push({ ...(to as object), offset: 1 });
    for (const key of Object.keys(record)) {
      if (key !== 'from' && key !== 'to')
        typeError(FN, `keyframes.${key}`, 'absent next to from/to', record[key]);
    }
    return perProperty(list, target);
  }
  const offsetList = record.offset;
  const easingList = record.easing;
  for (const property of Object.keys(record)) {
    if (property === 'offset' || property === 'easing' || property === 'composite') continue;
    const raw = record[property];
    // A list of keyframe values: numbers, or arrays for an array property (`[[0, 0], [1, 2]]`);
    // an array of numbers for a property that holds an array is one "to" value, and so is
    // anything else that is not a list.
    const current = target[property];
    const vectorTarget = Array.isArray(current) || ArrayBuffer.isView(current);
    const values: readonly unknown[] =
      Array.isArray(raw) &&
      (raw.length === 0 || (typeof raw[0] === 'number' && !vectorTarget) || Array.isArray(raw[0]))
        ? raw
        : [raw];
    const n = values.length;
    if (n === 0) continue;
    const offsets = computeOffsets(
      values.map((_, i) =>
        Array.isArray(offsetList)
          ? offsetList[i]
          : i === 0 && typeof offsetList === 'number'
            ? offsetList
            : null,
      ),
    );
    values.forEach((v, i) => {
      const e = Array.isArray(easingList)
        ? easingList.length > 0
          ? easingList[i % easingList.length]
          : undefined
        : easingList;
      push(property, {
        offset: offsets[i] as number,
        value: checkValue(property, v),
        easing: toEasing(e),
      });
    });
  }
  return map;
}

/**
 * The key of the form `{ key: [a, b] }` (one own property, two finite numbers), else undefined.
 * The names `offset`, `easing`, `composite`, `from` and `to` take the general path.
 */
export function pairKey(keyframes: Keyframes): string | undefined {
  const record = plainRecord(keyframes);
  if (record === undefined) return undefined;
  let found: string | undefined;
  for (const key in record) {
    if (found !== undefined || !plainKey(record, key) || !isFinitePair(record[key]))
      return undefined;
    found = key;
  }
  return found;
}

/** Keyframes given as an object (not a list), as a record; else undefined. */
function plainRecord(keyframes: Keyframes): Readonly<Record<string, unknown>> | undefined {
  return Array.isArray(keyframes) || typeof keyframes !== 'object' || keyframes === null
    ? undefined
    : (keyframes as Readonly<Record<string, unknown>>);
}

/** An own key that names a property (not `offset`, `easing`, `composite`, `from`, `to`). */
function plainKey(record: Readonly<Record<string, unknown>>, key: string): boolean {
  return (
    Object.hasOwn(record, key) &&
    key !== 'offset' &&
    key !== 'easing' &&
    key !== 'composite' &&
    key !== 'from' &&
    key !== 'to'
  );
}

/** `[a, b]` with two finite numbers. */
function isFinitePair(v: unknown): v is readonly [number, number] {
  if (!Array.isArray(v) || v.length !== 2) return false;
  const a: unknown = v[0];
  const b: unknown = v[1];
  return typeof a === 'number' && typeof b === 'number' && Number.isFinite(a) && Number.isFinite(b);
}

const NO_EASINGS: readonly undefined[] = [undefined, undefined];
/** Shape markers for `new Channel(key, PAIR, 0, a, b)` and `new Channel(key, TO_ONLY, 0, b)`. */
const PAIR: readonly RawKeyframe[] = [
  { offset: 0, value: 0, easing: undefined },
  { offset: 1, value: 0, easing: undefined },
];
const TO_ONLY: readonly RawKeyframe[] = [{ offset: 1, value: 0, easing: undefined }];
const NONE_IMPLICIT: readonly number[] = [];
const FIRST_IMPLICIT: readonly number[] = [0];
const OFFSETS_01: readonly number[] = [0, 1];

/**
 * One property's keyframes after the implicit ends are filled in: offsets o[0] = 0 ≤ … ≤
 * o[n−1] = 1, values (a vector property stores `dim` numbers per keyframe) and the easing of
 * each interval. A velocity term `bump · p(1 − p)²` (used by `retarget`) may be added.
 * @internal
 */
export class Channel {
  readonly key: string;
  /** 0 for a number property, else the array length. */
  readonly dim: number;
  readonly offsets: readonly number[];
  readonly values: number[];
  readonly easings: readonly (BeforeFlagEasingFunction | undefined)[];
  /** Indices of the keyframes whose value is the underlying value (filled in at the first write). */
  private readonly implicit: readonly number[];
  /** The value before the first write (restored by `clear`), one number per component. */
  readonly underlying: number[];
  captured = false;
  /** Velocity correction per component (retarget), or undefined. */
  bump: readonly number[] | undefined;
  private readonly n: number;
  /** Two keyframes, one number, linear: the scheduler may write it inline. */
  readonly simple: boolean;

  /**
   * `frames` are the property's keyframes; for the shared `PAIR` / `TO_ONLY` shapes the numbers
   * come in `a` (and `b`), so the common `{ x: [a, b] }` / `{ x: b }` allocates no keyframe objects.
   */
  constructor(key: string, frames: readonly RawKeyframe[], dim: number, a = 0, b = 0) {
    this.key = key;
    this.dim = dim;
    const width = dim === 0 ? 1 : dim;
    const first = frames[0];
    const last = frames[frames.length - 1];
    const lead = first === undefined || first.offset !== 0 ? 1 : 0;
    const trail = last === undefined || last.offset !== 1 ? 1 : 0;
    const n = frames.length + lead + trail;
    this.n = n;
    const shared =
      frames === PAIR ? NONE_IMPLICIT : frames === TO_ONLY ? FIRST_IMPLICIT : undefined;
    const implicit: number[] | undefined = shared === undefined ? [] : undefined;
    const values: number[] = frames === PAIR ? [a, b] : new Array(n * width).fill(0);
    let plain = true;
    if (lead) implicit?.push(0);
    for (let i = 0; i < frames.length; i++) {
      const frame = frames[i] as RawKeyframe;
      const at = i + lead;
      if (frame.easing !== undefined) plain = false;
      const value = frames === PAIR ? (i === 0 ? a : b) : frames === TO_ONLY ? a : frame.value;
      if (value === undefined) {
        implicit?.push(at);
      } else if (dim === 0) values[at] = value as number;
      else
        for (let k = 0; k < width; k++)
          values[at * width + k] = (value as readonly number[])[k] as number;
    }
    if (trail) implicit?.push(n - 1);
    this.values = values;
    this.implicit = shared ?? implicit ?? NONE_IMPLICIT;
    if (n === 2) this.offsets = OFFSETS_01;
    else {
      const offsets: number[] = new Array(n);
      offsets[0] = 0;
      offsets[n - 1] = 1;
      for (let i = 0; i < frames.length; i++) offsets[i + lead] = (frames[i] as RawKeyframe).offset;
      this.offsets = offsets;
    }
    if (plain && n === 2) this.easings = NO_EASINGS;
    else {
      const easings: (BeforeFlagEasingFunction | undefined)[] = new Array(n).fill(undefined);
      for (let i = 0; i < frames.length; i++) easings[i + lead] = (frames[i] as RawKeyframe).easing;
      this.easings = easings;
    }
    this.underlying = dim === 0 ? [0] : new Array(width).fill(0);
    this.simple = n === 2 && dim === 0 && this.easings[0] === undefined;
  }

  /** Whether every keyframe value is given (none is the underlying value). */
  get explicit(): boolean {
    return this.implicit.length === 0;
  }

  /** Reads the underlying value and fills the implicit keyframes with it. */
  capture(target: Record<string, unknown>): void {
    const current = target[this.key];
    const implicit = this.implicit;
    if (this.dim === 0) {
      const v = typeof current === 'number' ? current : 0;
      this.underlying[0] = v;
      for (let i = 0; i < implicit.length; i++) this.values[implicit[i] as number] = v;
    } else {
      const width = this.dim;
      const array =
        Array.isArray(current) || ArrayBuffer.isView(current)
          ? (current as unknown as ArrayLike<number>)
          : undefined;
      for (let k = 0; k < width; k++) {
        const v = array && typeof array[k] === 'number' ? (array[k] as number) : 0;
        this.underlying[k] = v;
        for (let i = 0; i < implicit.length; i++)
          this.values[(implicit[i] as number) * width + k] = v;
      }
      if (!array || array.length < width) target[this.key] = this.underlying.slice();
    }
    this.captured = true;
  }

  /** The interval index for iteration progress p (web-animations-1 §5.3.4 steps 9–11). */
  interval(p: number): number {
    const o = this.offsets;
    const n = this.n;
    if (p >= 1) return n - 2;
    let j = 0;
    while (j < n - 2 && (o[j + 1] as number) <= p) j++;
    return j;
  }

  /** The eased progress within interval j. */
  private local(p: number, j: number): number {
    const o0 = this.offsets[j] as number;
    const o1 = this.offsets[j + 1] as number;
    if (o1 === o0) return p < o0 ? 0 : 1;
    const t = (p - o0) / (o1 - o0);
    const easing = this.easings[j];
    return easing === undefined ? t : easing(t);
  }

  /** The value of component k at iteration progress p. */
  valueAt(p: number, k = 0): number {
    const width = this.dim === 0 ? 1 : this.dim;
    const j = this.interval(p);
    const t = this.local(p, j);
    let v = lerp(
      this.values[j * width + k] as number,
      this.values[(j + 1) * width + k] as number,
      t,
    );
    const bump = this.bump;
    if (bump !== undefined) v += (bump[k] as number) * p * (1 - p) * (1 - p);
    return v;
  }

  /** Writes the value for iteration progress p into `target`. */
  write(target: Record<string, unknown>, p: number): void {
    if (!this.captured) this.capture(target);
    if (this.simple && this.bump === undefined) {
      target[this.key] = lerp(this.values[0] as number, this.values[1] as number, p);
      return;
    }
    if (this.dim === 0) {
      target[this.key] = this.valueAt(p);
      return;
    }
    const array = target[this.key] as number[];
    for (let k = 0; k < this.dim; k++) array[k] = this.valueAt(p, k);
  }

  /** Puts the underlying value back. */
  restore(target: Record<string, unknown>): void {
    if (!this.captured) return;
    if (this.dim === 0) target[this.key] = this.underlying[0];
    else {
      const array = target[this.key] as number[];
      for (let k = 0; k < this.dim; k++) array[k] = this.underlying[k] as number;
    }
  }

  /**
   * d(value)/dp of component k at iteration progress p: the interval's slope times its easing's
   * derivative, plus the velocity term's. `derivative(j, t)` is the easing derivative of interval j.
   */
  slope(p: number, k: number, derivative: (j: number, t: number) => number): number {
    const width = this.dim === 0 ? 1 : this.dim;
    const j = this.interval(p);
    const o0 = this.offsets[j] as number;
    const o1 = this.offsets[j + 1] as number;
    let s = 0;
    if (o1 !== o0) {
      const t = (p - o0) / (o1 - o0);
      const delta =
        (this.values[(j + 1) * width + k] as number) - (this.values[j * width + k] as number);
      const e = this.easings[j] === undefined ? 1 : derivative(j, t);
      s = (delta * e) / (o1 - o0);
    }
    const bump = this.bump;
    if (bump !== undefined) s += (bump[k] as number) * (1 - p) * (1 - 3 * p);
    return s;
  }
}

/**
 * @internal The KeyframeEffect of `{ key: [a, b] }` with `underlying` as its captured value
 * (undefined: not captured yet): the effect of a tween `animate` made without one.
 */
export function inlineEffect(
  target: object,
  timing: NormalizedTiming,
  key: string,
  a: number,
  b: number,
  underlying: number | undefined,
): KeyframeEffect {
  const effect = new KeyframeEffect(target, INLINE, timing);
  effect._inline(key, a, b, underlying);
  return effect;
}

/**
 * The keyframes of `inlineEffect`, which sets the inline form itself: no keyframe object is
 * built and parsed (parsing one of another shape here would make `pairKey`'s property access,
 * on `animate`'s path, polymorphic).
 */
const INLINE: Keyframes = /*#__PURE__*/ Object.freeze({});

/** @internal The KeyframeEffect fields that hold numbers (made tagged: see the scheduler's `keepClasses`). */
export const KEYFRAME_NUMBERS: readonly string[] = ['_a', '_b', '_underlying'];

/**
 * A keyframe effect on a plain object (any object with numeric properties, an array, a typed
 * array): Web Animations' `KeyframeEffect` with composite `replace`.
 *
 * Keyframe forms: a list (`[{ x: 0 }, { x: 100, offset: 0.7, easing: 'ease-in' }, { x: 50 }]`),
 * property-indexed (`{ x: [0, 100], y: 50 }`, `offset` and `easing` may be lists), and
 * `{ from, to }`. A property without a keyframe at offset 0 (or 1) starts (or ends) at its
 * underlying value: the value the property holds just before the effect's first write.
 * Array-valued properties (`{ position: [[0, 0], [10, 5]] }`) are written element by element
 * into the existing array. Between keyframes values are `lerp(a, b, easing(t))`, exact at the
 * keyframes, extrapolated along the first/last interval when an easing overshoots.
 *
 * Throws TypeError naming the keyframe and value for a non-finite or non-numeric value, an
 * offset outside [0, 1] or out of order, a bad easing, or a property the target does not hold
 * as a number (or array) when it needs its underlying value.
 */
export class KeyframeEffect implements Effect {
  readonly target: object;
  readonly timing: NormalizedTiming;
  // The commonest form, one property `{ key: [a, b] }`, is held inline (`_channels` undefined):
  // its key, its two values and its underlying value, with no Channel until `channels` is read.
  private _channels: Channel[] | undefined = undefined;
  private _key = '';
  private _a = 0;
  private _b = 0;
  private _underlying = 0;
  private _captured = false;

  constructor(
    target: object,
    keyframes: Keyframes,
    timing: NormalizedTiming,
    channels?: Channel[],
  ) {
    if ((typeof target !== 'object' && typeof target !== 'function') || target === null) {
      typeError(FN, 'target', 'an object', target);
    }
    this.target = target;
    this.timing = timing;
    if (channels) {
      this._channels = channels;
      return;
    }
    if (keyframes === INLINE) return;
    const key = pairKey(keyframes);
    if (key !== undefined) {
      const pair = (keyframes as Readonly<Record<string, readonly [number, number]>>)[
        key
      ] as readonly [number, number];
      this._key = key;
      this._a = pair[0];
      this._b = pair[1];
      return;
    }
    const record = target as Record<string, unknown>;
    this._channels = this.simpleForm(keyframes) ?? this.general(keyframes, record);
  }

  /** @internal Sets the inline form (see `inlineEffect`); `underlying` if it was captured. */
  _inline(key: string, a: number, b: number, underlying: number | undefined): void {
    this._key = key;
    this._a = a;
    this._b = b;
    if (underlying !== undefined) {
      this._underlying = underlying;
      this._captured = true;
    }
  }

  /** @internal One Channel per property (built on first use for the inline form). */
  get channels(): Channel[] {
    if (this._channels === undefined) {
      const channel = new Channel(this._key, PAIR, 0, this._a, this._b);
      if (this._captured) {
        channel.underlying[0] = this._underlying;
        channel.captured = true;
      }
      this._channels = [channel];
    }
    return this._channels;
  }

  /** The general keyframe parser (`perProperty`), then one Channel per property. */
  private general(keyframes: Keyframes, record: Record<string, unknown>): Channel[] {
    const channels: Channel[] = [];
    for (const [key, frames] of perProperty(keyframes, record)) {
      const vector = frames.find((f) => f.value !== undefined && isVector(f.value));
      const dim = vector ? (vector.value as readonly number[]).length : 0;
      for (const f of frames) {
        const fv = f.value;
        if (fv !== undefined && (isVector(fv) ? fv.length !== dim || dim === 0 : dim !== 0)) {
          typeError(
            FN,
            `keyframes.${key}`,
            `values of one shape (all numbers or arrays of length ${dim})`,
            fv,
          );
        }
      }
      const needsUnderlying =
        frames.length === 0 || frames[0]?.offset !== 0 || frames[frames.length - 1]?.offset !== 1;
      if (needsUnderlying) {
        const current = record[key];
        const ok =
          dim === 0
            ? typeof current === 'number'
            : Array.isArray(current) || ArrayBuffer.isView(current);
        if (!ok) {
          typeError(
            FN,
            `target.${key}`,
            dim === 0 ? 'a number (the keyframes start or end at its current value)' : 'an array',
            current,
          );
        }
      }
      channels.push(new Channel(key, frames, dim));
    }
    return channels;
  }

  /**
   * The common form `{ x: [a, b] }` / `{ x: b }` (numbers only, no offset or easing lists),
   * built without the general parser. Returns undefined, having built nothing, for anything else.
   */
  private simpleForm(keyframes: Keyframes): Channel[] | undefined {
    const record = plainRecord(keyframes);
    if (record === undefined) return undefined;
    const target = this.target as Record<string, unknown>;
    let count = 0;
    for (const key in record) {
      count++;
      if (!plainKey(record, key)) return undefined;
      const v = record[key];
      if (typeof v === 'number') {
        if (!Number.isFinite(v) || typeof target[key] !== 'number') return undefined;
      } else if (!isFinitePair(v)) return undefined;
    }
    // Sized exactly: `[]` + push would reserve room for 17 channels.
    const channels: Channel[] = new Array(count);
    let i = 0;
    for (const key in record) {
      const v = record[key] as number | readonly [number, number];
      channels[i++] =
        typeof v === 'number'
          ? new Channel(key, TO_ONLY, 0, v)
          : new Channel(key, PAIR, 0, v[0], v[1]);
    }
    return channels;
  }

  /**
   * @internal The one number property the scheduler may write inline (`a·(1 − p) + b·p`, after
   * the first write, which `apply` makes): a single plain two-keyframe channel whose values are
   * known (both given, or captured). Undefined otherwise.
   */
  directKey(): string | undefined {
    const channels = this._channels;
    if (channels === undefined) return this._key;
    const channel = channels.length === 1 ? channels[0] : undefined;
    if (channel === undefined || !channel.simple || channel.bump !== undefined) return undefined;
    return channel.captured || channel.explicit ? channel.key : undefined;
  }

  /** @internal Value `i` (0: the first keyframe, 1: the last) of the `directKey` property. */
  directValue(i: 0 | 1): number {
    const channels = this._channels;
    if (channels === undefined) return i === 0 ? this._a : this._b;
    return (channels[0] as Channel).values[i] as number;
  }

  apply(progress: number): void {
    const channels = this._channels;
    const target = this.target as Record<string, unknown>;
    if (channels === undefined) {
      const key = this._key;
      if (!this._captured) {
        const current = target[key];
        this._underlying = typeof current === 'number' ? current : 0;
        this._captured = true;
      }
      target[key] = lerp(this._a, this._b, progress);
      return;
    }
    for (let i = 0; i < channels.length; i++) (channels[i] as Channel).write(target, progress);
  }

  clear(): void {
    const channels = this._channels;
    const target = this.target as Record<string, unknown>;
    if (channels === undefined) {
      if (this._captured) target[this._key] = this._underlying;
      return;
    }
    for (let i = channels.length - 1; i >= 0; i--) (channels[i] as Channel).restore(target);
  }
}
