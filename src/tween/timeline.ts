/**
 * Timelines: a group of effects placed in time, itself a timed effect (Web Animations level 2
 * group effect). A child's local time is the timeline's iteration time: its transformed
 * progress times its duration, so a timeline's delay, iterations, direction, easing and
 * playback rate apply to the whole group.
 */
import { rangeError, typeError } from '../internal/assert';
import { computeTiming, createComputedTiming } from '../timing/compute';
import { normalizeTiming } from '../timing/normalize';
import type { ComputeTimingOptions, EffectTiming, NormalizedTiming } from '../timing/types';
import type { Effect } from './effect';
import { KeyframeEffect, type Keyframes } from './keyframes';
import type { StaggerFunction } from './stagger';

/**
 * Where a child goes. A number is an absolute time in ms. Strings: `">"` / `"<"` the end /
 * start of the previous child, `"+=100"` / `"-=100"` the timeline's end plus / minus 100, a
 * label name, or any of `<`, `>`, a label followed by `+=n` / `-=n` (`"<+=50"`,
 * `"intro-=200"`). Default: the timeline's end (a sequence).
 */
export type Position = number | string;

/** The timeline's own timing (its duration is its content's) plus defaults for its children. */
export interface TimelineOptions extends Omit<EffectTiming, 'duration'> {
  /** Timing merged under every child timing given to `animate` / `stagger`. */
  readonly defaults?: EffectTiming;
}

const POSITION = /^(<|>|[^+\-<>=][^+=]*?)?(?:([+-])=(-?\d*\.?\d+(?:e[+-]?\d+)?))?$/i;
const FORWARD: ComputeTimingOptions = { playbackRate: 1 };
const BACKWARD: ComputeTimingOptions = { playbackRate: -1 };

/**
 * A timeline: children at start times, labels, a duration that is the latest child end.
 * Build it with `animate`, `add`, `stagger` and `label` (each returns the timeline), then play
 * it with `scheduler.play(tl)` or nest it with `parent.add(tl)`. Adding to a timeline that is
 * playing updates its tweens.
 *
 * Children whose fill is `auto` get `forwards`, so a finished step keeps its end value while
 * later steps run (as in GSAP); at the timeline's own end its fill decides, as for any effect.
 * Children are written in the order they were added (a later child wins on a shared property)
 * after every child that left its active interval has restored its values.
 */
export class Timeline implements Effect {
  timing: NormalizedTiming;
  private readonly options: TimelineOptions;
  private readonly effects: Effect[] = [];
  private readonly starts: number[] = [];
  private inEffect: boolean[] = [];
  private progress = new Float64Array(0);
  private iterations = new Float64Array(0);
  private forwards: boolean[] = [];
  private readonly labels = new Map<string, number>();
  private previousStart = 0;
  private previousEnd = 0;
  private end = 0;
  private readonly listeners: (() => void)[] = [];
  private readonly out = createComputedTiming();

  constructor(options: TimelineOptions = {}) {
    if (typeof options !== 'object' || options === null) {
      typeError('timeline', 'options', 'an object', options);
    }
    if ('duration' in options) {
      typeError(
        'timeline',
        'options.duration',
        'absent (a timeline lasts as long as its content)',
        (options as EffectTiming).duration,
      );
    }
    this.options = options;
    this.timing = this.normalizeOwn();
  }

  /** The content's duration: the latest end time of a child (ms). */
  get duration(): number {
    return this.end;
  }

  /** The children and their start times, in the order they were added. */
  get children(): readonly { readonly effect: Effect; readonly start: number }[] {
    return this.effects.map((effect, i) => ({ effect, start: this.starts[i] as number }));
  }

  /** The time of a label, or undefined. */
  labelTime(name: string): number | undefined {
    return this.labels.get(name);
  }

  /**
   * Resolves a position to a time in ms (see `Position`). Throws TypeError for an unknown
   * label or a malformed position, RangeError for a non-finite number.
   */
  resolve(position: Position | undefined): number {
    if (position === undefined) return this.end;
    if (typeof position === 'number') {
      if (!Number.isFinite(position))
        rangeError('Timeline', 'position', 'a finite number', position);
      return position;
    }
    if (typeof position !== 'string')
      typeError('Timeline', 'position', 'a number or a string', position);
    const match = POSITION.exec(position.trim());
    if (!match)
      typeError(
        'Timeline',
        'position',
        'a time, "<", ">", a label, with optional "+=n"/"-=n"',
        position,
      );
    const [, anchor, sign, amount] = match;
    let base: number;
    if (anchor === undefined) base = this.end;
    else if (anchor === '<') base = this.previousStart;
    else if (anchor === '>') base = this.previousEnd;
    else {
      const label = this.labels.get(anchor.trim());
      if (label === undefined) typeError('Timeline', 'position', 'a known label', position);
      base = label;
    }
    if (sign === undefined || amount === undefined) return base;
    const offset = Number(amount);
    return sign === '+' ? base + offset : base - offset;
  }

  /** Adds a label at `position` (default: the end). */
  label(name: string, position?: Position): this {
    if (typeof name !== 'string' || name === '' || /[<>+=]/.test(name)) {
      typeError('Timeline.label', 'name', 'a non-empty string without <, >, + or =', name);
    }
    this.labels.set(name, this.resolve(position));
    return this;
  }

