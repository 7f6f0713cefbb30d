/**
 * The scheduler: one timeline of animations driven by one clock.
 *
 * ## How a new kind of animated effect plugs in (the extension point)
 * Write an `Effect` (`./effect`): a `timing` (a `normalizeTiming` result) plus
 * `apply(progress, iteration, forwards)` and `clear()`. `scheduler.play(effect)` returns a
 * `Tween` that runs it with the full Web Animations model (delay, iterations, direction, fill,
 * playback rate, pause/seek/reverse/finish/cancel, callbacks, `finished`). The scheduler owns
 * the time; the effect only writes. `animate` (keyframe effects), `timeline()`, `followPath`
 * and the DOM targets are all built this way. Work that is not a timed effect (a particle
 * system, a physics step) attaches with `scheduler.attach({ update(time) {…} })` and is called
 * once per tick after the tweens have written.
 *
 * ## Per tick (`tick(clockTime)` / `advance(dt)`)
 * 1. The clock time becomes the scheduler time through the lag policy and the time scale (and,
 *    in fixed-step mode, is consumed in whole steps, each of which runs 2–5).
 * 2. Sleepers whose wake time has come (a delay ending, an end delay ending) join the dense
 *    active array. Pending tweens (created or played since the last tick) are already in it,
 *    with an empty row: their first sample resolves their start time to this tick's time (Web
 *    Animations' pending play) and, playing forwards, fills their row.
 * 3. One pass over the dense active array writes every value. A tween inside its active
 *    interval takes the fast path: its timing sits in a struct-of-arrays row (`_data`),
 *    the spec's arithmetic is inlined, a one-number keyframe effect is written inline
 *    (`target[key] = lerp(a, b, progress)`), any other effect gets `apply`; no allocation, no
 *    call but the easing (and `apply`). Anything at or past a boundary takes the full
 *    `computeTiming` path, which also moves the tween: on to the sleep heap (nothing to do until
 *    a known time), out of the scheduler (finished, paused, held at rate 0) or nowhere (still
 *    active). Removal is swap-remove, so a released tween leaves no reference behind.
 * 4. Attached systems update.
 * 5. Callbacks run, in the order their tweens were sampled, each in its own try/catch; an
 *    error goes to `onError` and every other callback still runs. They all see the same
 *    `scheduler.time`.
 *
 * ## Rules (tested in test/tween/scheduler.test.ts)
 * - All callbacks of one tick see the same time; they run after every write of the tick.
 * - A tween created, played or seeked during a tick (in a callback) is first sampled on the
 *   next tick. A new tween's start time is the time of the first tick after its creation, so
 *   it is first sampled at local time 0 (`startTime` can be set to override this).
 * - A cancelled tween never writes again (`cancel()` itself restores the values from before
 *   the tween's first write, as Web Animations removes a cancelled effect).
 * - Time that jumps backwards or far ahead follows the lag policy: `'none'` passes it through
 *   (the scheduler time stays an affine function of the clock time); `{ threshold, adjusted }`
 *   credits only `adjusted` ms for a step larger than `threshold` or negative.
 * - A finished, paused or cancelled tween is in none of the scheduler's arrays: it is garbage
 *   as soon as user code drops it. A tween in its delay or end delay sleeps in a min-heap keyed
 *   by its wake time and costs nothing per frame.
 */
import { assertFinite, assertPositive, rangeError, typeError } from '../internal/assert';
import { computeTiming, createComputedTiming } from '../timing/compute';
import { normalizeTiming } from '../timing/normalize';
import type {
  ComputedTiming,
  ComputeTimingOptions,
  EffectTiming,
  NormalizedTiming,
} from '../timing/types';
import type { Clock } from './clock';
import { easingSite } from './easing-site';
import type { Effect } from './effect';
import { lerp } from './interpolate';
import {
  inlineEffect,
  KEYFRAME_NUMBERS,
  KeyframeEffect,
  type Keyframes,
  pairKey,
} from './keyframes';

/** A tween callback; `this`-free, receives the tween. */
export type TweenCallback = (tween: Tween) => void;

/** Web Animations `AnimationPlayState` (no pending pause: `pause()` is immediate here). */
export type PlayState = 'idle' | 'running' | 'paused' | 'finished';

/** GSAP-style lag smoothing: a clock step above `threshold` ms (or negative) counts as `adjusted` ms. */
export interface LagSmoothing {
  readonly threshold: number;
  readonly adjusted: number;
}

/** Fixed-step mode: the scheduler time moves in whole steps of `step` ms. */
export interface FixedStep {
  /** Step length in ms (e.g. 1000 / 60). */
  readonly step: number;
  /** At most this many steps per tick (default 5); the rest of a longer gap is dropped. */
  readonly maxSteps?: number;
}

export interface SchedulerOptions {
  /** When given, the scheduler subscribes to it while it has work and unsubscribes when idle. */
  readonly clock?: Clock;
  /** Speed of the scheduler time relative to the clock (default 1; 0 freezes it). */
  readonly timeScale?: number;
  /** `'none'` (default: clock steps pass straight through, as CSS) or GSAP-style smoothing. */
  readonly lag?: 'none' | LagSmoothing;
  /** Deterministic fixed steps for games and replays. */
  readonly fixedStep?: FixedStep;
  /** Called after each fixed step (or each tick without fixed steps) with the time and step length. */
  readonly onStep?: (time: number, step: number) => void;
  /** Receives every error thrown by a callback, an effect or a system. Default: rethrown from a microtask. */
  readonly onError?: (error: unknown, tween: Tween | undefined) => void;
  /** Timing defaults merged under every `animate` timing (e.g. `{ fill: 'forwards' }`). */
  readonly defaults?: EffectTiming;
  /** `'chromium'`: Chromium's timing tolerances and cubic-bezier solver (always the full path). */
  readonly compat?: 'chromium';
}

/** The options of `animate` / `play`: the timing dictionary plus playback and callbacks. */
export interface AnimateOptions extends EffectTiming {
  /** Initial playback rate (default 1). */
  readonly playbackRate?: number;
  readonly onStart?: TweenCallback;
  readonly onUpdate?: TweenCallback;
  readonly onRepeat?: TweenCallback;
  readonly onComplete?: TweenCallback;
}

/** Work that runs once per tick after the tweens (see `Scheduler.attach`). */
export interface SchedulerSystem {
  update(time: number): void;
}

// The integer constants of the hot paths are TypeScript enums, not module constants: esbuild
// (the build, tsx, vitest) writes each enum member as its number, while a module constant is a
// variable of the module's context that optimised code loads, type-checks and untags at every
// use (a `var` in a bundle; a `const` is folded only into code specialised to its context, which
// on-stack-replaced code is not). The sampling loop read 18 of them: 9-12 ns per tween instead
// of 5.5.

/** Where a tween is: `Tween._state` bits 0–1. */
enum Where {
  NOWHERE = 0,
  ACTIVE = 1,
  SLEEPING = 2,
  /** Added while the active array is being sampled (from `onError`): joins it after the pass. */
  LATE = 3,
}

/** `Tween._state`: its Where under WHERE, and three flags above. */
enum State {
  WHERE = 3,
  PENDING_PLAY = 4,
  STARTED = 8,
  IN_EFFECT = 16,
}

/** Callback events, as bits. */
enum Ev {
  START = 1,
  REPEAT = 2,
  UPDATE = 4,
  COMPLETE = 8,
  /** The events of a tween's first sample after a play. */
  FIRST = START | UPDATE,
}

const FORWARD: ComputeTimingOptions = { playbackRate: 1 };
const BACKWARD: ComputeTimingOptions = { playbackRate: -1 };
const FORWARD_CHROMIUM: ComputeTimingOptions = { playbackRate: 1, compat: 'chromium' };
const BACKWARD_CHROMIUM: ComputeTimingOptions = { playbackRate: -1, compat: 'chromium' };

type BeforeFlagEasing = (x: number, before?: boolean) => number;

/**
 * One row of the active array's struct of arrays: each field's index (0, 1, …, in order), and
 * STRIDE, the doubles a row.
 */
enum Row {
  START,
  RATE,
  LO,
  HI,
  DELAY,
  DURATION,
  ITERATION_START,
  ACTIVE_DURATION,
  A,
  B,
  ITERATION,
  /** 0: full path next time; else 1 | direction << 1 | listened events << 3 | Flag bits. */
  FLAGS,
  STRIDE,
}

