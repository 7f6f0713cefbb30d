import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { EffectTiming } from '../../src/timing/types';
import { KeyframeEffect } from '../../src/tween/keyframes';
import { type AnimateOptions, Scheduler, type Tween } from '../../src/tween/scheduler';

// `animate(target, { key: [a, b] }, …)` played forwards without callbacks makes an inline tween
// (no KeyframeEffect until one is needed). These tests hold it against the general path,
// `play(new KeyframeEffect(…))`, which is what every other form takes.

const quad = (x: number): number => (x < 0.5 ? 2 * x * x : 1 - ((-2 * x + 2) * (-2 * x + 2)) / 2);

/** Whether `animate` took the inline path (the tween has no effect object yet). */
function isInline(tween: Tween): boolean {
  return (tween as unknown as { _effect: unknown })._effect === undefined;
}

function state(tween: Tween) {
  return {
    playState: tween.playState,
    currentTime: tween.currentTime,
    startTime: tween.startTime,
    pending: tween.pending,
    playbackRate: tween.playbackRate,
  };
}

type Action = 'none' | 'pause' | 'play' | 'reverse' | 'finish' | 'cancel' | 'seek' | 'effect';

/** Runs the same script on an inline tween and a general one; both must agree at every step. */
function compare(
  timing: EffectTiming & { playbackRate?: number },
  a: number,
  b: number,
  script: readonly { dt: number; action: Action; at: number }[],
): void {
  const inline = new Scheduler();
  const general = new Scheduler();
  const p = { x: -7 };
  const q = { x: -7 };
  const options: AnimateOptions = { ...timing, easing: quad };
  const t1 = inline.animate(p, { x: [a, b] }, options);
  const t2 = general.play(new KeyframeEffect(q, { x: [a, b] }, general.normalize(options)), {
    playbackRate: timing.playbackRate ?? 1,
  });
  expect(isInline(t1)).toBe(
    (timing.playbackRate ?? 1) > 0 && general.normalize(options).endTime > 0,
  );
  let time = 1000;
  inline.tick(time);
  general.tick(time);
  for (const { dt, action, at } of script) {
    const both = (f: (t: Tween) => void) => {
      let e1: unknown;
      let e2: unknown;
      try {
        f(t1);
      } catch (error) {
        e1 = error;
      }
      try {
        f(t2);
      } catch (error) {
        e2 = error;
      }
      expect(String(e1)).toBe(String(e2));
    };
    if (action === 'pause') both((t) => t.pause());
    else if (action === 'play') both((t) => t.play());
    else if (action === 'reverse') both((t) => t.reverse());
    else if (action === 'finish') both((t) => t.finish());
    else if (action === 'cancel') both((t) => t.cancel());
    else if (action === 'seek') both((t) => (t.currentTime = at));
    else if (action === 'effect') {
      const e1 = t1.effect as KeyframeEffect;
      const e2 = t2.effect as KeyframeEffect;
      expect(e1).toBeInstanceOf(KeyframeEffect);
      expect(e1.target).toBe(p);
      expect(e1.timing).toEqual(e2.timing);
      expect(e1.channels.map((c) => [c.key, [...c.values], c.captured, [...c.underlying]])).toEqual(
        e2.channels.map((c) => [c.key, [...c.values], c.captured, [...c.underlying]]),
      );
    }
    expect(p.x).toBe(q.x);
    expect(state(t1)).toEqual(state(t2));
    time += dt;
    inline.tick(time);
    general.tick(time);
    expect(p.x, `after the tick at ${time} (${action})`).toBe(q.x);
    expect(state(t1)).toEqual(state(t2));
    expect(inline.size).toBe(general.size);
    expect(inline.activeCount).toBe(general.activeCount);
  }
}

