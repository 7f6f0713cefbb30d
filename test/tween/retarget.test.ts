import { describe, expect, it } from 'vitest';
import { cubicBezier } from '../../src/easing/cubic-bezier';
import { retarget } from '../../src/tween/retarget';
import { Scheduler } from '../../src/tween/scheduler';

describe('retarget', () => {
  const easeOut = cubicBezier(0, 0, 0.58, 1);
  const easeInOut = cubicBezier(0.42, 0, 0.58, 1);

  /** Value and velocity (finite difference over 1 ms) of o.x around the scheduler's time. */
  function probe(s: Scheduler, o: { x: number }, t: number) {
    s.tick(t);
    const v0 = o.x;
    s.tick(t + 1e-3);
    return { value: v0, velocity: (o.x - v0) / 1e-3 };
  }

  for (const [name, easing] of [
    ['linear', 'linear'],
    ['ease-in-out bezier', easeInOut],
    ['ease-out bezier', easeOut],
  ] as const) {
    it(`keeps position and velocity continuous (${name} → ease-out)`, () => {
      const s = new Scheduler();
      const o = { x: 0 };
      const tween = s.animate(o, { x: [0, 1000] }, { duration: 1000, easing, fill: 'forwards' });
      s.tick(0);
      const before = probe(s, o, 400);
      retarget(tween, { x: -200 }, { duration: 800, easing: easeOut });
      const after = probe(s, o, 400 + 2e-3);
      const tol = Math.abs(before.velocity) * 1e-2 + 1e-3;
      expect(
        Math.abs(after.value - before.value),
        `value ${after.value} vs ${before.value}`,
      ).toBeLessThan(Math.abs(before.velocity) * 5e-3 + 1e-9);
      expect(
        Math.abs(after.velocity - before.velocity),
        `velocity ${after.velocity} vs ${before.velocity} ± ${tol}`,
      ).toBeLessThan(tol);
      s.tick(400 + 2e-3 + 800);
      expect(o.x).toBe(-200);
      expect(tween.playState).toBe('finished');
    });
  }

  it('keeps the same tween, callbacks and the old fill-none restore value', () => {
    const s = new Scheduler();
    const o = { x: 5 };
    let completes = 0;
    const tween = s.animate(o, { x: [0, 100] }, { duration: 100, onComplete: () => completes++ });
    s.tick(0);
    s.tick(50);
    expect(retarget(tween, { x: 300 })).toBe(tween);
    s.tick(100);
    expect(o.x).toBeGreaterThan(50);
    s.tick(200);
    expect(completes).toBe(1);
    expect(o.x).toBe(5); // fill none: back to the value before the first tween wrote
  });

  it('a tween not yet in effect retargets from the current value with zero velocity', () => {
    const s = new Scheduler();
    const o = { x: 42 };
    const tween = s.animate(o, { x: [0, 100] }, { duration: 100, delay: 1000, fill: 'forwards' });
    s.tick(0);
    retarget(tween, { x: 142 }, 100);
    const start = probe(s, o, 0);
    expect(start.value).toBe(42);
    expect(Math.abs(start.velocity)).toBeLessThan(1e-3);
    // linear plus the correction c·p(1 − p)² with c = 0·D − 100·1 = −100
    s.tick(50);
    expect(o.x).toBeCloseTo(92 - 100 * 0.5 * 0.25, 12);
    s.tick(100);
    expect(o.x).toBe(142);
  });

  it('rejects a non-keyframe tween and bad values', () => {
    const s = new Scheduler();
    const other = s.play({ timing: s.normalize(10), apply() {}, clear() {} });
    expect(() => retarget(other, { x: 1 })).toThrow(TypeError);
    const tween = s.animate({ x: 0 }, { x: [0, 1] }, 10);
    expect(() => retarget(tween, { x: Number.NaN })).toThrow(/to.x must be a finite number/);
  });
});