/** Bits of a row's FLAGS above the event bits (so `events &= flags >> 3` is unchanged). */
enum Flag {
  /**
   * A plain row: an inline property, direction `normal`, iterationStart 0, iterations ≥ 1 and
   * the before-active boundary equal to the delay (delay ≥ 0, endTime ≥ delay).
   */
  PLAIN_ROW = 1 << 8,
  /** A plain row whose last sampled iteration is 0: its sample takes the plain path. */
  PLAIN = 1 << 9,
  /**
   * The row of an inline tween (`animate`) not yet sampled: its first sample resolves its
   * pending play right there (the full path's `_resolvePending`) and goes on in the fast path.
   */
  PENDING = 1 << 10,
  /** The row's easing call site (`easingSite`) is `flags >> SITE`, the highest bits. */
  SITE = 11,
}

/** The row's direction code: normal 0, reverse 1, alternate 2, alternate-reverse 3. */
function directionCode(direction: NormalizedTiming['direction']): number {
  return direction === 'normal'
    ? 0
    : direction === 'reverse'
      ? 1
      : direction === 'alternate'
        ? 2
        : 3;
}

function abortError(): Error {
  const message = 'Tween.cancel: the tween was cancelled';
  if (typeof DOMException === 'function') return new DOMException(message, 'AbortError');
  const error = new Error(message);
  error.name = 'AbortError';
  return error;
}

function invalidState(message: string): Error {
  if (typeof DOMException === 'function') return new DOMException(message, 'InvalidStateError');
  const error = new Error(message);
  error.name = 'InvalidStateError';
  return error;
}

function noop(): void {}

/** What a free slot of the easing column holds (not the easing of a released tween). */
function idle(x: number): number {
  return x;
}

const NO_OPTIONS: AnimateOptions = /*#__PURE__*/ Object.freeze({});

/** The before-active boundary max(min(delay, endTime), 0) (web-animations-1 §4.6.7). */
function beforeActive(t: NormalizedTiming): number {
  return Math.max(Math.min(t.delay, t.endTime), 0);
}

/** The active-after boundary max(min(delay + activeDuration, endTime), 0). */
function activeAfter(t: NormalizedTiming): number {
  return Math.max(Math.min(t.delay + t.activeDuration, t.endTime), 0);
}

/**
 * Keeps the hidden classes of the create path alive. V8 holds a hidden class only while an
 * object uses it (or for a few GCs after): when every tween of a burst has been released and a
 * full GC runs, the Tween and KeyframeEffect classes die, and with them the optimised code of
 * everything that touched them ("weak objects" deopts: `animate`, `play`, the first sample…)
 * and its type feedback, so the next burst runs unoptimised and re-learns its field
 * representations. One idle tween of a private scheduler, made with the first scheduler, keeps
 * both classes. Each of its number fields holds a non-number once, which makes V8 store that
 * field tagged for every tween: a small integer or NaN then costs no heap number (a double
 * field boxes every value in its own HeapNumber), and no later value can change the class.
 */
const KEPT: Tween[] = [];
let keeping = false;

function keepClasses(): void {
  if (keeping) return;
  keeping = true; // the private scheduler's own constructor returns at once
  const home = new Scheduler();
  // A property no user object has: V8 shares a literal's hidden class with every literal of
  // the same keys, and `{ x: [0, 1] }` would make `x` a field of any value in every `{ x }`
  // object (each double written there a fresh 16-byte HeapNumber).
  const effect = new KeyframeEffect(
    { 'casteljau:kept': 0 },
    { 'casteljau:kept': [0, 1] },
    home.normalize(1),
  );
  const tween = new Tween(home, effect, 1);
  generalize(tween, TWEEN_NUMBERS);
  generalize(effect, KEYFRAME_NUMBERS);
  KEPT.push(tween);
}

/**
 * Stores a value of the other kind (a non-number, or a double) into each field once and puts
 * the value back: the field becomes tagged.
 */
function generalize(object: object, keys: readonly string[]): void {
  const fields = object as Record<string, unknown>;
  for (const key of keys) {
    const value = fields[key];
    fields[key] = typeof value === 'number' ? null : 0.5;
    fields[key] = value;
  }
}

/** The Tween fields that hold numbers other than small integers. */
const TWEEN_NUMBERS: readonly string[] = ['_start', '_hold', '_rate', '_previous', '_underlying'];

/** A tween's rarely used state: its callbacks, their event bits and its `finished` promise. */
class TweenExtras {
  /** The events with a callback (EV_* bits). */
  listens = 0;
  /** The events queued for this tick's callbacks. */
  events = 0;
  onStart: TweenCallback | undefined = undefined;
  onUpdate: TweenCallback | undefined = undefined;
  onRepeat: TweenCallback | undefined = undefined;
  onComplete: TweenCallback | undefined = undefined;
  finished: Promise<Tween> | undefined = undefined;
  resolve: ((tween: Tween) => void) | undefined = undefined;
  reject: ((reason: unknown) => void) | undefined = undefined;
}

/**
 * A playing effect: Web Animations' `Animation` (start time, hold time, playback rate, play
 * state, `finished`) with callbacks. Created by `Scheduler.animate` / `Scheduler.play`; the
 * object is its own handle (when the scheduler releases it, nothing refers to it but you).
 */
export class Tween {
  readonly scheduler: Scheduler;
  /**
   * @internal The effect; undefined for an inline tween (`animate`'s `{ key: [a, b] }`), whose
   * target, key and values live in its row of the active array, and which gets its
   * KeyframeEffect (`Scheduler._materialize`) before it leaves the array or is read otherwise.
   */
  _effect: Effect | undefined;
  /** @internal An inline tween's timing (undefined once it has an effect). */
  _timing: NormalizedTiming | undefined;
  /** @internal An inline tween's underlying value, captured at its first write (else undefined). */
  _underlying: number | undefined = undefined;

  // Web Animations state. NaN stands for "unresolved".
  /** @internal */ _start = Number.NaN;
  /** @internal */ _hold = Number.NaN;
  /** @internal */ _rate: number;
  /** @internal */ _previous = Number.NaN;

  /**
   * @internal Where the scheduler keeps it (a `Where`, bits 0–1) and the flags PENDING_PLAY,
   * STARTED and IN_EFFECT of `State`, in one small integer (one field, not four).
   */
  _state: number = Where.NOWHERE;
  /** @internal */ _index = -1;

  // Sampling state.
  /** @internal The last sampled iteration while active; -1 for none (iterations are ≥ 0). */
  _iteration = -1;

  /** @internal Where the scheduler keeps it. */
  get _where(): number {
    return this._state & State.WHERE;
  }
  set _where(where: number) {
    this._state = (this._state & ~State.WHERE) | where;
  }
  /** @internal A play is waiting for the next tick to resolve its start time. */
  get _pendingPlay(): boolean {
    return (this._state & State.PENDING_PLAY) !== 0;
  }
  set _pendingPlay(on: boolean) {
    this._state = on ? this._state | State.PENDING_PLAY : this._state & ~State.PENDING_PLAY;
  }
  /** @internal onStart was queued since the last play. */
  get _started(): boolean {
    return (this._state & State.STARTED) !== 0;
  }
  set _started(on: boolean) {
    this._state = on ? this._state | State.STARTED : this._state & ~State.STARTED;
  }
  /** @internal The effect has written and not been cleared since. */
  get _inEffect(): boolean {
    return (this._state & State.IN_EFFECT) !== 0;
  }
  set _inEffect(on: boolean) {
    this._state = on ? this._state | State.IN_EFFECT : this._state & ~State.IN_EFFECT;
  }

  /**
   * @internal Callbacks, their event bits and the `finished` promise, allocated when one is
   * set or read (a tween without any has no events to queue).
   */
  _x: TweenExtras | undefined = undefined;

  /**
   * @internal Use `scheduler.play(effect)` or `scheduler.animate(…)`. An inline tween has no
   * effect and its `timing`.
   */
  constructor(
    scheduler: Scheduler,
    effect: Effect | undefined,
    playbackRate: number,
    timing?: NormalizedTiming,
  ) {
    this.scheduler = scheduler;
    this._effect = effect;
    this._timing = timing;
    this._rate = playbackRate;
    if (effect?.attach) effect.attach(() => this.invalidate());
  }