describe('animate inline ({ key: [a, b] }) and the general path agree', () => {
  it('for random timings, rates, tick steps and controls: values and Animation state at every step', () => {
    fc.assert(
      fc.property(
        fc.record({
          delay: fc.constantFrom(0, 0, 50, -30),
          endDelay: fc.constantFrom(0, 40, -20),
          duration: fc.constantFrom(0, 100, 250.5, 1000),
          iterations: fc.constantFrom(1, 2, 0.5),
          iterationStart: fc.constantFrom(0, 0, 0.25),
          direction: fc.constantFrom('normal', 'normal', 'reverse', 'alternate' as const),
          fill: fc.constantFrom('none', 'forwards', 'both' as const),
          playbackRate: fc.constantFrom(1, 1, 2, 0.5, -1),
        }),
        fc.integer({ min: -100, max: 100 }),
        fc.integer({ min: -100, max: 100 }),
        fc.array(
          fc.record({
            dt: fc.integer({ min: 0, max: 120 }),
            action: fc.constantFrom<Action>(
              'none',
              'none',
              'none',
              'pause',
              'play',
              'reverse',
              'finish',
              'cancel',
              'seek',
              'effect',
            ),
            at: fc.integer({ min: -50, max: 1200 }),
          }),
          { minLength: 1, maxLength: 25 },
        ),
        (timing, a, b, script) => compare(timing, a, b, script),
      ),
      { numRuns: 400, seed: 20261213, endOnFailure: true },
    );
  });

  it('takes the inline path only for the two-value form played forwards without callbacks', () => {
    const s = new Scheduler();
    const o = { x: 0, y: 0 };
    expect(isInline(s.animate(o, { x: [0, 1] }, 100))).toBe(true);
    expect(isInline(s.animate(o, { x: [0, 1] }, { duration: 100, playbackRate: 2 }))).toBe(true);
    expect(isInline(s.animate(o, { x: [0, 1], y: [0, 1] }, 100))).toBe(false);
    expect(isInline(s.animate(o, { x: 1 }, 100))).toBe(false);
    expect(isInline(s.animate(o, { x: [0, 1] }, { duration: 100, playbackRate: -1 }))).toBe(false);
    expect(isInline(s.animate(o, { x: [0, 1] }, { duration: 100, onUpdate: () => {} }))).toBe(
      false,
    );
    expect(isInline(s.animate(o, { x: [0, 1] }, 0))).toBe(false); // ends at 0: finished at once
    expect(isInline(new Scheduler({ compat: 'chromium' }).animate(o, { x: [0, 1] }, 100))).toBe(
      false,
    );
  });

  it('writes the same values as the general path, keeps the underlying value for cancel, and leaves nothing behind', () => {
    const s = new Scheduler();
    const o = { x: 42 };
    const tween = s.animate(o, { x: [0, 100] }, { duration: 1000, easing: quad });
    expect(isInline(tween)).toBe(true);
    s.tick(0);
    expect(o.x).toBe(0);
    s.tick(250);
    expect(o.x).toBe(100 * quad(0.25));
    expect(isInline(tween)).toBe(true); // still no effect object on the fast path
    tween.cancel();
    expect(o.x).toBe(42);
    expect(isInline(tween)).toBe(false);
    expect((tween.effect as KeyframeEffect).channels[0]?.underlying).toEqual([42]);
    expect(s.size).toBe(0);
  });

  it('an inline first write that throws is reported and stops the tween, as the general path', () => {
    const errors: unknown[] = [];
    const s = new Scheduler({ onError: (e) => errors.push(e) });
    const frozen = Object.freeze({ x: 1 });
    const tween = s.animate(frozen, { x: [0, 100] }, 1000);
    expect(isInline(tween)).toBe(true);
    s.tick(0);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toBeInstanceOf(TypeError);
    expect(tween.playState).toBe('idle');
    expect(s.size).toBe(0);
    expect(frozen.x).toBe(1);
  });

  it('a finished promise read before the first tick resolves as the general path does', async () => {
    const s = new Scheduler();
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 10] }, 100);
    const done = tween.finished;
    s.tick(0);
    s.tick(50);
    expect(o.x).toBe(5);
    s.tick(100);
    await expect(done).resolves.toBe(tween);
    expect(tween.playState).toBe('finished');
    expect(s.size).toBe(0);
  });
});