  /** Adds any effect (a keyframe effect, a nested timeline, a path follower) at `position`. */
  add(effect: Effect, position?: Position): this {
    if (typeof effect !== 'object' || effect === null || typeof effect.apply !== 'function') {
      typeError('Timeline.add', 'effect', 'an Effect', effect);
    }
    if ((effect as unknown) === this)
      typeError('Timeline.add', 'effect', 'not the timeline itself', effect);
    const start = this.resolve(position);
    this.place(effect, start);
    this.previousStart = start;
    this.previousEnd = start + effect.timing.endTime;
    this.changed();
    if (effect.attach) effect.attach(() => this.childChanged());
    return this;
  }

  /** Adds `animate(target, keyframes, timing)` at `position`; `timing` is a duration or a timing. */
  animate(
    target: object,
    keyframes: Keyframes,
    timing?: number | EffectTiming,
    position?: Position,
  ): this {
    return this.add(new KeyframeEffect(target, keyframes, this.childTiming(timing)), position);
  }

  /**
   * Adds one `animate(targets[i], keyframes, timing)` per target, target i at
   * `position + offset(i, n)`, where `offset` is `each · i` for a number or a `stagger(…)`
   * function. Afterwards `"<"` is the group's start and `">"` its end.
   */
  stagger(
    targets: readonly object[],
    keyframes: Keyframes,
    timing: number | EffectTiming | undefined,
    each: number | StaggerFunction,
    position?: Position,
  ): this {
    if (!Array.isArray(targets))
      typeError('Timeline.stagger', 'targets', 'an array of objects', targets);
    const offset: StaggerFunction =
      typeof each === 'function'
        ? each
        : typeof each === 'number' && Number.isFinite(each)
          ? (i) => each * i
          : typeError('Timeline.stagger', 'each', 'a finite number or a stagger function', each);
    const base = this.resolve(position);
    const normalized = this.childTiming(timing);
    let groupEnd = base;
    let groupStart = Number.POSITIVE_INFINITY;
    targets.forEach((target, i) => {
      const start = base + offset(i, targets.length);
      const effect = new KeyframeEffect(target, keyframes, normalized);
      this.place(effect, start);
      groupStart = Math.min(groupStart, start);
      groupEnd = Math.max(groupEnd, start + normalized.endTime);
    });
    this.previousStart = targets.length > 0 ? groupStart : base;
    this.previousEnd = groupEnd;
    this.changed();
    return this;
  }

  apply(progress: number, _iteration: number, forwards: boolean): void {
    const time = progress * this.end;
    const n = this.effects.length;
    const out = this.out;
    const options = forwards ? FORWARD : BACKWARD;
    for (let i = 0; i < n; i++) {
      const effect = this.effects[i] as Effect;
      computeTiming(effect.timing, time - (this.starts[i] as number), options, out);
      const p = out.progress;
      this.progress[i] = p === null ? Number.NaN : p;
      this.iterations[i] = out.currentIteration ?? 0;
      this.forwards[i] = forwards === (out.currentDirection !== 'reverse');
    }
    // Restores first (last added first), then writes in order: a child that left its interval
    // cannot overwrite one that is still in effect.
    for (let i = n - 1; i >= 0; i--) {
      if (this.inEffect[i] && Number.isNaN(this.progress[i])) {
        this.inEffect[i] = false;
        (this.effects[i] as Effect).clear();
      }
    }
    for (let i = 0; i < n; i++) {
      const p = this.progress[i] as number;
      if (!Number.isNaN(p)) {
        this.inEffect[i] = true;
        (this.effects[i] as Effect).apply(
          p,
          this.iterations[i] as number,
          this.forwards[i] as boolean,
        );
      }
    }
  }

  clear(): void {
    for (let i = this.effects.length - 1; i >= 0; i--) {
      if (this.inEffect[i]) {
        this.inEffect[i] = false;
        (this.effects[i] as Effect).clear();
      }
    }
  }

  attach(invalidate: () => void): void {
    this.listeners.push(invalidate);
  }

  private place(effect: Effect, start: number): void {
    this.effects.push(effect);
    this.starts.push(start);
    this.inEffect.push(false);
    this.forwards.push(true);
    if (this.progress.length < this.effects.length) {
      const grown = new Float64Array(Math.max(8, this.effects.length * 2));
      grown.set(this.progress);
      this.progress = grown;
      const iterations = new Float64Array(grown.length);
      iterations.set(this.iterations);
      this.iterations = iterations;
    }
  }

  private childTiming(timing: number | EffectTiming | undefined): NormalizedTiming {
    const input = typeof timing === 'number' ? { duration: timing } : (timing ?? {});
    const merged = { ...this.options.defaults, ...input };
    if (merged.fill === undefined || merged.fill === 'auto') merged.fill = 'forwards';
    return normalizeTiming(merged);
  }

  private normalizeOwn(): NormalizedTiming {
    const { defaults: _defaults, ...own } = this.options;
    return normalizeTiming({ ...own, duration: this.end });
  }

  private childChanged(): void {
    // A nested child's timing changed: recompute the content end from every child.
    let end = 0;
    for (let i = 0; i < this.effects.length; i++) {
      end = Math.max(end, (this.starts[i] as number) + (this.effects[i] as Effect).timing.endTime);
    }
    this.end = end;
    this.timing = this.normalizeOwn();
    for (const listener of this.listeners) listener();
  }

  private changed(): void {
    this.childChanged();
  }
}

/** A new empty timeline (see `Timeline`). */
export function timeline(options?: TimelineOptions): Timeline {
  return new Timeline(options);
}
