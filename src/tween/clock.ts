/**
 * Clocks: where a scheduler's time comes from. A clock calls its subscribers once per frame
 * with the frame's timestamp in milliseconds, the same value for every subscriber of that
 * frame. Nothing here reads `Date.now()` or `performance.now()`, and nothing touches a DOM
 * global until a `rafClock` actually starts.
 */
import { assertFinite, typeError } from '../internal/assert';

/** A source of frame times (ms). */
export interface Clock {
  /**
   * Starts calling `onFrame(time)` once per frame, `time` in ms and constant within a frame.
   * Returns a function that stops this subscription (idempotent).
   */
  start(onFrame: (time: number) => void): () => void;
}

/** Where a `rafClock` reads the frame time. */
export type FrameTimeSource = 'raf' | 'document-timeline';

export interface RafClockOptions {
  /**
   * `'raf'` (default): the timestamp requestAnimationFrame passes to its callback (the
   * frame's start time, shared by every callback of that frame). `'document-timeline'`:
   * `document.timeline.currentTime` read in the frame, the clock CSS animations run on.
   */
  readonly source?: FrameTimeSource;
}

/** The slice of `window` a rafClock needs; looked up on `globalThis` when the clock starts. */
interface FrameHost {
  requestAnimationFrame(callback: (time: number) => void): number;
  cancelAnimationFrame(handle: number): void;
  document?: { timeline?: { currentTime: unknown } };
}

function frameHost(): FrameHost {
  const host = globalThis as unknown as Partial<FrameHost>;
  if (typeof host.requestAnimationFrame !== 'function') {
    throw new TypeError(
      'rafClock: requestAnimationFrame is not available here (use manualClock() outside a browser)',
    );
  }
  return host as FrameHost;
}

/**
 * A clock driven by `requestAnimationFrame`. One rAF request per frame serves every
 * subscriber, all with the same time; no frame is requested while nobody is subscribed.
 * Touches no DOM global until the first subscription starts; throws a TypeError then if there
 * is no `requestAnimationFrame`.
 */
export function rafClock(options: RafClockOptions = {}): Clock {
  const source = options.source ?? 'raf';
  if (source !== 'raf' && source !== 'document-timeline') {
    typeError('rafClock', 'options.source', '"raf" or "document-timeline"', source);
  }
  let subscribers: ((time: number) => void)[] = [];
  let request = 0;
  let host: FrameHost | undefined;
  const frame = (stamp: number): void => {
    request = 0;
    let time = stamp;
    if (source === 'document-timeline') {
      const t = host?.document?.timeline?.currentTime;
      if (typeof t === 'number') time = t;
    }
    const list = subscribers; // copy-on-write: a (un)subscribe during the frame makes a new array
    if (list.length > 0 && host) request = host.requestAnimationFrame(frame);
    for (let i = 0; i < list.length; i++) list[i]?.(time);
  };
  return {
    start(onFrame) {
      host ??= frameHost();
      subscribers = [...subscribers, onFrame];
      if (request === 0) request = host.requestAnimationFrame(frame);
      let active = true;
      return () => {
        if (!active) return;
        active = false;
        subscribers = subscribers.filter((s) => s !== onFrame);
        if (subscribers.length === 0 && request !== 0 && host) {
          host.cancelAnimationFrame(request);
          request = 0;
        }
      };
    },
  };
}

/** A clock you drive yourself: for Node, tests, games, video export. */
export interface ManualClock extends Clock {
  /** The last time set (ms); 0 initially. */
  readonly time: number;
  /** Sets the time and calls every subscriber with it, synchronously. */
  set(time: number): void;
  /** `set(time + dt)`. */
  advance(dt: number): void;
}

/**
 * A clock that only moves when told: `set(t)` and `advance(dt)` call every subscriber
 * synchronously with the new time. Throws a RangeError for a non-finite time.
 */
export function manualClock(initialTime = 0): ManualClock {
  assertFinite('manualClock', 'initialTime', initialTime);
  let time = initialTime;
  let subscribers: ((time: number) => void)[] = [];
  const set = (t: number): void => {
    assertFinite('manualClock.set', 'time', t);
    time = t;
    const list = subscribers;
    for (let i = 0; i < list.length; i++) list[i]?.(t);
  };
  return {
    get time() {
      return time;
    },
    set,
    advance(dt) {
      set(time + dt);
    },
    start(onFrame) {
      subscribers = [...subscribers, onFrame];
      let active = true;
      return () => {
        if (!active) return;
        active = false;
        subscribers = subscribers.filter((s) => s !== onFrame);
      };
    },
  };
}
