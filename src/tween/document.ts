/**
 * The convenience default: one scheduler per document, on that document's frames, created on
 * first use. This mirrors `document.timeline` (each document owns its default timeline) rather
 * than a module-level singleton: it is keyed by the document object in a WeakMap, so iframes
 * get their own, it dies with its document, and nothing exists until `animate` is called. Core
 * code never uses it; tests, Node and games create their own `Scheduler`.
 */
import { typeError } from '../internal/assert';
import { rafClock } from './clock';
import type { Keyframes } from './keyframes';
import { type AnimateOptions, Scheduler, type Tween } from './scheduler';

const schedulers = new WeakMap<object, Scheduler>();

/**
 * The default scheduler of `doc` (default: the global `document`), on a `rafClock` reading
 * `document.timeline` time so its tweens line up with CSS animations. Throws TypeError outside
 * a browser (create a `Scheduler` with a `manualClock()` there).
 */
export function documentScheduler(doc?: object): Scheduler {
  const host = doc ?? (globalThis as { document?: object }).document;
  if (typeof host !== 'object' || host === null) {
    typeError(
      'documentScheduler',
      'doc',
      'a document (outside a browser, create a Scheduler)',
      host,
    );
  }
  let scheduler = schedulers.get(host);
  if (scheduler === undefined) {
    scheduler = new Scheduler({ clock: rafClock({ source: 'document-timeline' }) });
    schedulers.set(host, scheduler);
  }
  return scheduler;
}

/** `documentScheduler().animate(target, keyframes, timing)`: see `Scheduler.animate`. */
export function animate(
  target: object,
  keyframes: Keyframes,
  timing?: number | AnimateOptions,
): Tween {
  return documentScheduler().animate(target, keyframes, timing);
}
