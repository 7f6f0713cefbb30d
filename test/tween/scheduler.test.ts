import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { computeTiming } from '../../src/timing/compute';
import { normalizeTiming } from '../../src/timing/normalize';
import type { EffectTiming } from '../../src/timing/types';
import { manualClock } from '../../src/tween/clock';
import { lerp } from '../../src/tween/interpolate';
import { Scheduler, type Tween } from '../../src/tween/scheduler';

const quad = (x: number): number => (x < 0.5 ? 2 * x * x : 1 - ((-2 * x + 2) * (-2 * x + 2)) / 2);

describe('values equal computeTiming at every tick', () => {
  const timingArb = fc.record({
    delay: fc.integer({ min: -500, max: 500 }),
    endDelay: fc.integer({ min: -300, max: 300 }),
    duration: fc.oneof(fc.constant(0), fc.integer({ min: 1, max: 1000 })),
    iterations: fc.oneof(
      fc.constant(0),
      fc.constant(1),
      fc.constant(2.5),
      fc.integer({ min: 1, max: 4 }),
    ),
    iterationStart: fc.oneof(fc.constant(0), fc.constant(0.25), fc.constant(1.5)),
    direction: fc.constantFrom('normal', 'reverse', 'alternate', 'alternate-reverse' as const),
    fill: fc.constantFrom('none', 'forwards', 'backwards', 'both', 'auto' as const),
  });
  it('for random timings, playback rates and tick times (fast and full paths agree with the model)', () => {
    fc.assert(
      fc.property(
        timingArb,
        fc.constantFrom(1, 2, 0.5, -1, -0.75),
        fc.array(fc.integer({ min: 1, max: 120 }), { minLength: 5, maxLength: 60 }),
        (timing, rate, steps) => {
          const s = new Scheduler();
          const target = { x: -7 };
          const full: EffectTiming = { ...timing, easing: quad };
          const normalized = normalizeTiming(full);
          const tween = s.animate(target, { x: [10, 110] }, { ...full, playbackRate: rate });
          let t = 0;
          s.tick(t);
          for (const dt of steps) {
            t += dt;
            s.tick(t);
            const local = tween.currentTime;
            const computed = computeTiming(normalized, local, { playbackRate: rate });
            const expected = computed.progress === null ? -7 : lerp(10, 110, computed.progress);
            if (target.x !== expected) {
              throw new Error(
                `t=${t} local=${local} phase=${computed.phase}: x=${target.x}, expected ${expected} (exact)`,
              );
            }
          }
        },
      ),
      { numRuns: 300, seed: 4041, endOnFailure: true },
    );
  });

  it('a plain row (normal direction, iterationStart 0) leaves its first iteration through the general path', () => {
    const s = new Scheduler();
    const o = { x: -1 };
    const updates: number[] = [];
    let repeats = 0;
    const timing: EffectTiming = { duration: 100, iterations: 2, easing: quad, fill: 'forwards' };
    const tween = s.animate(o, { x: [0, 200] }, timing);
    tween.onUpdate = () => updates.push(o.x);
    tween.onRepeat = () => repeats++;
    s.tick(1000);
    for (const t of [1030, 1060, 1090, 1120, 1150, 1199]) {
      s.tick(t);
      const { progress } = computeTiming(normalizeTiming(timing), t - 1000);
      expect(o.x).toBe(lerp(0, 200, progress ?? Number.NaN));
      expect(o.x).toBeCloseTo(lerp(0, 200, quad(((t - 1000) % 100) / 100)), 9);
      expect(repeats).toBe(t < 1100 ? 0 : 1);
    }
    expect(updates).toHaveLength(7);
    expect(updates[0]).toBe(0);
    s.tick(1300);
    expect(o.x).toBe(200);
    expect(tween.playState).toBe('finished');
  });

  it('goes through the fast path while active (the active array holds it, sleepers are out)', () => {
    const s = new Scheduler();
    const o = { x: 0 };
    s.animate(o, { x: [0, 100] }, { duration: 1000, delay: 100_000 });
    const running = s.animate({ y: 0 }, { y: [0, 1] }, { duration: 1e6 });
    s.tick(0);
    s.tick(16);
    expect(s.size).toBe(2);
    expect(s.activeCount).toBe(1); // the delayed tween sleeps until 100 s
    expect(running.playState).toBe('running');
    s.tick(100_500);
    expect(o.x).toBe(50);
    expect(s.activeCount).toBe(2);
  });
});