  /** The effect this tween plays. */
  get effect(): Effect {
    return this._effect ?? this.scheduler._materialize(this);
  }

  /** @internal The effect's timing. */
  get _t(): NormalizedTiming {
    const effect = this._effect;
    return effect === undefined ? (this._timing as NormalizedTiming) : effect.timing;
  }

  get onStart(): TweenCallback | undefined {
    return this._x?.onStart;
  }
  /** Called on the tick the tween first enters its active phase after `play()`. */
  set onStart(callback: TweenCallback | undefined) {
    this._listen(Ev.START, callback);
    this._more().onStart = callback;
  }
  get onUpdate(): TweenCallback | undefined {
    return this._x?.onUpdate;
  }
  /** Called on every tick on which the tween wrote its effect. */
  set onUpdate(callback: TweenCallback | undefined) {
    this._listen(Ev.UPDATE, callback);
    this._more().onUpdate = callback;
  }
  get onRepeat(): TweenCallback | undefined {
    return this._x?.onRepeat;
  }
  /** Called on a tick on which the current iteration changed while the tween was active. */
  set onRepeat(callback: TweenCallback | undefined) {
    this._listen(Ev.REPEAT, callback);
    this._more().onRepeat = callback;
  }
  get onComplete(): TweenCallback | undefined {
    return this._x?.onComplete;
  }
  /** Called when the tween reaches its end (or its start when playing backwards), or on `finish()`. */
  set onComplete(callback: TweenCallback | undefined) {
    this._listen(Ev.COMPLETE, callback);
    this._more().onComplete = callback;
  }

  private _more(): TweenExtras {
    if (this._x === undefined) this._x = new TweenExtras();
    return this._x;
  }

  private _listen(bit: number, callback: TweenCallback | undefined): void {
    if (callback !== undefined && typeof callback !== 'function') {
      typeError('Tween', 'callback', 'a function or undefined', callback);
    }
    const x = this._more();
    x.listens = callback ? x.listens | bit : x.listens & ~bit;
    this.scheduler._unfast(this);
  }

  /**
   * The current time (ms, in the effect's local time): the hold time when held, else
   * `(scheduler.time − startTime) × playbackRate`; null when idle. Setting it seeks (the
   * new value is written on the next tick). Throws a RangeError for a non-finite value.
   */
  get currentTime(): number | null {
    if (!Number.isNaN(this._hold)) return this._hold;
    if (Number.isNaN(this._start)) return null;
    return (this.scheduler.time - this._start) * this._rate;
  }
  set currentTime(time: number | null) {
    if (time === null) {
      if (this.currentTime !== null) typeError('Tween.currentTime', 'time', 'a number', time);
      return;
    }
    assertFinite('Tween.currentTime', 'time', time);
    this._seek(time);
    this._updateFinished(true);
    this.scheduler._resample(this);
  }

  /** The start time in scheduler time (ms), or null while pending, paused or idle. Setting it resolves a pending play. */
  get startTime(): number | null {
    return !Number.isNaN(this._start) && !this._pendingPlay ? this._start : null;
  }
  set startTime(time: number | null) {
    if (time === null) {
      this._start = Number.NaN;
      this._pendingPlay = false;
      this.scheduler._remove(this);
      return;
    }
    assertFinite('Tween.startTime', 'time', time);
    this._pendingPlay = false;
    this._start = time;
    if (this._rate !== 0) this._hold = Number.NaN;
    this._updateFinished(true);
    this.scheduler._resample(this);
  }

  /** The playback rate (may be negative or 0). Setting it keeps the current time. */
  get playbackRate(): number {
    return this._rate;
  }
  set playbackRate(rate: number) {
    assertFinite('Tween.playbackRate', 'rate', rate);
    const previous = this.currentTime;
    this._rate = rate;
    if (previous !== null) this._seek(previous);
    this._updateFinished(true);
    this.scheduler._resample(this);
  }

  /** Web Animations play state. */
  get playState(): PlayState {
    const current = this.currentTime;
    if (current === null && Number.isNaN(this._start) && !this._pendingPlay) return 'idle';
    if (Number.isNaN(this._start) && !this._pendingPlay) return 'paused';
    if (current !== null) {
      if (this._rate > 0 && current >= this._t.endTime) return 'finished';
      if (this._rate < 0 && current <= 0) return 'finished';
    }
    return 'running';
  }

  /** Whether a play is waiting for the next tick to resolve its start time. */
  get pending(): boolean {
    return this._pendingPlay;
  }

  /**
   * A promise that resolves with the tween when it finishes, and rejects with an `AbortError`
   * when it is cancelled (the rejection is marked handled). A new promise replaces a settled
   * one when the tween plays again. Created on first access only.
   */
  get finished(): Promise<Tween> {
    const x = this._more();
    if (x.finished === undefined) {
      x.finished = new Promise<Tween>((resolve, reject) => {
        x.resolve = resolve;
        x.reject = reject;
      });
      x.finished.catch(noop);
      if (this.playState === 'finished') this._settle(true);
    }
    return x.finished;
  }

  /**
   * Plays (web-animations-1 §4.4.4, with auto-rewind): a tween at or past its end (or, playing
   * backwards, at or before 0) or idle restarts from the beginning (the end backwards). The
   * start time resolves on the next tick. Throws InvalidStateError to play an infinite effect
   * backwards from idle.
   */
  play(): void {
    const end = this._t.endTime;
    const current = this.currentTime;
    let seek = Number.NaN;
    if (this._rate > 0 && (current === null || current < 0 || current >= end)) seek = 0;
    else if (this._rate < 0 && (current === null || current <= 0 || current > end)) {
      if (end === Number.POSITIVE_INFINITY) {
        throw invalidState('Tween.play: cannot play an infinite effect backwards from its end');
      }
      seek = end;
    } else if (this._rate === 0 && current === null) seek = 0;
    if (!Number.isNaN(seek)) {
      this._hold = seek;
      this._started = false;
      this._iteration = -1;
    }
    const running = Number.isNaN(this._hold) && !Number.isNaN(this._start);
    if (running && !this._pendingPlay) return;
    if (!Number.isNaN(this._hold)) this._start = Number.NaN;
    this._dropSettled();
    this._pendingPlay = true;
    this.scheduler._enqueuePending(this);
  }

  /**
   * Pauses at the current time (immediately: the hold time is the current time at
   * `scheduler.time`). An idle tween pauses at its start (its end when the rate is negative).
   */
  pause(): void {
    if (this.playState === 'paused') return;
    let current = this.currentTime;
    if (current === null) {
      const end = this._t.endTime;
      if (this._rate < 0 && end === Number.POSITIVE_INFINITY) {
        throw invalidState('Tween.pause: cannot pause an infinite effect at its end');
      }
      current = this._rate < 0 ? end : 0;
    }
    this._pendingPlay = false;
    this._hold = current;
    this._start = Number.NaN;
    this.scheduler._resample(this);
  }

  /** Reverses the playback rate and plays (the current time is kept). */
  reverse(): void {
    this.playbackRate = -this._rate;
    this.play();
  }

  /**
   * Jumps to the end (to 0 when the rate is negative), writes it now and completes now:
   * `onComplete` runs synchronously and `finished` resolves. Throws InvalidStateError when the
   * rate is 0 or the effect is infinite.
   */
  finish(): void {
    const end = this._t.endTime;
    if (this._rate === 0) throw invalidState('Tween.finish: the playback rate is 0');
    if (this._rate > 0 && end === Number.POSITIVE_INFINITY) {
      throw invalidState('Tween.finish: the effect is infinite');
    }
    const limit = this._rate > 0 ? end : 0;
    this._seek(limit);
    if (Number.isNaN(this._start) || this._pendingPlay) {
      this._start = this.scheduler.time - limit / this._rate;
      this._pendingPlay = false;
    }
    this._updateFinished(true);
    this.scheduler._sampleNow(this);
  }

  /**
   * Stops and forgets: the effect's values from before its first write are put back, the
   * tween leaves the scheduler, `finished` rejects with an AbortError and no callback runs.
   */
  cancel(): void {
    const scheduler = this.scheduler;
    scheduler._remove(this);
    if (this._inEffect) {
      this._inEffect = false;
      try {
        this.effect.clear();
      } catch (error) {
        scheduler._report(error, this);
      }
    }
    this._start = Number.NaN;
    this._hold = Number.NaN;
    this._pendingPlay = false;
    this._started = false;
    this._iteration = -1;
    const x = this._x;
    if (x !== undefined) x.events = 0;
    if (x?.reject !== undefined) {
      const reject = x.reject;
      x.resolve = undefined;
      x.reject = undefined;
      x.finished = undefined;
      reject(abortError());
    }
  }

