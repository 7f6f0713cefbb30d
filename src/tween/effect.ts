/**
 * The extension point of the tween runtime: an `Effect` is anything with a timing that writes
 * something for a given progress. `Scheduler.play(effect)` turns one into a playing `Tween`;
 * keyframe effects (`animate`), timelines, `followPath` and the DOM targets are all effects.
 */
import type { NormalizedTiming } from '../timing/types';

/**
 * A timed effect (Web Animations' `AnimationEffect`).
 *
 * The scheduler computes the effect's timing at the tween's current time (its local time) and
 * calls `apply` with the transformed progress whenever the effect is in effect, or `clear`
 * once when it stops being in effect. Contract for implementers:
 * - `apply` and `clear` run inside the scheduler's hot loop: they must not allocate per call
 *   and must not call back into the scheduler (queue work for a callback instead);
 * - `timing` is read when the effect starts playing and again after the owning tween's
 *   `invalidate()`: an effect whose timing changes calls the function given to `attach`.
 */
export interface Effect {
  /** When the effect plays: delay, duration, iterations, direction, fill, easing (ms). */
  readonly timing: NormalizedTiming;
  /**
   * Writes the effect's output. `progress` is the transformed progress (the easing applied to
   * the directed progress; may leave [0, 1] with an overshooting easing), `iteration` the
   * current iteration (0-based, may be ∞), `forwards` whether the effect's own time is
   * running forwards (playback rate ≥ 0 and not in a reversed iteration): a group passes it on.
   */
  apply(progress: number, iteration: number, forwards: boolean): void;
  /** The effect is no longer in effect: put back what was there before its first `apply`. */
  clear(): void;
  /**
   * Optional: called once by each tween that plays the effect with a function that tells the
   * tween to re-read `timing` (a timeline calls it when a child is added).
   */
  attach?(invalidate: () => void): void;
}
