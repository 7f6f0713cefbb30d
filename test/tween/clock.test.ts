import { afterEach, describe, expect, it, vi } from 'vitest';
import { manualClock, rafClock } from '../../src/tween/clock';
import { Scheduler } from '../../src/tween/scheduler';

type Frame = (time: number) => void;

/** A fake requestAnimationFrame host on globalThis; `frame(t)` runs the queued callbacks. */
function installRaf() {
  let queue: Frame[] = [];
  let requests = 0;
  const g = globalThis as Record<string, unknown>;
  g.requestAnimationFrame = (cb: Frame) => {
    queue.push(cb);
    requests++;
    return requests;
  };
  g.cancelAnimationFrame = () => {
    queue = [];
  };
  return {
    frame(t: number) {
      const run = queue;
      queue = [];
      for (const cb of run) cb(t);
    },
    get pending() {
      return queue.length;
    },
  };
}

afterEach(() => {
  const g = globalThis as Record<string, unknown>;
  delete g.requestAnimationFrame;
  delete g.cancelAnimationFrame;
  delete g.document;
});

describe('manualClock', () => {
  it('calls subscribers synchronously with the time set, until they stop', () => {
    const clock = manualClock(10);
    const seen: number[] = [];
    const stop = clock.start((t) => seen.push(t));
    clock.advance(5);
    clock.set(100);
    stop();
    stop();
    clock.set(200);
    expect(seen).toEqual([15, 100]);
    expect(clock.time).toBe(200);
    expect(() => clock.set(Number.NaN)).toThrow(RangeError);
  });
});

describe('rafClock', () => {
  it('touches no global until started; then throws without requestAnimationFrame', () => {
    const clock = rafClock();
    expect(() => clock.start(() => {})).toThrow(/requestAnimationFrame is not available/);
  });

  it('one request per frame, the same timestamp for every subscriber, no frame when idle', () => {
    const host = installRaf();
    const clock = rafClock();
    const a: number[] = [];
    const b: number[] = [];
    const stopA = clock.start((t) => a.push(t));
    clock.start((t) => b.push(t));
    expect(host.pending).toBe(1);
    host.frame(16.5);
    host.frame(33.25);
    expect(a).toEqual([16.5, 33.25]);
    expect(b).toEqual([16.5, 33.25]);
    stopA();
    host.frame(50);
    expect(a).toHaveLength(2);
    expect(b).toHaveLength(3);
  });

  it("source 'document-timeline' reads document.timeline.currentTime in the frame", () => {
    const host = installRaf();
    (globalThis as Record<string, unknown>).document = { timeline: { currentTime: 1234.5 } };
    const seen: number[] = [];
    rafClock({ source: 'document-timeline' }).start((t) => seen.push(t));
    host.frame(99);
    expect(seen).toEqual([1234.5]);
    expect(() => rafClock({ source: 'wall' as never })).toThrow(TypeError);
  });

  it('drives a scheduler, which stops requesting frames when it has nothing to do', () => {
    const host = installRaf();
    const s = new Scheduler({ clock: rafClock() });
    const o = { x: 0 };
    s.animate(o, { x: [0, 100] }, { duration: 100, fill: 'forwards' });
    host.frame(1000);
    host.frame(1050);
    expect(o.x).toBe(50);
    host.frame(1100);
    expect(o.x).toBe(100);
    expect(host.pending).toBe(0);
  });
});

describe('importing touches no DOM global', () => {
  it('loads every tween module with window, document and requestAnimationFrame trapped', async () => {
    const g = globalThis as Record<string, unknown>;
    const touched: string[] = [];
    for (const name of [
      'window',
      'document',
      'requestAnimationFrame',
      'cancelAnimationFrame',
      'navigator',
    ]) {
      if (name in g) continue;
      Object.defineProperty(g, name, {
        configurable: true,
        get() {
          touched.push(name);
          return undefined;
        },
      });
    }
    vi.resetModules();
    const mod = await import('../../src/tween/index');
    const s = new mod.Scheduler({ clock: mod.manualClock() });
    s.animate({ x: 0 }, { x: [0, 1] }, 10);
    s.advance(5);
    for (const name of [
      'window',
      'document',
      'requestAnimationFrame',
      'cancelAnimationFrame',
      'navigator',
    ]) {
      const d = Object.getOwnPropertyDescriptor(g, name);
      if (d?.get) delete g[name];
    }
    expect(touched).toEqual([]);
  });
});

describe('documentScheduler / animate', () => {
  it('throws outside a browser; gives one scheduler per document', async () => {
    const { animate, documentScheduler } = await import('../../src/tween/document');
    expect(() => animate({ x: 0 }, { x: 1 }, 10)).toThrow(
      /documentScheduler: doc must be a document/,
    );
    installRaf();
    const doc = { timeline: { currentTime: 0 } };
    expect(documentScheduler(doc)).toBe(documentScheduler(doc));
    expect(documentScheduler(doc)).not.toBe(documentScheduler({}));
  });
});