  /** Re-reads `effect.timing` (call after changing it; a timeline does it for you). */
  invalidate(): void {
    this._updateFinished(false);
    this.scheduler._resample(this);
  }

  /** @internal Replaces the effect (retarget) and restarts at local time 0 now. */
  _replace(effect: Effect): void {
    this._effect = effect;
    this._timing = undefined;
    if (effect.attach) effect.attach(() => this.invalidate());
    this._rate = 1;
    this._hold = Number.NaN;
    this._pendingPlay = false;
    this._start = this.scheduler.time;
    this._iteration = -1;
    this._previous = Number.NaN;
    this._dropSettled();
    this.scheduler._resample(this);
  }

  /** @internal Silently sets the current time (web-animations-1 §4.4.3). */
  _seek(time: number): void {
    if (!Number.isNaN(this._hold) || Number.isNaN(this._start) || this._rate === 0) {
      this._hold = time;
    } else {
      this._start = this.scheduler.time - time / this._rate;
    }
    this._previous = Number.NaN;
  }

  /** @internal web-animations-1 §4.4.13 "update an animation's finished state" (no events). */
  _updateFinished(didSeek: boolean): void {
    if (!Number.isNaN(this._start) && !this._pendingPlay) {
      const unconstrained = didSeek
        ? (this.currentTime ?? 0)
        : (this.scheduler.time - this._start) * this._rate;
      const end = this._t.endTime;
      const previous = this._previous;
      if (this._rate > 0 && unconstrained >= end) {
        this._hold = didSeek
          ? unconstrained
          : !Number.isNaN(previous)
            ? Math.max(previous, end)
            : end;
      } else if (this._rate < 0 && unconstrained <= 0) {
        this._hold = didSeek ? unconstrained : !Number.isNaN(previous) ? Math.min(previous, 0) : 0;
      } else if (this._rate !== 0) {
        if (didSeek && !Number.isNaN(this._hold)) {
          this._start = this.scheduler.time - this._hold / this._rate;
        }
        this._hold = Number.NaN;
      }
    }
    const current = this.currentTime;
    this._previous = current === null ? Number.NaN : current;
    // Settled earlier; a tween that is no longer finished gets a fresh promise on access.
    const x = this._x;
    if (x !== undefined && x.resolve === undefined && x.finished !== undefined) {
      if (this.playState !== 'finished') x.finished = undefined;
    }
  }

  /** Forgets a settled `finished` promise (the next access makes a fresh one). */
  private _dropSettled(): void {
    const x = this._x;
    if (x !== undefined && x.resolve === undefined) x.finished = undefined;
  }

  /** @internal Resolves (or rejects) the finished promise if one was handed out. */
  _settle(resolve: boolean): void {
    const x = this._x;
    if (x === undefined) return;
    const settle = resolve ? x.resolve : x.reject;
    x.resolve = undefined;
    x.reject = undefined;
    if (settle) settle(this);
  }

  /** @internal Runs the queued callbacks of this tick, each guarded. */
  _dispatch(events: number): void {
    const scheduler = this.scheduler;
    const x = this._x;
    if (x === undefined) return; // no callback and no promise
    if (events & Ev.START && x.onStart) scheduler._call(x.onStart, this);
    if (events & Ev.REPEAT && x.onRepeat) scheduler._call(x.onRepeat, this);
    if (events & Ev.UPDATE && x.onUpdate) scheduler._call(x.onUpdate, this);
    if (events & Ev.COMPLETE) {
      if (x.onComplete) scheduler._call(x.onComplete, this);
      if (this.playState === 'finished') this._settle(true);
    }
  }
}

/**
 * One timeline of tweens on one clock. Two schedulers never share state.
 *
 * Throws RangeError for a negative or non-finite `timeScale`, a bad lag policy or step.
 */
export class Scheduler {
  /** The scheduler (timeline) time in ms: the time every tween's current time is measured on. */
  time = 0;
  /**
   * Fixed-step mode: how far (0 ≤ alpha < 1, in steps) the clock is past the last step, for
   * interpolating what you render between the previous and the current step. 0 otherwise.
   */
  alpha = 0;
  /** Receives errors thrown by callbacks, effects and systems. */
  onError: ((error: unknown, tween: Tween | undefined) => void) | undefined;
  /** Called after each step's writes and callbacks (each fixed step, or each tick). */
  onStep: ((time: number, step: number) => void) | undefined;
  /** Timing defaults merged under every `animate` timing (and `normalize`). */
  readonly defaults: EffectTiming | undefined;

  private readonly _clock: Clock | undefined;
  private _stopClock: (() => void) | undefined;
  private readonly _onFrame: (time: number) => void;
  private _timeScale = 1;
  private readonly _lag: LagSmoothing | undefined;
  private readonly _step: number;
  private readonly _maxSteps: number;
  private readonly _compat: 'chromium' | undefined;

  // Clock → time mapping: time = _timeBase + (clock − _clockBase) × timeScale.
  private _ticked = false;
  private _clockTime = 0;
  private _clockBase = 0;
  private _timeBase = 0;
  // Fixed steps: time = _stepOrigin + _stepCount × step.
  private _stepOrigin = 0;
  private _stepCount = 0;

  // The dense active array: slots [0, _count) hold tweens. The columns never shrink (a slot
  // past _count holds null, '' and `idle`, so it keeps nothing alive): a burst of 10^5 new
  // tweens after the last one ended grows nothing.
  private readonly _active: (Tween | null)[] = [];
  private _count = 0;
  private _sampling = false;
  private readonly _late: (Tween | null)[] = [];
  // The active array's struct-of-arrays copy, row i for _active[i] (see _setFast).
  private _data = new Float64Array(64 * Row.STRIDE);
  private readonly _easings: BeforeFlagEasing[] = [];
  private readonly _targets: (Record<string, unknown> | null)[] = [];
  private readonly _keys: string[] = [];
  private readonly _heap: Tween[] = [];
  private readonly _wakes: number[] = [];
  private readonly _queue: (Tween | null)[] = [];
  private _queued = 0;
  private _systems: SchedulerSystem[] = [];
  private _ticking = false;
  private _inTick = false;
  private _stepLength = 0;
  private readonly _out: ComputedTiming = createComputedTiming();
  // The `_timing` cache: the members of the last timing `animate` normalized, and the result.
  private _lastTiming: NormalizedTiming | undefined = undefined;
  private _lastDuration: unknown = undefined;
  private _lastEasing: unknown = undefined;
  private _lastDelay: unknown = undefined;
  private _lastEndDelay: unknown = undefined;
  private _lastIterations: unknown = undefined;
  private _lastIterationStart: unknown = undefined;
  private _lastDirection: unknown = undefined;
  private _lastFill: unknown = undefined;
  // The easing of the last row filled and its call site (`easingSite`).
  private _siteEasing: BeforeFlagEasing | undefined = undefined;
  private _site = 0;

  constructor(options: SchedulerOptions = {}) {
    if (typeof options !== 'object' || options === null) {
      typeError('Scheduler', 'options', 'an object', options);
    }
    this._clock = options.clock;
    if (options.timeScale !== undefined) this.timeScale = options.timeScale;
    const lag = options.lag ?? 'none';
    if (lag !== 'none') {
      if (typeof lag !== 'object' || lag === null) {
        typeError('Scheduler', 'options.lag', '"none" or { threshold, adjusted }', lag);
      }
      assertPositive('Scheduler', 'options.lag.threshold', lag.threshold);
      assertFinite('Scheduler', 'options.lag.adjusted', lag.adjusted);
      if (lag.adjusted < 0) {
        rangeError('Scheduler', 'options.lag.adjusted', 'a number ≥ 0', lag.adjusted);
      }
      this._lag = lag;
    }
    if (options.fixedStep !== undefined) {
      assertPositive('Scheduler', 'options.fixedStep.step', options.fixedStep.step);
      this._step = options.fixedStep.step;
      const max = options.fixedStep.maxSteps ?? 5;
      if (!Number.isInteger(max) || max < 1) {
        rangeError('Scheduler', 'options.fixedStep.maxSteps', 'an integer ≥ 1', max);
      }
      this._maxSteps = max;
    } else {
      this._step = 0;
      this._maxSteps = 0;
    }
    this.onError = options.onError;
    this.onStep = options.onStep;
    this.defaults = options.defaults;
    this._compat = options.compat;
    this._onFrame = (time: number) => this.tick(time);
    keepClasses();
  }