describe('sleepers (the wake-time heap)', () => {
  it('many delayed tweens wake in order, and cancelling sleepers in the middle keeps the heap right', () => {
    const s = new Scheduler();
    const n = 60;
    const objects = Array.from({ length: n }, () => ({ x: -1 }));
    const delays = objects.map((_, i) => ((i * 37) % 61) * 10);
    const tweens = objects.map((o, i) =>
      s.animate(o, { x: [0, 100] }, { duration: 100, delay: delays[i] as number }),
    );
    s.tick(0);
    s.tick(5);
    expect(s.activeCount).toBe(delays.filter((d) => d <= 5).length);
    for (let i = 3; i < n; i += 7) (tweens[i] as Tween).cancel();
    for (let t = 10; t <= 800; t += 10) {
      s.tick(t);
      for (let i = 0; i < n; i++) {
        const cancelled = i >= 3 && (i - 3) % 7 === 0;
        const local = t - (delays[i] as number);
        const expected = cancelled || local < 0 ? -1 : local < 100 ? local : -1; // fill none: back to -1 after
        expect((objects[i] as { x: number }).x, `tween ${i} at t=${t}`).toBe(expected);
      }
    }
    expect(s.size).toBe(0);
  });
});

describe('tick rules', () => {
  it('all callbacks of a tick see the same time, after every write of the tick', () => {
    const s = new Scheduler();
    const a = { x: 0 };
    const b = { x: 0 };
    const seen: [number, number, number][] = [];
    s.animate(
      a,
      { x: [0, 100] },
      { duration: 1000, onUpdate: () => seen.push([s.time, a.x, b.x]) },
    );
    s.animate(
      b,
      { x: [0, 100] },
      { duration: 1000, onUpdate: () => seen.push([s.time, a.x, b.x]) },
    );
    s.tick(0);
    s.tick(250);
    expect(seen.slice(2)).toEqual([
      [250, 25, 25],
      [250, 25, 25],
    ]);
  });

  it('a tween created in a callback is first sampled on the next tick, at local time 0', () => {
    const s = new Scheduler();
    const late = { x: -1 };
    let created: Tween | undefined;
    s.animate(
      { x: 0 },
      { x: [0, 1] },
      {
        duration: 100,
        onStart: () => {
          created = s.animate(late, { x: [0, 100] }, { duration: 1000 });
        },
      },
    );
    s.tick(0);
    expect(late.x).toBe(-1);
    expect(created?.pending).toBe(true);
    s.tick(40);
    expect(late.x).toBe(0);
    expect(created?.startTime).toBe(40);
    s.tick(140);
    expect(late.x).toBe(10);
  });

  it('a cancelled tween never writes again, even when cancelled from a callback mid-tick', () => {
    const s = new Scheduler();
    const o = { x: 5 };
    const victim = s.animate(o, { x: [0, 100] }, { duration: 1000, fill: 'forwards' });
    s.animate(
      { y: 0 },
      { y: [0, 1] },
      {
        duration: 1000,
        onUpdate: () => {
          if (s.time >= 100) victim.cancel();
        },
      },
    );
    s.tick(0);
    s.tick(50);
    expect(o.x).toBe(5);
    s.tick(100);
    expect(o.x).toBe(5); // cancel restored the value from before the first write
    for (const t of [200, 900, 2000]) {
      s.tick(t);
      expect(o.x).toBe(5);
    }
    expect(victim.playState).toBe('idle');
  });

  it('a throwing callback goes to onError; every other tween and callback goes on', () => {
    const errors: unknown[] = [];
    const s = new Scheduler({ onError: (e) => errors.push(e) });
    const a = { x: 0 };
    const b = { x: 0 };
    let calls = 0;
    s.animate(
      a,
      { x: [0, 100] },
      {
        duration: 1000,
        onUpdate: () => {
          throw new Error('boom');
        },
      },
    );
    s.animate(b, { x: [0, 100] }, { duration: 1000, onUpdate: () => calls++ });
    for (const t of [0, 100, 200, 300]) s.tick(t);
    expect(errors).toHaveLength(4);
    expect(calls).toBe(4);
    expect(a.x).toBe(30);
    expect(b.x).toBe(30);
  });

  it('a throwing effect is reported, stopped, and does not stop the others', () => {
    const errors: unknown[] = [];
    const s = new Scheduler({ onError: (e) => errors.push(e) });
    const timing = s.normalize({ duration: 100 });
    const bad = s.play({
      timing,
      apply: () => {
        throw new Error('effect');
      },
      clear: () => {},
    });
    const o = { x: 0 };
    s.animate(o, { x: [0, 100] }, 100);
    s.tick(0);
    s.tick(50);
    expect(errors).toHaveLength(1);
    expect(bad.playState).toBe('idle');
    expect(o.x).toBe(50);
  });

  it('callbacks fire in order: onStart, onRepeat per iteration, onUpdate, onComplete once', () => {
    const s = new Scheduler();
    const log: string[] = [];
    const tween = s.animate(
      { x: 0 },
      { x: [0, 1] },
      {
        duration: 100,
        iterations: 3,
        delay: 50,
        onStart: () => log.push(`start@${s.time}`),
        onRepeat: () => log.push(`repeat@${s.time}`),
        onComplete: () => log.push(`complete@${s.time}`),
      },
    );
    for (let t = 0; t <= 500; t += 25) s.tick(t);
    expect(log).toEqual(['start@50', 'repeat@150', 'repeat@250', 'complete@350']);
    expect(tween.playState).toBe('finished');
    expect(s.size).toBe(0);
  });

  it('a finished tween is released and a held fill costs nothing', async () => {
    const s = new Scheduler();
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 100] }, { duration: 100, fill: 'forwards' });
    s.tick(0);
    s.tick(200);
    expect(o.x).toBe(100);
    expect(s.size).toBe(0);
    await expect(tween.finished).resolves.toBe(tween);
  });

  it('tick refuses re-entry and non-finite times', () => {
    const s = new Scheduler();
    expect(() => s.tick(Number.NaN)).toThrow(RangeError);
    s.animate({ x: 0 }, { x: [0, 1] }, { duration: 10, onUpdate: () => s.tick(5) });
    const errors: unknown[] = [];
    s.onError = (e) => errors.push(e);
    s.tick(0);
    expect(String(errors[0])).toMatch(/inside a tick/);
  });
});

