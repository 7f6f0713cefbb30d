/**
 * Which of the sampling loop's easing call sites a tween's easing is called from.
 *
 * A JS call that V8 does not inline passes its double argument and returns its double result
 * boxed, each in a fresh 16-byte HeapNumber: 32 bytes per tween per frame. V8 inlines a call
 * site that has only seen closures of one function literal (its feedback is then that
 * literal's feedback cell), and never one that has seen two literals (megamorphic). With one
 * call site, a scheduler whose tweens mix `ease`, `steps(4)` and a user's function (or a
 * process that once ran another easing there) allocates on every frame. So the loop's plain
 * path (the steady state of a `{ key: [a, b] }` tween: direction normal, iteration 0) has
 * `EASING_SITES` call sites, and each easing family (the closures of one function literal)
 * gets its own, module-wide (the feedback belongs to the loop's code, which every scheduler
 * shares): the first `EASING_SITES − 1` families seen in the process take one each, every
 * later one shares the last. The general path (other directions and iterations, a tween's
 * first sample) keeps one call site, which inlines one family only: it is not the steady
 * state of most tweens, and V8's inlining budget (920 bytes of bytecode per optimised
 * function; a cubic-bezier takes 506 of them) would not hold a second copy of each family.
 *
 * Families: casteljau's own easings by their registered description (every cubic-bezier and
 * `ease*` keyword of the exact solver is one closure of `exactEasing`, every `steps` one of
 * `steps`, every `linear()` one of `piecewiseLinear`; the identity cubic-bezier, `linear` and
 * Chromium's solver are literals of their own), any other function by identity. A wrong guess
 * costs speed, never a value: every site calls `easing(x, false)`.
 */
import { describeEasing, factoryDerivative } from '../easing/registry';
import type { EasingFunction } from '../easing/types';

/** How many easing call sites the sampling loop has (`Scheduler._ease`). */
export const EASING_SITES = 6;

const familySites = new Map<string, number>();
// biome-ignore lint/complexity/noBannedTypes: keys are any easing function
const functionSites = new WeakMap<Function, number>();
let nextSite = 0;

/** The family of one of casteljau's easings (one function literal each), else undefined. */
function family(easing: EasingFunction): string | undefined {
  const d = describeEasing(easing);
  if (d === undefined) return undefined;
  if (d.type === 'steps' || d.type === 'linear-function') return d.type;
  if (d.type === 'keyword') {
    if (d.name === 'linear') return 'linear';
    if (d.name === 'step-start' || d.name === 'step-end') return 'steps';
  } else if (d.x1 === d.y1 && d.x2 === d.y2 && factoryDerivative(easing) === undefined) {
    return 'identity';
  }
  // A cubic-bezier: Chromium's solver is the one its factory registered with a derivative (a
  // derivative attached later, as `easingDerivative` does for velocity, does not count).
  return factoryDerivative(easing) === undefined ? 'cubic-bezier' : 'cubic-bezier-chromium';
}

/** The call site (0 ≤ site < EASING_SITES) that calls `easing` in the sampling loop. */
export function easingSite(easing: EasingFunction): number {
  const key = family(easing);
  const known = key === undefined ? functionSites.get(easing) : familySites.get(key);
  if (known !== undefined) return known;
  const site = nextSite < EASING_SITES - 1 ? nextSite++ : EASING_SITES - 1;
  if (key === undefined) functionSites.set(easing, site);
  else familySites.set(key, site);
  return site;
}