  /** Speed of scheduler time relative to clock time (≥ 0). Changing it never makes time jump. */
  get timeScale(): number {
    return this._timeScale;
  }
  set timeScale(scale: number) {
    assertFinite('Scheduler.timeScale', 'scale', scale);
    if (scale < 0) rangeError('Scheduler.timeScale', 'scale', 'a number ≥ 0', scale);
    this._timeBase = this._mapped(this._clockTime);
    this._clockBase = this._clockTime;
    this._timeScale = scale;
  }

  /** How many tweens the next tick samples (active and pending; sleepers cost nothing). */
  get activeCount(): number {
    return this._count;
  }

  /** How many tweens are active, sleeping or pending (those the scheduler holds a reference to). */
  get size(): number {
    return this._count + this._heap.length;
  }

  /**
   * Animates numeric properties (and arrays of numbers) of `target` with Web Animations
   * keyframe semantics; see `KeyframeEffect` for the keyframe forms. `timing` is a duration in
   * ms or an `AnimateOptions` dictionary; `defaults` are merged under it. The tween starts
   * playing at once (its start time resolves on the next tick).
   */
  animate(target: object, keyframes: Keyframes, timing?: number | AnimateOptions): Tween {
    const options = typeof timing === 'number' ? NO_OPTIONS : (timing ?? NO_OPTIONS);
    const normalized =
      this.defaults !== undefined
        ? this.normalize(timing ?? NO_OPTIONS)
        : typeof timing === 'number'
          ? this._timing(timing, undefined)
          : typeof options === 'object' && options !== null
            ? this._timing(options.duration, options)
            : this.normalize(options);
    const key = pairKey(keyframes);
    if (
      key !== undefined &&
      typeof target === 'object' &&
      target !== null &&
      this._compat === undefined &&
      !this._sampling &&
      normalized.endTime > 0 &&
      options.onStart === undefined &&
      options.onUpdate === undefined &&
      options.onRepeat === undefined &&
      options.onComplete === undefined
    ) {
      const rate = options.playbackRate ?? 1;
      if (typeof rate === 'number' && rate > 0 && rate < Number.POSITIVE_INFINITY) {
        return this._animateInline(target, keyframes, key, normalized, rate);
      }
    }
    return this.play(new KeyframeEffect(target, keyframes, normalized), options);
  }

  /**
   * `animate`'s common case, `{ key: [a, b] }` played forwards without callbacks, with no
   * KeyframeEffect (made only when needed: `_materialize`): the tween plays (web-animations-1
   * §4.4.4 from idle: hold time 0, pending) and its row is filled now, flagged PENDING, so
   * that its first sample resolves the start time and writes in the fast path. Same state and
   * values as `play(new KeyframeEffect(…))`.
   */
  private _animateInline(
    target: object,
    keyframes: Keyframes,
    key: string,
    timing: NormalizedTiming,
    rate: number,
  ): Tween {
    const pair = (keyframes as Readonly<Record<string, readonly [number, number]>>)[
      key
    ] as readonly [number, number];
    const tween = new Tween(this, undefined, rate, timing);
    // play() from idle, rate > 0: the hold time is 0 and the play pending.
    tween._hold = 0;
    tween._pendingPlay = true;
    this._add(tween);
    this._setFast(tween, target as Record<string, unknown>, key, pair[0], pair[1]);
    const o = tween._index * Row.STRIDE;
    this._data[o + Row.FLAGS] = (this._data[o + Row.FLAGS] as number) | Flag.PENDING;
    return tween;
  }

  /**
   * @internal Gives an inline tween its KeyframeEffect, from its row (an inline tween is always
   * in the active array), with the underlying value it captured.
   */
  _materialize(tween: Tween): Effect {
    const i = tween._index;
    const o = i * Row.STRIDE;
    const effect = inlineEffect(
      this._targets[i] as Record<string, unknown>,
      tween._t,
      this._keys[i] as string,
      this._data[o + Row.A] as number,
      this._data[o + Row.B] as number,
      tween._underlying,
    );
    tween._effect = effect;
    tween._timing = undefined;
    tween._underlying = undefined;
    return effect;
  }

  /**
   * The first sample of a PENDING row: `_resolvePending` (the hold time is 0, so the start
   * time is this tick's) and `_enter`, whose row is already filled but for the start time.
   */
  private _resolveInline(tween: Tween, o: number): void {
    const time = this.time;
    tween._pendingPlay = false;
    tween._start = time;
    tween._hold = Number.NaN;
    // _updateFinished(false): the current time is 0, before the end (endTime > 0).
    if (tween._x === undefined) tween._previous = 0;
    else tween._updateFinished(false);
    const data = this._data;
    data[o + Row.START] = time;
    data[o + Row.FLAGS] = (data[o + Row.FLAGS] as number) & ~Flag.PENDING;
  }

  /**
   * `normalize` with a one-entry cache (no `defaults`): a timing whose members are the same
   * values (`Object.is`; an easing string by its text, a function by identity) as the previous
   * call's shares its `NormalizedTiming` (an immutable value). Each member is read once.
   */
  private _timing(duration: unknown, input: EffectTiming | undefined): NormalizedTiming {
    const delay = input?.delay;
    const endDelay = input?.endDelay;
    const iterations = input?.iterations;
    const iterationStart = input?.iterationStart;
    const direction = input?.direction;
    const fill = input?.fill;
    const easing = input?.easing;
    const last = this._lastTiming;
    if (
      last !== undefined &&
      Object.is(duration, this._lastDuration) &&
      easing === this._lastEasing &&
      Object.is(delay, this._lastDelay) &&
      Object.is(endDelay, this._lastEndDelay) &&
      Object.is(iterations, this._lastIterations) &&
      Object.is(iterationStart, this._lastIterationStart) &&
      direction === this._lastDirection &&
      fill === this._lastFill
    ) {
      return last;
    }
    const normalized = this.normalize({
      delay,
      endDelay,
      duration,
      iterations,
      iterationStart,
      direction,
      fill,
      easing,
    } as EffectTiming);
    this._lastTiming = normalized;
    this._lastDuration = duration;
    this._lastEasing = easing;
    this._lastDelay = delay;
    this._lastEndDelay = endDelay;
    this._lastIterations = iterations;
    this._lastIterationStart = iterationStart;
    this._lastDirection = direction;
    this._lastFill = fill;
    return normalized;
  }

  /**
   * Plays any `Effect` (a timeline, a path follower, your own): returns its playing `Tween`.
   * `options` carries the initial playback rate and the callbacks (its timing fields are not
   * read: the effect has its own timing).
   */
  play(effect: Effect, options: AnimateOptions = {}): Tween {
    if (typeof effect !== 'object' || effect === null || typeof effect.apply !== 'function') {
      typeError('Scheduler.play', 'effect', 'an Effect', effect);
    }
    const rate = options.playbackRate ?? 1;
    assertFinite('Scheduler.play', 'options.playbackRate', rate);
    const tween = new Tween(this, effect, rate);
    if (options.onStart) tween.onStart = options.onStart;
    if (options.onUpdate) tween.onUpdate = options.onUpdate;
    if (options.onRepeat) tween.onRepeat = options.onRepeat;
    if (options.onComplete) tween.onComplete = options.onComplete;
    tween.play();
    return tween;
  }

  /** `normalizeTiming` of `timing` over this scheduler's `defaults`, with its compat mode. */
  normalize(timing: EffectTiming | number) {
    const input = typeof timing === 'number' ? { duration: timing } : timing;
    const merged = this.defaults ? { ...this.defaults, ...input } : input;
    return normalizeTiming(
      merged,
      this._compat === undefined ? undefined : { compat: this._compat },
    );
  }