describe('clock mapping: lag policy, time scale, fixed step', () => {
  it("lag 'none' passes jumps (both ways) straight through", () => {
    const s = new Scheduler();
    s.tick(1000);
    expect(s.time).toBe(1000);
    s.tick(1016);
    s.tick(6016);
    expect(s.time).toBe(6016);
    s.tick(3000);
    expect(s.time).toBe(3000);
  });

  it('GSAP-style smoothing credits `adjusted` ms for a step above the threshold or negative', () => {
    const s = new Scheduler({ lag: { threshold: 500, adjusted: 33 } });
    s.tick(0);
    s.tick(100);
    s.tick(5100);
    expect(s.time).toBe(133);
    s.tick(5116);
    expect(s.time).toBe(149);
    s.tick(4000);
    expect(s.time).toBe(182);
  });

  it('a tween under lag smoothing sees the smoothed time', () => {
    const s = new Scheduler({ lag: { threshold: 500, adjusted: 33 } });
    const o = { x: 0 };
    s.animate(o, { x: [0, 1000] }, 10_000);
    s.tick(0);
    s.tick(1000); // 1000 > 500: counts as 33
    expect(o.x).toBeCloseTo(3.3, 12);
  });

  it('timeScale speeds time up without a jump when it changes', () => {
    const clock = manualClock();
    const s = new Scheduler({ clock, timeScale: 2 });
    const o = { x: 0 };
    s.animate(o, { x: [0, 1000] }, 1000);
    clock.set(0);
    clock.set(100);
    expect(s.time).toBe(200);
    s.timeScale = 0.5;
    expect(s.time).toBe(200);
    clock.set(300);
    expect(s.time).toBe(300);
    expect(o.x).toBe(300);
    expect(() => {
      s.timeScale = -1;
    }).toThrow(RangeError);
  });

  it('fixed steps: whole steps, at most maxSteps per tick, alpha the remainder', () => {
    const steps: number[] = [];
    const s = new Scheduler({ fixedStep: { step: 10, maxSteps: 3 }, onStep: (t) => steps.push(t) });
    const o = { x: 0 };
    s.animate(o, { x: [0, 100] }, 100);
    s.tick(1000);
    expect(steps).toEqual([]);
    s.tick(1025);
    expect(steps).toEqual([1010, 1020]);
    expect(s.alpha).toBeCloseTo(0.5, 12);
    expect(o.x).toBe(10); // started at the first step (1010), sampled at 1020
    s.tick(1200); // 18 steps behind: 3 run, the rest is dropped, the fraction kept
    expect(steps).toEqual([1010, 1020, 1030, 1040, 1050]);
    expect(s.alpha).toBe(0);
    s.tick(1215);
    expect(steps.at(-1)).toBe(1060);
    expect(s.alpha).toBeCloseTo(0.5, 12);
  });

  it('advance(dt) is tick(previous + dt), and two schedulers share nothing', () => {
    const a = new Scheduler();
    const b = new Scheduler();
    a.advance(16);
    a.advance(16);
    expect(a.time).toBe(32);
    expect(b.time).toBe(0);
  });

  it('a scheduler on a clock subscribes while it has work and stops when idle', () => {
    const clock = manualClock();
    const s = new Scheduler({ clock });
    const o = { x: 0 };
    let frames = 0;
    s.onStep = () => frames++;
    s.animate(o, { x: [0, 1] }, 100);
    clock.set(0);
    clock.set(200);
    expect(o.x).toBe(0); // fill none: restored after the end
    clock.set(300);
    expect(frames).toBe(2);
  });
});

