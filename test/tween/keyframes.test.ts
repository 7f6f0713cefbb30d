import { describe, expect, it } from 'vitest';
import { Scheduler } from '../../src/tween/scheduler';

/** Samples `keyframes` on a fresh `{ x }`-like target at iteration progress values via seeking. */
function sampler(target: Record<string, unknown>, keyframes: Parameters<Scheduler['animate']>[1]) {
  const s = new Scheduler();
  const tween = s.animate(target, keyframes, { duration: 1000, fill: 'both' });
  s.tick(0);
  tween.pause();
  return (progress: number) => {
    tween.currentTime = progress * 1000;
    s.tick(0);
    return target;
  };
}

describe('keyframe forms', () => {
  it('property-indexed values are spaced evenly and hit every keyframe exactly', () => {
    const at = sampler({ x: 0, y: 0 }, { x: [0, 100, 50], y: [10, 20] });
    expect(at(0)).toEqual({ x: 0, y: 10 });
    expect(at(0.25)).toEqual({ x: 50, y: 12.5 });
    expect(at(0.5)).toEqual({ x: 100, y: 15 });
    expect(at(0.75)).toEqual({ x: 75, y: 17.5 });
    expect(at(1)).toEqual({ x: 50, y: 20 });
  });

  it('a keyframe list with offsets and per-keyframe easing (the easing runs from its keyframe to the next)', () => {
    const square = (t: number) => t * t;
    const at = sampler({ x: 0 }, [{ x: 0, easing: square }, { x: 100, offset: 0.8 }, { x: 50 }]);
    expect(at(0.4).x).toBe(100 * 0.25); // t = 0.5 within [0, 0.8], eased 0.25
    expect(at(0.8).x).toBe(100);
    expect(at(0.9).x).toBeCloseTo(75, 12);
  });

  it('missing offsets between known ones are spaced evenly (web-animations-1 §5.3.3)', () => {
    const at = sampler({ x: 0 }, [{ x: 0 }, { x: 10 }, { x: 20, offset: 0.9 }, { x: 30 }]);
    expect(at(0.45).x).toBe(10);
    expect(at(0.9).x).toBe(20);
    expect(at(0.95).x).toBeCloseTo(25, 12);
  });

  it('a single value (or a missing end) uses the underlying value, read at the first write', () => {
    const target = { x: 40, y: 0 };
    const at = sampler(target, { x: 140 });
    expect(at(0.5).x).toBe(90);
    const at2 = sampler({ y: 8 }, [{ y: 0, offset: 0.5 }]);
    expect(at2(0).y).toBe(8);
    expect(at2(0.5).y).toBe(0);
    expect(at2(1).y).toBe(8);
  });

  it('{ from, to } shorthand', () => {
    const at = sampler({ x: 5 }, { from: { x: 10 }, to: { x: 20 } });
    expect(at(0.5).x).toBe(15);
    const at2 = sampler({ x: 5 }, { to: { x: 25 } });
    expect(at2(0.5).x).toBe(15);
  });

  it('arrays of numbers are written element-wise into the existing array', () => {
    const position = [0, 0, 0];
    const target = { position };
    const at = sampler(target, {
      position: [
        [0, 10, 20],
        [100, 110, 120],
      ],
    });
    at(0.5);
    expect(target.position).toBe(position);
    expect(position).toEqual([50, 60, 70]);
  });

  it('a flat array of numbers for an array-valued property is one "to" value', () => {
    const target = { position: [0, 0, 0] };
    const at = sampler(target, { position: [10, 20, 30] });
    at(0.5);
    expect(target.position).toEqual([5, 10, 15]);
  });

  it('an array target animates its indices, and an overshooting easing extrapolates', () => {
    const s = new Scheduler();
    const values = [0, 0];
    const back = (t: number) => t * t * (2.70158 * t - 1.70158);
    const tween = s.animate(
      values,
      { 0: [0, 100] },
      { duration: 1000, easing: back, fill: 'both' },
    );
    s.tick(0);
    tween.pause();
    tween.currentTime = 200;
    s.tick(0);
    expect(values[0]).toBeCloseTo(100 * back(0.2), 12);
    expect(values[0]).toBeLessThan(0);
  });

  it('fill none restores the underlying value after the end (as CSS does)', () => {
    const s = new Scheduler();
    const o = { x: 7 };
    s.animate(o, { x: [0, 100] }, 100);
    s.tick(0);
    s.tick(50);
    expect(o.x).toBe(50);
    s.tick(100);
    expect(o.x).toBe(7);
  });

  it('rejects bad keyframes with the value in the message', () => {
    const s = new Scheduler();
    expect(() => s.animate({ x: 0 }, { x: [0, Number.NaN] }, 10)).toThrow(
      /animate: keyframes.x must be a finite number, got NaN/,
    );
    expect(() =>
      s.animate(
        { x: 0 },
        [
          { x: 0, offset: 0.6 },
          { x: 1, offset: 0.4 },
        ],
        10,
      ),
    ).toThrow(TypeError);
    expect(() => s.animate({ x: 0 }, [{ x: 0, offset: 2 }], 10)).toThrow(
      /offset must be a number in \[0, 1\]/,
    );
    expect(() => s.animate({ y: 'a' }, { y: 3 }, 10)).toThrow(/target.y must be a number/);
    expect(() => s.animate({ p: [0, 0] }, { p: [[0, 0], [1]] }, 10)).toThrow(TypeError);
    expect(() => s.animate(null as unknown as object, { x: 1 }, 10)).toThrow(
      /target must be an object/,
    );
  });
});