  /**
   * Runs `system.update(time)` once per tick (per fixed step), after the tweens have written
   * and before the callbacks. Returns a function that detaches it.
   */
  attach(system: SchedulerSystem): () => void {
    if (typeof system !== 'object' || system === null || typeof system.update !== 'function') {
      typeError('Scheduler.attach', 'system', 'an object with an update(time) method', system);
    }
    this._systems = [...this._systems, system];
    this._wakeClock();
    return () => {
      this._systems = this._systems.filter((s) => s !== system);
      this._sleepClock();
    };
  }

  /**
   * Advances the scheduler to the clock time `clockTime` (ms): maps it through the lag policy
   * and time scale, then samples every tween once (in fixed-step mode, once per whole step).
   * The first tick sets the scheduler time to `clockTime`. Throws a RangeError for a
   * non-finite time and an Error when called from inside a tick.
   */
  tick(clockTime: number): void {
    if (typeof clockTime !== 'number' || !Number.isFinite(clockTime)) {
      rangeError('Scheduler.tick', 'clockTime', 'a finite number', clockTime);
    }
    if (this._inTick) throw new Error('Scheduler.tick: called from inside a tick');
    this._inTick = true;
    try {
      this._tick(clockTime);
    } finally {
      this._inTick = false;
    }
  }

  private _tick(clockTime: number): void {
    if (!this._ticked) {
      this._ticked = true;
      this._clockBase = clockTime;
      this._timeBase = clockTime;
      this._stepOrigin = clockTime;
      this._stepCount = 0;
      if (this._step > 0) this.time = clockTime; // the first step comes one step later
    } else if (this._lag !== undefined) {
      const elapsed = clockTime - this._clockTime;
      if (elapsed > this._lag.threshold || elapsed < 0) {
        this._timeBase = this._mapped(this._clockTime) + this._lag.adjusted * this._timeScale;
        this._clockBase = clockTime;
      }
    }
    this._clockTime = clockTime;
    const target = this._mapped(clockTime);
    if (this._step > 0) {
      const step = this._step;
      let steps = 0;
      while (this._stepOrigin + (this._stepCount + 1) * step <= target) {
        if (steps === this._maxSteps) {
          // Too far behind: drop the rest, keep the fraction (the clock mapping shifts).
          const behind = target - (this._stepOrigin + this._stepCount * step);
          const keep = behind % step;
          this._timeBase -= behind - keep;
          break;
        }
        this._stepCount++;
        steps++;
        this.time = this._stepOrigin + this._stepCount * step;
        this._stepLength = step;
        this._run();
      }
      this.alpha = Math.max(0, (this._mapped(clockTime) - this.time) / step);
    } else {
      this._stepLength = target - this.time;
      this.time = target;
      this._run();
    }
    this._sleepClock();
  }

  /** `tick(previous clock time + dt)`; before the first tick the previous clock time is 0. */
  advance(dt: number): void {
    assertFinite('Scheduler.advance', 'dt', dt);
    this.tick(this._clockTime + dt);
  }

  private _mapped(clockTime: number): number {
    return this._timeBase + (clockTime - this._clockBase) * this._timeScale;
  }

  /** One sampling pass at scheduler time `time`. */
  private _run(): void {
    // Times travel in fields, not arguments: a double argument to a call V8 does not inline
    // is boxed, and this runs every frame.
    const time = this.time;
    this._ticking = true;
    try {
      const heap = this._heap;
      while (heap.length > 0 && (this._wakes[0] as number) <= time) {
        this._add(this._heapPop());
      }
      this._sampling = true;
      try {
        this._sampleActive();
      } finally {
        this._sampling = false;
      }
      const late = this._late;
      for (let i = 0; i < late.length; i++) {
        const tween = late[i];
        if (tween === null || tween === undefined) continue;
        tween._where = Where.NOWHERE;
        this._add(tween);
      }
      late.length = 0;
      const systems = this._systems;
      for (let i = 0; i < systems.length; i++) {
        try {
          (systems[i] as SchedulerSystem).update(time);
        } catch (error) {
          this._report(error, undefined);
        }
      }
    } finally {
      this._ticking = false;
    }
    this._flush();
    if (this.onStep) {
      try {
        this.onStep(time, this._stepLength);
      } catch (error) {
        this._report(error, undefined);
      }
    }
  }

  /**
   * The hot loop over the dense active array. The fast path reads only the struct-of-arrays
   * copy (`_data`, one cache-friendly row of STRIDE doubles per slot, plus the easing, target
   * and key columns) and the target object; it touches the Tween object only to queue events.
   */
  private _sampleActive(): void {
    const time = this.time;
    const active = this._active;
    // Neither the full path nor an effect can add to the active array (or grow `_data`).
    const data = this._data;
    const easings = this._easings;
    const targets = this._targets;
    const keys = this._keys;
    for (let i = 0; i < this._count; i++) {
      const o = i * Row.STRIDE;
      const flags = data[o + Row.FLAGS] as number;
      if ((flags & Flag.PLAIN) !== 0) {
        // The general body below in iteration 0 of a plain row. lo = delay, and local > delay
        // iff local − delay > 0 (an exact sign), local = delay iff it is 0. overall < 1 implies
        // activeTime < duration ≤ activeDuration (iterations ≥ 1, rounding is monotonic) and
        // floor(overall) = 0 = the stored iteration; `+ 0` is the iteration start.
        const rate = data[o + Row.RATE] as number;
        const local = (time - (data[o + Row.START] as number)) * rate;
        const activeTime = local - (data[o + Row.DELAY] as number);
        if (
          (activeTime > 0 || (activeTime === 0 && rate > 0)) &&
          local < (data[o + Row.HI] as number)
        ) {
          const overall = activeTime / (data[o + Row.DURATION] as number) + 0;
          if (overall < 1) {
            // From the easing family's own call site (`./easing-site`): each `_easeN` is a
            // distinct call site whose feedback sees one family only, so V8 inlines each
            // family's easing here and nothing is boxed. They must stay distinct methods (a
            // minifier may merge identical branches of one expression, never two methods).
            const site = flags >> Flag.SITE;
            const easing = easings[i] as BeforeFlagEasing;
            const progress =
              site === 0
                ? this._ease0(easing, overall)
                : site === 1
                  ? this._ease1(easing, overall)
                  : site === 2
                    ? this._ease2(easing, overall)
                    : site === 3
                      ? this._ease3(easing, overall)
                      : site === 4
                        ? this._ease4(easing, overall)
                        : this._ease5(easing, overall);
            (targets[i] as Record<string, unknown>)[keys[i] as string] =
              (data[o + Row.A] as number) * (1 - progress) + (data[o + Row.B] as number) * progress;
            if (((flags >> 3) & Ev.UPDATE) !== 0) this._enqueue(active[i] as Tween, Ev.UPDATE);
            continue;
          }
        }
      }
      if (flags !== 0) {
        if ((flags & Flag.PENDING) !== 0) {
          this._resolveInline(active[i] as Tween, o);
          i--;
          continue;
        }
        const local = (time - (data[o + Row.START] as number)) * (data[o + Row.RATE] as number);
        // web-animations-1 §4.8–§4.10 in the active phase, spec rules (equal to computeTiming).
        const activeTime = local - (data[o + Row.DELAY] as number);
        const lo = data[o + Row.LO] as number;
        // At local = lo the phase is active playing forwards, before playing backwards.
        if (
          (local > lo || (local === lo && (data[o + Row.RATE] as number) > 0)) &&
          local < (data[o + Row.HI] as number) &&
          activeTime < (data[o + Row.ACTIVE_DURATION] as number)
        ) {
          const overall =
            activeTime / (data[o + Row.DURATION] as number) +
            (data[o + Row.ITERATION_START] as number);
          // overall ≥ 0 and finite here, where overall − floor(overall) is exact and equals the
          // spec's overall % 1 (a C call in V8) bit for bit.
          const iteration = Math.floor(overall);
          const simple = overall - iteration;
          const d = (flags >> 1) & 3;
          const reversed = d === 1 || (d > 1 && (iteration % 2 !== 0) === (d === 2));
          const progress = (easings[i] as BeforeFlagEasing)(reversed ? 1 - simple : simple, false);
          const target = targets[i] as Record<string, unknown> | null;
          let events: number = Ev.UPDATE;
          if (iteration !== data[o + Row.ITERATION]) {
            data[o + Row.ITERATION] = iteration;
            if ((flags & Flag.PLAIN_ROW) !== 0) {
              data[o + Row.FLAGS] = iteration === 0 ? flags | Flag.PLAIN : flags & ~Flag.PLAIN;
            }
            events = this._newIteration(active[i] as Tween, iteration);
          }
          if (target !== null && events !== Ev.FIRST) {
            target[keys[i] as string] =
              (data[o + Row.A] as number) * (1 - progress) + (data[o + Row.B] as number) * progress;
          } else if (!this._applyFast(i, progress, iteration, reversed)) {
            i--;
            continue;
          }
          events &= flags >> 3;
          if (events !== 0) this._enqueue(active[i] as Tween, events);
          continue;
        }
      }
      if (this._sampleSlow(active[i] as Tween, time)) i--;
    }
  }