describe('Web Animations controls', () => {
  it('pause holds the time; play resumes from it on the next tick', () => {
    const s = new Scheduler();
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 1000] }, 1000);
    s.tick(0);
    s.tick(100);
    tween.pause();
    expect(tween.playState).toBe('paused');
    expect(tween.currentTime).toBe(100);
    s.tick(500);
    expect(o.x).toBe(100);
    tween.play();
    s.tick(600);
    expect(tween.currentTime).toBe(100);
    s.tick(700);
    expect(o.x).toBe(200);
  });

  it('currentTime seeks (written next tick); playbackRate keeps the current time', () => {
    const s = new Scheduler();
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 1000] }, 1000);
    s.tick(0);
    tween.currentTime = 400;
    s.tick(0);
    expect(o.x).toBe(400);
    tween.playbackRate = 2;
    expect(tween.currentTime).toBe(400);
    s.tick(100);
    expect(o.x).toBe(600);
    expect(() => {
      tween.currentTime = Number.NaN;
    }).toThrow(RangeError);
  });

  it('reverse plays back to 0 and finishes there', async () => {
    const s = new Scheduler();
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 1000] }, { duration: 1000, fill: 'both' });
    s.tick(0);
    s.tick(300);
    tween.reverse();
    expect(tween.playbackRate).toBe(-1);
    s.tick(400);
    expect(o.x).toBe(200);
    s.tick(800);
    expect(o.x).toBe(0);
    expect(tween.playState).toBe('finished');
    await expect(tween.finished).resolves.toBe(tween);
  });

  it('finish writes the end now and completes synchronously', () => {
    const s = new Scheduler();
    const o = { x: 0 };
    let done = 0;
    const tween = s.animate(
      o,
      { x: [0, 1000] },
      { duration: 1000, fill: 'forwards', onComplete: () => done++ },
    );
    s.tick(0);
    tween.finish();
    expect(o.x).toBe(1000);
    expect(done).toBe(1);
    expect(tween.playState).toBe('finished');
    const infinite = s.animate(
      o,
      { x: [0, 1] },
      { duration: 10, iterations: Number.POSITIVE_INFINITY },
    );
    expect(() => infinite.finish()).toThrow(/infinite/);
  });

  it('cancel rejects finished with an AbortError and restores the value', async () => {
    const s = new Scheduler();
    const o = { x: 3 };
    const tween = s.animate(o, { x: [0, 1000] }, 1000);
    const finished = tween.finished;
    s.tick(0);
    s.tick(500);
    expect(o.x).toBe(500);
    tween.cancel();
    expect(o.x).toBe(3);
    await expect(finished).rejects.toMatchObject({ name: 'AbortError' });
    expect(tween.playState).toBe('idle');
    expect(tween.currentTime).toBe(null);
  });

  it('play after finish restarts (auto-rewind) and onStart fires again', () => {
    const s = new Scheduler();
    let starts = 0;
    const o = { x: 0 };
    const tween = s.animate(o, { x: [0, 100] }, { duration: 100, onStart: () => starts++ });
    s.tick(0);
    s.tick(150);
    expect(tween.playState).toBe('finished');
    tween.play();
    s.tick(200);
    s.tick(250);
    expect(o.x).toBe(50);
    expect(starts).toBe(2);
  });

  it('validates its inputs at the boundary', () => {
    const s = new Scheduler();
    expect(() => s.animate({ x: 0 }, { x: [0, 1] }, { duration: -1 })).toThrow(TypeError);
    expect(() => new Scheduler({ lag: { threshold: 0, adjusted: 33 } })).toThrow(RangeError);
    expect(() => new Scheduler({ fixedStep: { step: 0 } })).toThrow(RangeError);
    expect(() => s.play({} as never)).toThrow(/Scheduler.play: effect must be an Effect/);
    const t = s.animate({ x: 0 }, { x: [0, 1] }, 10);
    expect(() => {
      t.playbackRate = Number.POSITIVE_INFINITY;
    }).toThrow(RangeError);
  });
});

