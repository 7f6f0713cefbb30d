import { describe, expect, it } from 'vitest';
import { Scheduler } from '../../src/tween/scheduler';
import { stagger } from '../../src/tween/stagger';
import { timeline } from '../../src/tween/timeline';

function play(tl: ReturnType<typeof timeline>) {
  const s = new Scheduler();
  const tween = s.play(tl);
  s.tick(0);
  tween.pause();
  return (time: number) => {
    tween.currentTime = time;
    s.tick(0);
  };
}

describe('timeline positions', () => {
  it('sequence by default, "<" start of previous, ">" end of previous, "+=" / "-=" from the end, absolute', () => {
    const o = {};
    const tl = timeline()
      .animate({ x: 0 }, { x: [0, 1] }, 100) // 0–100
      .animate({ x: 0 }, { x: [0, 1] }, 100) // 100–200
      .animate({ x: 0 }, { x: [0, 1] }, 50, '<') // 100–150
      .animate({ x: 0 }, { x: [0, 1] }, 50, '>') // 150–200
      .animate({ x: 0 }, { x: [0, 1] }, 10, '+=100') // 300–310
      .animate({ x: 0 }, { x: [0, 1] }, 10, '-=20') // 290–300
      .animate({ x: 0 }, { x: [0, 1] }, 10, 1000); // 1000–1010
    expect(o).toEqual({});
    expect(tl.children.map((c) => c.start)).toEqual([0, 100, 100, 150, 300, 290, 1000]);
    expect(tl.duration).toBe(1010);
    expect(tl.timing.duration).toBe(1010);
  });

  it('labels, label offsets and "<+=" forms', () => {
    const tl = timeline()
      .animate({ x: 0 }, { x: [0, 1] }, 200)
      .label('mid', 100);
    tl.animate({ x: 0 }, { x: [0, 1] }, 10, 'mid+=50').animate(
      { x: 0 },
      { x: [0, 1] },
      10,
      '<-=25',
    );
    expect(tl.labelTime('mid')).toBe(100);
    expect(tl.children.map((c) => c.start)).toEqual([0, 150, 125]);
    expect(() => tl.animate({ x: 0 }, { x: 1 }, 10, 'nope')).toThrow(/known label/);
    expect(() => tl.animate({ x: 0 }, { x: 1 }, 10, '+=x')).toThrow(TypeError);
  });

  it('stagger places one child per target; "<" and ">" then span the group', () => {
    const targets = [{ x: 0 }, { x: 0 }, { x: 0 }];
    const tl = timeline().stagger(targets, { x: [0, 100] }, 100, stagger(50, { from: 'end' }), 20);
    expect(tl.children.map((c) => c.start)).toEqual([120, 70, 20]);
    tl.animate({ y: 0 }, { y: 1 }, 10, '<').animate({ y: 0 }, { y: 1 }, 10, '>');
    expect(tl.children.slice(3).map((c) => c.start)).toEqual([20, 30]); // '>' is now the end of the '<' child
  });
});

describe('a timeline is a timed effect', () => {
  it('children run on the timeline time and hold their end (fill forwards by default)', () => {
    const a = { x: 0 };
    const b = { y: 0 };
    const seek = play(
      timeline({ fill: 'forwards' })
        .animate(a, { x: [0, 100] }, 100)
        .animate(b, { y: [0, 10] }, 100),
    );
    seek(50);
    expect([a.x, b.y]).toEqual([50, 0]);
    seek(150);
    expect([a.x, b.y]).toEqual([100, 5]);
    seek(200);
    expect([a.x, b.y]).toEqual([100, 10]);
  });

  it("at its end the timeline's own fill decides (auto = none: every child restores)", () => {
    const a = { x: 3 };
    const seek = play(
      timeline()
        .animate(a, { x: [0, 100] }, 100)
        .animate({ y: 0 }, { y: 1 }, 100),
    );
    seek(150);
    expect(a.x).toBe(100);
    seek(200);
    expect(a.x).toBe(3);
  });

  it('seeking back restores later children before earlier ones write', () => {
    const o = { x: -1 };
    const seek = play(
      timeline()
        .animate(o, { x: [0, 100] }, 100)
        .animate(o, { x: [100, 200] }, 100),
    );
    seek(150);
    expect(o.x).toBe(150);
    seek(50);
    expect(o.x).toBe(50);
  });

  it("its own iterations and direction apply to the group: child local time = the timeline's iteration time", () => {
    const o = { x: 0 };
    const tl = timeline({ iterations: 2, direction: 'alternate', fill: 'both' }).animate(
      o,
      { x: [0, 100] },
      100,
      50,
    );
    expect(tl.timing.duration).toBe(150);
    expect(tl.timing.activeDuration).toBe(300);
    const seek = play(tl);
    seek(100); // iteration 0, time 100 → child local 50
    expect(o.x).toBe(50);
    seek(150 + 30); // iteration 1 reversed: time 120 → child local 70
    expect(o.x).toBe(70);
  });

  it('nested timelines, and adding to a playing timeline updates its tween', () => {
    const o = { x: 0 };
    const inner = timeline().animate(o, { x: [0, 100] }, 100);
    const outer = timeline().animate({ y: 0 }, { y: 1 }, 100).add(inner);
    expect(outer.duration).toBe(200);
    const s = new Scheduler();
    const tween = s.play(outer);
    s.tick(0);
    s.tick(150);
    expect(o.x).toBe(50);
    inner.animate({ z: 0 }, { z: 1 }, 100);
    expect(outer.duration).toBe(300);
    expect(tween.effect.timing.endTime).toBe(300);
    s.tick(350);
    expect(tween.playState).toBe('finished');
  });

  it('rejects a duration and itself as a child', () => {
    expect(() => timeline({ duration: 5 } as never)).toThrow(TypeError);
    const tl = timeline();
    expect(() => tl.add(tl)).toThrow(TypeError);
  });
});