  // The easing call sites of `_sampleActive`, one per easing family (`./easing-site`).
  private _ease0(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }
  private _ease1(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }
  private _ease2(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }
  private _ease3(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }
  private _ease4(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }
  private _ease5(easing: BeforeFlagEasing, x: number): number {
    return easing(x, false);
  }

  /**
   * The fast path met a new iteration: the first sample after a play (FIRST: onStart, and the
   * effect's own `apply` writes it, capturing the values `cancel` restores) or a repeat.
   */
  private _newIteration(tween: Tween, iteration: number): number {
    tween._iteration = iteration;
    if (tween._started) return Ev.UPDATE | Ev.REPEAT;
    tween._started = true;
    tween._inEffect = true;
    return Ev.FIRST;
  }

  /**
   * The fast path's `effect.apply` (any effect but a direct property, or the first write of a
   * direct one, which captures its underlying value); false if it threw.
   */
  private _applyFast(i: number, progress: number, iteration: number, reversed: boolean): boolean {
    const tween = this._active[i] as Tween;
    try {
      const effect = tween._effect;
      if (effect === undefined) {
        // An inline tween's first write: KeyframeEffect.apply's, with the row's values.
        const target = this._targets[i] as Record<string, unknown>;
        const key = this._keys[i] as string;
        const o = i * Row.STRIDE;
        if (tween._underlying === undefined) {
          const current = target[key];
          tween._underlying = typeof current === 'number' ? current : 0;
        }
        target[key] = lerp(
          this._data[o + Row.A] as number,
          this._data[o + Row.B] as number,
          progress,
        );
        return true;
      }
      const forwards = (this._data[i * Row.STRIDE + Row.RATE] as number) >= 0;
      effect.apply(progress, iteration, forwards !== reversed);
      return true;
    } catch (error) {
      this._fail(tween, error);
      return false;
    }
  }

  /**
   * A tween whose pending play just resolved: when it runs forwards, its row is filled now, so
   * its first sample (in the active phase) already takes the fast path, which then queues
   * `onStart` and lets the effect capture its underlying values. Otherwise (or outside the
   * active phase, which the fast path checks itself) the full path samples it.
   */
  private _enter(tween: Tween): boolean {
    if (
      this._compat !== undefined ||
      !(tween._rate > 0) ||
      !Number.isNaN(tween._hold) ||
      Number.isNaN(tween._start)
    ) {
      return false;
    }
    const effect = tween.effect;
    const key = effect instanceof KeyframeEffect ? effect.directKey() : undefined;
    if (key !== undefined) {
      const keyframes = effect as KeyframeEffect;
      this._setFast(
        tween,
        keyframes.target as Record<string, unknown>,
        key,
        keyframes.directValue(0),
        keyframes.directValue(1),
      );
    } else this._setFast(tween, null, '', 0, 0);
    return true;
  }

  /** Copies a tween's timing into its struct-of-arrays row and turns its fast path on. */
  private _setFast(
    tween: Tween,
    target: Record<string, unknown> | null,
    key: string,
    a: number,
    b: number,
  ): void {
    const i = tween._index;
    const o = i * Row.STRIDE;
    const data = this._data;
    data[o + Row.START] = tween._start;
    data[o + Row.RATE] = tween._rate;
    const t = tween._t;
    data[o + Row.LO] = beforeActive(t);
    data[o + Row.HI] = activeAfter(t);
    data[o + Row.DELAY] = t.delay;
    data[o + Row.DURATION] = t.duration;
    data[o + Row.ITERATION_START] = t.iterationStart;
    data[o + Row.ACTIVE_DURATION] = t.activeDuration;
    data[o + Row.A] = a;
    data[o + Row.B] = b;
    data[o + Row.ITERATION] = tween._iteration;
    const plain =
      target !== null &&
      t.direction === 'normal' &&
      t.iterationStart === 0 &&
      t.iterations >= 1 &&
      beforeActive(t) === t.delay;
    const easing = t.easing;
    if (easing !== this._siteEasing) {
      this._siteEasing = easing;
      this._site = easingSite(easing);
    }
    data[o + Row.FLAGS] =
      1 |
      (directionCode(t.direction) << 1) |
      ((tween._x?.listens ?? 0) << 3) |
      (plain ? Flag.PLAIN_ROW | (tween._iteration === 0 ? Flag.PLAIN : 0) : 0) |
      (this._site << Flag.SITE);
    this._easings[i] = easing;
    this._targets[i] = target;
    this._keys[i] = key;
  }

  /** @internal The tween's cached row is stale: its next sample takes the full path. */
  _unfast(tween: Tween): void {
    if (tween._where === Where.ACTIVE) this._data[tween._index * Row.STRIDE + Row.FLAGS] = 0;
  }

  /**
   * The full path: resolves the finished state, computes the timing with `computeTiming`,
   * writes or clears, queues events, and moves the tween. Returns true when index `i` must be
   * visited again: the tween left the active array (another tween now holds the index), or its
   * pending play just resolved and filled its row (the fast path samples it).
   */
  private _sampleSlow(tween: Tween, time: number): boolean {
    const effect = tween.effect;
    // A pending play resolves on the tween's first sample: its start time is this tick's.
    if (tween._pendingPlay && this._resolvePending(tween, time)) return true;
    tween._updateFinished(false);
    const local = tween.currentTime;
    if (local === null) {
      this._remove(tween);
      return true;
    }
    const rate = tween._rate;
    const backwards = rate < 0;
    const options =
      this._compat === 'chromium'
        ? backwards
          ? BACKWARD_CHROMIUM
          : FORWARD_CHROMIUM
        : backwards
          ? BACKWARD
          : FORWARD;
    const out = computeTiming(effect.timing, local, options, this._out);
    let events = 0;
    const progress = out.progress;
    try {
      if (progress === null) {
        if (tween._inEffect) {
          tween._inEffect = false;
          effect.clear();
        }
      } else {
        const iteration = out.currentIteration ?? 0;
        const forwardsIteration = out.currentDirection !== 'reverse';
        effect.apply(progress, iteration, !backwards === forwardsIteration);
        tween._inEffect = true;
        events |= Ev.UPDATE;
        if (out.phase === 'active') {
          if (!tween._started) {
            tween._started = true;
            events |= Ev.START;
          } else if (iteration !== tween._iteration) {
            events |= Ev.REPEAT;
          }
          tween._iteration = iteration;
        }
      }
    } catch (error) {
      this._fail(tween, error);
      return true;
    }
    const state = tween.playState;
    let leaves = false;
    if (state === 'finished') {
      events |= Ev.COMPLETE;
      this._remove(tween);
      leaves = true;
    } else if (state !== 'running' || rate === 0) {
      this._remove(tween); // paused or held: nothing changes until a control call
      leaves = true;
    } else if (out.phase === 'active') {
      this._enter(tween);
    } else {
      // Before or after the active interval: nothing changes until a boundary.
      const timing = effect.timing;
      let wakeLocal: number;
      const lo = beforeActive(timing);
      const hi = activeAfter(timing);
      if (!backwards) wakeLocal = local < lo ? lo : timing.endTime;
      else wakeLocal = local > hi ? hi : 0;
      const wake = tween._start + wakeLocal / rate;
      if (wake > time) {
        this._remove(tween);
        this._heapPush(tween, wake);
        leaves = true;
      }
    }
    const x = tween._x;
    if (x === undefined) return leaves; // no callback, no promise: nothing to queue
    events &= x.listens | Ev.COMPLETE;
    if (events !== 0) this._enqueue(tween, events);
    return leaves;
  }