describe('the first sample of a new tween', () => {
  it('is exact at local time 0 and queues onStart once, then onUpdate every tick', () => {
    const s = new Scheduler();
    const o = { x: 5 };
    const log: string[] = [];
    const tween = s.animate(
      o,
      { x: [10, 110] },
      {
        duration: 1000,
        easing: quad,
        onStart: () => log.push(`start@${s.time}:${o.x}`),
        onUpdate: () => log.push(`update@${s.time}:${o.x}`),
      },
    );
    s.tick(100);
    expect(tween.startTime).toBe(100);
    expect(o.x).toBe(10);
    s.tick(350);
    expect(o.x).toBe(lerp(10, 110, quad(0.25)));
    expect(log).toEqual([
      'start@100:10',
      'update@100:10',
      `update@350:${lerp(10, 110, quad(0.25))}`,
    ]);
  });

  it('captures the underlying value at its first write, not at creation', () => {
    const s = new Scheduler();
    const o = { x: 1 };
    const tween = s.animate(o, { x: [0, 100] }, 1000);
    o.x = 2; // changed between animate() and the first tick
    s.tick(0);
    s.tick(500);
    expect(o.x).toBe(50);
    tween.cancel();
    expect(o.x).toBe(2);
    s.tick(600);
    expect(o.x).toBe(2);
  });

  it('a tween cancelled before its first tick never writes and restores nothing', () => {
    const s = new Scheduler();
    const o = { x: 7 };
    const tween = s.animate(o, { x: [0, 100] }, 1000);
    tween.cancel();
    o.x = 8;
    tween.cancel();
    s.tick(0);
    s.tick(500);
    expect(o.x).toBe(8);
    expect(tween.playState).toBe('idle');
  });

  it('starting forwards at local 0 is active; starting backwards at the end is too', () => {
    const s = new Scheduler();
    const forwards = { x: 0 };
    const backwards = { x: 0 };
    let starts = 0;
    s.animate(forwards, { x: [0, 100] }, { duration: 1000, onStart: () => starts++ });
    const back = s.animate(backwards, { x: [0, 100] }, { duration: 1000, playbackRate: -1 });
    s.tick(0);
    expect(forwards.x).toBe(0);
    expect(backwards.x).toBe(100);
    expect(back.currentTime).toBe(1000);
    s.tick(250);
    expect(forwards.x).toBe(25);
    expect(backwards.x).toBe(75);
    expect(starts).toBe(1);
  });

  it('a tween created from onError in the middle of a pass is first sampled on the next tick', () => {
    const o = { x: -1 };
    const others = Array.from({ length: 5 }, () => ({ x: 0 }));
    let created: Tween | undefined;
    const s = new Scheduler({
      onError: () => {
        created = s.animate(o, { x: [0, 100] }, 1000);
      },
    });
    s.tick(0);
    s.play({
      timing: normalizeTiming({ duration: 1000 }),
      apply: () => {
        throw new Error('boom');
      },
      clear: () => {},
    });
    for (const other of others) s.animate(other, { x: [0, 100] }, 1000);
    s.tick(100); // the throwing effect is sampled first, its onError creates a tween
    expect(created?.pending).toBe(true);
    expect(o.x).toBe(-1);
    expect(others.map((other) => other.x)).toEqual([0, 0, 0, 0, 0]);
    s.tick(200);
    expect(created?.startTime).toBe(200);
    expect(o.x).toBe(0);
    s.tick(450);
    expect(o.x).toBe(25);
    expect(others.map((other) => other.x)).toEqual([35, 35, 35, 35, 35]);
  });

  it('finish() before the first tick completes once and leaves nothing behind', () => {
    const s = new Scheduler();
    const o = { x: 0 };
    let completes = 0;
    const tween = s.animate(
      o,
      { x: [0, 100] },
      { duration: 1000, fill: 'forwards', onComplete: () => completes++ },
    );
    expect(s.activeCount).toBe(1); // pending: sampled by the next tick
    tween.finish();
    expect(o.x).toBe(100);
    expect(completes).toBe(1);
    expect(s.size).toBe(0);
    s.tick(0);
    s.tick(16);
    expect(completes).toBe(1);
    expect(o.x).toBe(100);
    expect(tween.playState).toBe('finished');
  });

  it('a throwing effect on its first sample is reported and stopped', () => {
    const errors: unknown[] = [];
    const s = new Scheduler({ onError: (error) => errors.push(error) });
    let calls = 0;
    const tween = s.play({
      timing: normalizeTiming({ duration: 1000 }),
      apply: () => {
        calls++;
        throw new Error('boom');
      },
      clear: () => {},
    });
    s.tick(0);
    s.tick(100);
    expect(calls).toBe(1);
    expect(errors).toHaveLength(1);
    expect(tween.playState).toBe('idle');
  });
});

