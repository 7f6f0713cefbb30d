/**
 * Interruption without a jerk: send a playing tween somewhere else, starting from where it is
 * with the velocity it has.
 */
import { easingDerivative } from '../easing/derivative';
import type { EasingFunction } from '../easing/types';
import { typeError } from '../internal/assert';
import { computeTiming } from '../timing/compute';
import type { EffectTiming } from '../timing/types';
import { Channel, KeyframeEffect, type KeyframeValue } from './keyframes';
import type { Tween } from './scheduler';

/**
 * Redirects `tween` (playing a keyframe effect) to the values `to`, in place: the same tween
 * object, callbacks and `finished` promise, restarted now at local time 0 with playback rate 1.
 *
 * Each property starts at its current value v₀ with its current velocity v (units per ms),
 * computed analytically by the chain rule: v = (dvalue/dprogress of the keyframe interval,
 * with the interval easing's `easingDerivative`) × (the timing easing's derivative at the
 * directed progress) × (±playbackRate / duration); 0 outside the active phase. The new curve
 * for a property going from a = v₀ to b over duration D with easing E is
 *   value(p) = lerp(a, b, E(p)) + c·p·(1 − p)²,   c = v·D − (b − a)·E′(0),
 * so value(0) = a, value(1) = b exactly, and dvalue/dt at the start equals v exactly (the
 * correction vanishes at both ends and has slope 1 at p = 0). Properties of the old effect not
 * named in `to` keep their old final value as their target (and their velocity).
 *
 * `timing` (a duration or a timing dictionary) defaults to the old duration, easing and fill;
 * the velocity match assumes the new timing starts at progress 0 (no delay, iterationStart 0).
 * The values the old effect would restore (`fill: 'none'`) carry over.
 *
 * Throws TypeError when the tween does not play a keyframe effect or `to` is not an object of
 * numbers / arrays of numbers of the right shapes. Returns the tween.
 */
export function retarget(
  tween: Tween,
  to: Readonly<Record<string, KeyframeValue>>,
  timing?: number | EffectTiming,
): Tween {
  const effect = tween.effect;
  if (!(effect instanceof KeyframeEffect)) {
    typeError('retarget', 'tween', 'a tween playing a keyframe effect (scheduler.animate)', effect);
  }
  if (typeof to !== 'object' || to === null) typeError('retarget', 'to', 'an object of values', to);
  const old = effect.timing;
  const input: EffectTiming = typeof timing === 'number' ? { duration: timing } : (timing ?? {});
  const merged: EffectTiming = {
    duration: old.duration,
    easing: old.easing,
    fill: old.fill,
    ...input,
  };
  const scheduler = tween.scheduler;
  const eased = scheduler.normalize(merged);
  const linear = scheduler.normalize({ ...merged, easing: 'linear' });
  const segmentEasing = eased.easing === linear.easing ? undefined : eased.easing;
  const startSlope =
    segmentEasing === undefined ? 1 : easingDerivative(segmentEasing as EasingFunction)(0);
  const duration = linear.duration;

  // Where the old tween is: transformed progress, and d(progress)/dt for the velocity.
  const rate = tween.playbackRate;
  const current = tween.currentTime;
  const computed = computeTiming(old, current, { playbackRate: rate });
  const progress = computed.progress;
  let progressRate = 0; // d(transformed progress)/dt, per ms
  if (
    progress !== null &&
    computed.phase === 'active' &&
    old.duration > 0 &&
    Number.isFinite(old.duration)
  ) {
    const directed = computed.directedProgress ?? 0;
    const sign = computed.currentDirection === 'reverse' ? -1 : 1;
    progressRate =
      (easingDerivative(old.easing as EasingFunction)(directed) * sign * rate) / old.duration;
  }
  const record = effect.target as Record<string, unknown>;

  const channels: Channel[] = [];
  const keys = new Set<string>([...effect.channels.map((c) => c.key), ...Object.keys(to)]);
  for (const key of keys) {
    const previous = effect.channels.find((c) => c.key === key);
    const goal = to[key];
    const dim = previous ? previous.dim : Array.isArray(goal) ? goal.length : 0;
    const width = dim === 0 ? 1 : dim;
    const from = new Float64Array(width);
    const velocity = new Float64Array(width);
    if (previous) {
      if (!previous.captured) previous.capture(record);
      const p = progress ?? 0;
      for (let k = 0; k < width; k++) {
        from[k] = progress === null ? readComponent(record, key, k, dim) : previous.valueAt(p, k);
        if (progressRate !== 0) {
          const slope = previous.slope(p, k, (j, t) => {
            const e = previous.easings[j];
            return e === undefined ? 1 : easingDerivative(e as EasingFunction)(t);
          });
          velocity[k] = slope * progressRate;
        }
      }
    } else {
      for (let k = 0; k < width; k++) from[k] = readComponent(record, key, k, dim);
    }
    const target = new Float64Array(width);
    if (goal === undefined) {
      if (!previous) continue;
      const last = previous.values.length / width - 1;
      for (let k = 0; k < width; k++) target[k] = previous.values[last * width + k] as number;
    } else if (dim === 0) {
      if (typeof goal !== 'number' || !Number.isFinite(goal))
        typeError('retarget', `to.${key}`, 'a finite number', goal);
      target[0] = goal;
    } else {
      if (
        !Array.isArray(goal) ||
        goal.length !== dim ||
        !goal.every((v) => typeof v === 'number' && Number.isFinite(v))
      ) {
        typeError('retarget', `to.${key}`, `an array of ${dim} finite numbers`, goal);
      }
      target.set(goal);
    }
    const toValue = (a: Float64Array): KeyframeValue =>
      dim === 0 ? (a[0] as number) : Array.from(a);
    const channel = new Channel(
      key,
      [
        { offset: 0, value: toValue(from), easing: segmentEasing },
        { offset: 1, value: toValue(target), easing: undefined },
      ],
      dim,
    );
    const bump = new Float64Array(width);
    let any = false;
    if (duration > 0 && Number.isFinite(duration)) {
      for (let k = 0; k < width; k++) {
        const c =
          (velocity[k] as number) * duration -
          ((target[k] as number) - (from[k] as number)) * startSlope;
        if (Number.isFinite(c) && c !== 0) {
          bump[k] = c;
          any = true;
        }
      }
    }
    if (any) channel.bump = Array.from(bump);
    if (previous?.captured) {
      for (let k = 0; k < width; k++) channel.underlying[k] = previous.underlying[k] as number;
      channel.captured = true;
    } else if (previous === undefined) {
      channel.capture(record);
    }
    channels.push(channel);
  }
  tween._replace(new KeyframeEffect(effect.target, [], linear, channels));
  return tween;
}

function readComponent(
  record: Record<string, unknown>,
  key: string,
  k: number,
  dim: number,
): number {
  const value = record[key];
  if (dim === 0) {
    if (typeof value !== 'number') typeError('retarget', `target.${key}`, 'a number', value);
    return value;
  }
  const array = value as ArrayLike<unknown> | undefined;
  const v = array?.[k];
  if (typeof v !== 'number')
    typeError('retarget', `target.${key}`, `an array of ${dim} numbers`, value);
  return v;
}