  /** @internal Samples one tween right now (for `finish()`), then runs its callbacks. */
  _sampleNow(tween: Tween): void {
    if (this._ticking) {
      this._resample(tween);
      return;
    }
    this._ticking = true;
    try {
      // Off the heap before it joins the array.
      if (tween._where === Where.SLEEPING) this._remove(tween);
      this._add(tween);
      this._sampleSlow(tween, this.time);
    } finally {
      this._ticking = false;
    }
    this._flush();
  }

  /** Queues events of a tween that has extras (only those have callbacks or a promise). */
  private _enqueue(tween: Tween, events: number): void {
    const x = tween._x as TweenExtras;
    if (x.events === 0) {
      const queue = this._queue;
      if (this._queued < queue.length) queue[this._queued] = tween;
      else queue.push(tween);
      this._queued++;
    }
    x.events |= events;
  }

  /** Runs the queued callbacks of the tick, then forgets the queue. */
  private _flush(): void {
    const queue = this._queue;
    for (let i = 0; i < this._queued; i++) {
      const tween = queue[i] as Tween;
      queue[i] = null;
      const x = tween._x as TweenExtras;
      const events = x.events;
      x.events = 0;
      if (events !== 0) tween._dispatch(events);
    }
    this._queued = 0;
  }

  /** @internal A guarded callback. */
  _call(callback: TweenCallback, tween: Tween): void {
    try {
      callback(tween);
    } catch (error) {
      this._report(error, tween);
    }
  }

  /** @internal Reports an error through onError, or rethrows it from a microtask. */
  _report(error: unknown, tween: Tween | undefined): void {
    const handler = this.onError;
    if (handler) {
      try {
        handler(error, tween);
        return;
      } catch (inner) {
        queueMicrotask(() => {
          throw inner;
        });
      }
    }
    queueMicrotask(() => {
      throw error;
    });
  }

  /** An effect threw: report it and stop that tween (it keeps its last values). */
  private _fail(tween: Tween, error: unknown): void {
    this._remove(tween);
    tween._inEffect = false;
    tween._start = Number.NaN;
    tween._hold = Number.NaN;
    tween._pendingPlay = false;
    this._report(error, tween);
  }

  /**
   * The start time of a pending play resolves at `time` (the ready time). Returns true when
   * the tween's row was filled (`_enter`), so the fast path can sample it right away.
   */
  private _resolvePending(tween: Tween, time: number): boolean {
    tween._pendingPlay = false;
    if (!Number.isNaN(tween._hold)) {
      tween._start = tween._rate === 0 ? time : time - tween._hold / tween._rate;
      if (tween._rate !== 0) tween._hold = Number.NaN;
    } else if (Number.isNaN(tween._start)) {
      tween._start = time;
    }
    tween._updateFinished(false);
    return this._enter(tween);
  }

  /**
   * @internal Queues a play for the next tick: the tween waits in the active array with an
   * empty row, and its first sample resolves the start time (`_sampleSlow`).
   */
  _enqueuePending(tween: Tween): void {
    if (tween._where === Where.SLEEPING) this._remove(tween);
    if (tween._where === Where.NOWHERE) this._add(tween);
    else this._unfast(tween);
  }

  /** @internal The tween must be sampled on the next tick (it changed). */
  _resample(tween: Tween): void {
    this._unfast(tween);
    if (tween._where === Where.SLEEPING) this._remove(tween);
    if (tween._where === Where.NOWHERE) {
      if (tween.playState === 'idle') return;
      this._add(tween);
    }
  }

  private _add(tween: Tween): void {
    if (tween._where === Where.ACTIVE || tween._where === Where.LATE) return;
    if (this._sampling) {
      tween._where = Where.LATE;
      tween._index = this._late.length;
      this._late.push(tween);
      return;
    }
    const i = this._count++;
    tween._where = Where.ACTIVE;
    tween._index = i;
    const easing = tween._t.easing;
    if (i < this._active.length) {
      this._active[i] = tween;
      this._easings[i] = easing;
    } else {
      this._active.push(tween);
      this._easings.push(easing);
      this._targets.push(null);
      this._keys.push('');
    }
    if ((i + 1) * Row.STRIDE > this._data.length) this._reserve(i + 1);
    this._data[i * Row.STRIDE + Row.FLAGS] = 0;
    this._wakeClock();
  }

  /** Grows `_data` (at least doubling it) to hold `rows` rows: one copy for a whole batch of adds. */
  private _reserve(rows: number): void {
    const data = this._data;
    if (rows * Row.STRIDE <= data.length) return;
    const grown = new Float64Array(Math.max(rows * Row.STRIDE, data.length * 2));
    grown.set(data);
    this._data = grown;
  }

  /** @internal Takes a tween out of whichever list holds it (a stale handle is a no-op). */
  _remove(tween: Tween): void {
    const where = tween._where;
    if (where === Where.NOWHERE) return;
    const index = tween._index;
    if (where === Where.SLEEPING) this._heapRemove(index);
    else if (where === Where.LATE) this._late[index] = null;
    else {
      const list = this._active;
      if (list[index] !== tween) return;
      if (tween._effect === undefined) this._materialize(tween);
      const lastIndex = --this._count;
      const last = list[lastIndex] as Tween;
      if (last !== tween) {
        list[index] = last;
        last._index = index;
        this._easings[index] = this._easings[lastIndex] as BeforeFlagEasing;
        this._targets[index] = this._targets[lastIndex] as Record<string, unknown> | null;
        this._keys[index] = this._keys[lastIndex] as string;
        this._data.copyWithin(
          index * Row.STRIDE,
          lastIndex * Row.STRIDE,
          lastIndex * Row.STRIDE + Row.STRIDE,
        );
      }
      list[lastIndex] = null;
      this._easings[lastIndex] = idle;
      this._targets[lastIndex] = null;
      this._keys[lastIndex] = '';
    }
    tween._where = Where.NOWHERE;
    tween._index = -1;
  }

  // A binary min-heap of sleepers on their wake times, which sit in `_wakes` (a double array:
  // no boxed number per tween); each tween knows its index, so removal is O(log n).
  private _heapPush(tween: Tween, wake: number): void {
    tween._where = Where.SLEEPING;
    this._heap.push(tween);
    this._wakes.push(wake);
    this._siftUp(this._heap.length - 1, tween, wake);
  }

  private _heapPop(): Tween {
    const top = this._heap[0] as Tween;
    this._heapRemove(0);
    top._where = Where.NOWHERE;
    top._index = -1;
    return top;
  }

  private _heapRemove(index: number): void {
    const heap = this._heap;
    const last = heap.pop() as Tween;
    const wake = this._wakes.pop() as number;
    if (index < heap.length) {
      heap[index] = last;
      this._wakes[index] = wake;
      last._index = index;
      this._siftDown(index, last, wake);
      if (last._index === index) this._siftUp(index, last, wake);
    }
  }

  private _siftUp(start: number, tween: Tween, wake: number): void {
    const heap = this._heap;
    const wakes = this._wakes;
    let i = start;
    while (i > 0) {
      const parent = (i - 1) >> 1;
      const above = wakes[parent] as number;
      if (above <= wake) break;
      const moved = heap[parent] as Tween;
      heap[i] = moved;
      wakes[i] = above;
      moved._index = i;
      i = parent;
    }
    heap[i] = tween;
    wakes[i] = wake;
    tween._index = i;
  }

  private _siftDown(start: number, tween: Tween, wake: number): void {
    const heap = this._heap;
    const wakes = this._wakes;
    const n = heap.length;
    let i = start;
    for (;;) {
      let child = 2 * i + 1;
      if (child >= n) break;
      const right = child + 1;
      if (right < n && (wakes[right] as number) < (wakes[child] as number)) child = right;
      const below = wakes[child] as number;
      if (below >= wake) break;
      const moved = heap[child] as Tween;
      heap[i] = moved;
      wakes[i] = below;
      moved._index = i;
      i = child;
    }
    heap[i] = tween;
    wakes[i] = wake;
    tween._index = i;
  }

  private _wakeClock(): void {
    if (this._clock !== undefined && this._stopClock === undefined) {
      this._stopClock = this._clock.start(this._onFrame);
    }
  }

  private _sleepClock(): void {
    if (this._stopClock !== undefined && this.size === 0 && this._systems.length === 0) {
      const stop = this._stopClock;
      this._stopClock = undefined;
      stop();
    }
  }
}
