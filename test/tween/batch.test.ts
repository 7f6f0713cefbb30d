import { describe, expect, it } from 'vitest';
import { TweenBatch } from '../../src/tween/batch';
import { Scheduler } from '../../src/tween/scheduler';

describe('TweenBatch', () => {
  const quad = (x: number) => x * x;
  it('values follow lerp(from, to, easing(clamped progress)) with per-item start and delay', () => {
    const batch = new TweenBatch(4, { easing: quad });
    const a = batch.add(0, 100, 1000);
    const b = batch.add(10, 20, 100, 50);
    batch.update(0);
    expect(batch.value(a)).toBe(0);
    expect(batch.value(b)).toBe(10);
    batch.update(100);
    const ea = quad(100 * (1 / 1000));
    expect(batch.value(a)).toBe(0 * (1 - ea) + 100 * ea);
    expect(batch.value(b)).toBe(10 * 0.75 + 20 * 0.25); // quad(0.5) = 0.25 exactly
    batch.update(5000);
    expect(batch.value(a)).toBe(100);
    expect(batch.value(b)).toBe(20);
  });

  it('handles are generation-counted: a removed handle is stale even when its slot is reused', () => {
    const batch = new TweenBatch(2);
    const a = batch.add(0, 1, 10);
    const b = batch.add(5, 6, 10);
    expect(batch.remove(a)).toBe(true);
    expect(batch.remove(a)).toBe(false);
    const c = batch.add(7, 8, 10); // reuses a's slot id
    expect(c).not.toBe(a);
    expect(batch.has(a)).toBe(false);
    expect(batch.value(a)).toBeUndefined();
    expect(batch.value(b)).toBe(5); // swap-remove kept b reachable
    expect(batch.value(c)).toBe(7);
    expect(batch.count).toBe(2);
    expect(() => batch.add(0, 1, 1)).toThrow(RangeError);
  });

  it('autoRemove drops finished items; ids stay stable for the living', () => {
    const batch = new TweenBatch(3, { autoRemove: true });
    const a = batch.add(0, 1, 10);
    const b = batch.add(0, 1, 100);
    const idB = batch.ids[batch.indexOf(b)];
    batch.update(50);
    expect(batch.has(a)).toBe(false);
    expect(batch.count).toBe(1);
    expect(batch.ids[batch.indexOf(b)]).toBe(idB);
    expect(batch.values[batch.indexOf(b)]).toBe(0.5);
  });

  it('attaches to a scheduler and runs on its time', () => {
    const s = new Scheduler();
    const batch = new TweenBatch(1);
    const detach = s.attach(batch);
    s.tick(0);
    const h = batch.add(0, 100, 100);
    s.tick(25);
    expect(batch.value(h)).toBe(25);
    detach();
    s.tick(50);
    expect(batch.value(h)).toBe(25);
  });

  it('validates', () => {
    expect(() => new TweenBatch(0)).toThrow(RangeError);
    const batch = new TweenBatch(1);
    expect(() => batch.add(0, 1, -1)).toThrow(RangeError);
    expect(() => batch.add(Number.NaN, 1, 1)).toThrow(RangeError);
  });
});