describe('animate: the timing cache', () => {
  it('identical timing members share one normalized timing; any different member does not', () => {
    const s = new Scheduler();
    const a = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'ease-in' });
    const b = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'ease-in' });
    expect(b.effect.timing).toBe(a.effect.timing);
    expect(a.effect.timing).toEqual(normalizeTiming({ duration: 100, easing: 'ease-in' }));
    const c = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'ease-out' });
    expect(c.effect.timing).not.toBe(a.effect.timing);
    expect(c.effect.timing.easingText).toBe('ease-out');
    const d = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'ease-out', delay: 5 });
    expect(d.effect.timing.delay).toBe(5);
    const e = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'ease-out', delay: -0 });
    expect(Object.is(e.effect.timing.delay, -0)).toBe(true);
    const f = s.animate({ x: 0 }, { x: [0, 1] }, 100);
    const g = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100 });
    expect(g.effect.timing).toBe(f.effect.timing);
    expect(f.effect.timing).toEqual(normalizeTiming({ duration: 100 }));
  });

  it('still validates after a hit, and a failed normalization leaves the cache as it was', () => {
    const s = new Scheduler();
    const a = s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100 });
    expect(() => s.animate({ x: 0 }, { x: [0, 1] }, { duration: Number.NaN })).toThrow(
      /normalizeTiming: duration/,
    );
    expect(() => s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100, easing: 'nope' })).toThrow(
      TypeError,
    );
    expect(s.animate({ x: 0 }, { x: [0, 1] }, { duration: 100 }).effect.timing).toBe(
      a.effect.timing,
    );
  });

  it('with defaults, the defaults are merged under every timing', () => {
    const s = new Scheduler({ defaults: { fill: 'forwards', duration: 50 } });
    expect(s.animate({ x: 0 }, { x: [0, 1] }, { delay: 1 }).effect.timing).toMatchObject({
      fill: 'forwards',
      duration: 50,
      delay: 1,
    });
    expect(s.animate({ x: 0 }, { x: [0, 1] }, 20).effect.timing.duration).toBe(20);
  });
});

describe('animate: defaults under a duration', () => {
  it('a number timing keeps every default but the duration', () => {
    const s = new Scheduler({ defaults: { fill: 'forwards', delay: 3, easing: 'ease-in' } });
    const t = s.animate({ x: 0 }, { x: [0, 1] }, 20).effect.timing;
    expect(t).toEqual(
      normalizeTiming({ fill: 'forwards', delay: 3, easing: 'ease-in', duration: 20 }),
    );
  });
});

describe('controls on a sleeping tween', () => {
  it('finish() in the delay takes the tween off the sleep heap (it was left there, and a later tick looped)', () => {
    const s = new Scheduler();
    const o = { x: -1 };
    const tween = s.animate(o, { x: [0, 100] }, { duration: 100, delay: 500, fill: 'forwards' });
    s.tick(0);
    s.tick(10);
    expect(s.activeCount).toBe(0); // asleep until 500
    expect(s.size).toBe(1);
    tween.finish();
    expect(o.x).toBe(100);
    expect(tween.playState).toBe('finished');
    expect(s.size).toBe(0);
    tween.currentTime = 550; // back into the active interval, running from there
    s.tick(20);
    expect(o.x).toBe(60);
    s.tick(100);
    expect(o.x).toBe(100);
    expect(s.size).toBe(0);
  });
});
