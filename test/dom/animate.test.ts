import { describe, expect, it } from 'vitest';
import { type AnimatableElement, animate, documentTimelineClock } from '../../src/dom/animate';
import { colorInterpolator, formatColor, parseColor } from '../../src/dom/color';

/** How Chromium prints a value casteljau wrote: every color as getComputedStyle shows it. */
const printed = (text: string | undefined): string =>
  (text ?? '').replace(/rgba?\([^)]*\)/g, (c) => formatColor(parseColor(c)));

import { manualClock } from '../../src/tween/clock';
import { Scheduler } from '../../src/tween/scheduler';

/** A log of every style read and write, in order, shared by the fake elements of a test. */
type Log = string[];

function fakeElement(
  log: Log,
  name: string,
  computed: Record<string, string> = {},
  inline: Record<string, string> = {},
) {
  const values = new Map(Object.entries(inline));
  const methods = {
    setProperty(prop: string, value: string) {
      log.push(`write ${name} ${prop}`);
      values.set(prop, value);
    },
    removeProperty(prop: string) {
      log.push(`write ${name} ${prop}`);
      values.delete(prop);
      return '';
    },
    getPropertyValue(prop: string) {
      return values.get(prop) ?? '';
    },
  };
  // Assigning a CSSOM attribute (style.transform = …, style['box-shadow'] = …) writes too; ''
  // removes the declaration, as in a browser.
  const style = new Proxy(methods, {
    set(_target, prop: string, value: string) {
      log.push(`write ${name} ${prop}`);
      if (value === '') values.delete(prop);
      else values.set(prop, value);
      return true;
    },
  });
  const view = {
    getComputedStyle() {
      log.push(`read ${name}`);
      return { getPropertyValue: (prop: string) => values.get(prop) ?? computed[prop] ?? '' };
    },
  };
  const element = { style, ownerDocument: { defaultView: view } } as unknown as AnimatableElement;
  return { element, values };
}

function setup() {
  const clock = manualClock(0);
  const scheduler = new Scheduler({ clock });
  return { clock, scheduler };
}

describe('animate (DOM) on a manual clock', () => {
  it('writes transform channels, opacity and colors as CSS values', () => {
    const { clock, scheduler } = setup();
    const log: Log = [];
    const { element, values } = fakeElement(log, 'a', {
      opacity: '1',
      'background-color': 'rgb(255, 0, 0)',
    });
    animate(
      element,
      {
        x: [0, 100],
        y: '50%',
        rotate: [0, 90],
        opacity: 0,
        backgroundColor: 'rgba(0, 0, 255, 0.5)',
      },
      { duration: 1000, scheduler },
    );
    clock.set(0); // resolves the start time and writes the first frame
    expect(values.get('transform')).toBe('translate(0px, 0px) rotate(0deg)');
    expect(values.get('opacity')).toBe('1');
    expect(values.get('background-color')).toBe('rgb(255, 0, 0)');
    clock.set(250);
    expect(values.get('transform')).toBe('translate(25px, 12.5%) rotate(22.5deg)');
    expect(values.get('opacity')).toBe('0.75');
    // Premultiplied: α = 0.75 + 0.25·128/255 = 0.87549; r = 255·0.75/α = 218.45;
    // b = 255·(128/255)·0.25/α = 36.55; α prints as 0.875 (a8 = 223).
    expect(printed(values.get('background-color'))).toBe('rgba(218, 0, 37, 0.875)');
    clock.set(2000);
    // fill "auto" = none: after the end every property gets its inline value back (none here).
    expect(values.has('transform')).toBe(false);
    expect(values.has('opacity')).toBe(false);
    expect(values.has('background-color')).toBe(false);
  });

  it('reads start values once, all reads before all writes, and one transform per element per frame', () => {
    const { clock, scheduler } = setup();
    const log: Log = [];
    const els = Array.from({ length: 20 }, (_, i) =>
      fakeElement(log, `e${i}`, { opacity: '0.5', width: '10px' }),
    );
    for (const { element } of els) {
      animate(element, { x: [0, 10], opacity: 1, width: '20px' }, { duration: 100, scheduler });
      animate(element, { scale: [1, 2], rotate: [0, 45] }, { duration: 100, scheduler });
    }
    for (const t of [0, 16, 32, 48]) {
      log.length = 0;
      clock.set(t);
      const firstWrite = log.findIndex((l) => l.startsWith('write'));
      const lastRead = log.map((l) => l.startsWith('read')).lastIndexOf(true);
      expect(lastRead, `frame ${t}: a read after a write`).toBeLessThan(firstWrite);
      const transforms = log.filter((l) => l.endsWith(' transform'));
      expect(transforms.length, `frame ${t}: transform writes`).toBe(20);
      expect(new Set(transforms).size).toBe(20);
      // Reads happen only on the first frame (start values are read once).
      expect(log.filter((l) => l.startsWith('read')).length).toBe(t === 0 ? 20 : 0);
    }
    expect(els[0]?.values.get('transform')).toBe(
      `translate(${10 * 0.48}px, 0px) rotate(${45 * 0.48}deg) scale(${1 * 0.52 + 2 * 0.48})`,
    );
    expect(els[0]?.values.get('width')).toBe('14.8px');
    expect(els[0]?.values.get('opacity')).toBe(String(0.5 * 0.52 + 0.48));
  });

  it('cancel() restores the inline values, commit keeps the end', () => {
    const { clock, scheduler } = setup();
    const log: Log = [];
    const { element, values } = fakeElement(
      log,
      'a',
      {},
      { transform: 'rotate(3deg)', opacity: '0.25' },
    );
    const tween = animate(
      element,
      { x: [0, 100], opacity: [0, 1] },
      { duration: 1000, scheduler, fill: 'forwards' },
    );
    clock.set(0);
    clock.set(500);
    expect(values.get('transform')).toBe('translate(50px, 0px)');
    tween.cancel();
    expect(values.get('transform')).toBe('rotate(3deg)');
    expect(values.get('opacity')).toBe('0.25');

    const other = fakeElement(log, 'b');
    animate(
      other.element,
      { x: [0, 100], opacity: [0, 1] },
      { duration: 1000, scheduler, commit: true, easing: (x: number) => x * x },
    );
    clock.set(600);
    clock.set(1599); // 999 ms in: not yet the exact end
    expect(other.values.get('transform')).toBe(`translate(${100 * 0.999 * 0.999}px, 0px)`);
    clock.set(1700); // past the end, fill none: commit writes the exact end and leaves it
    expect(other.values.get('transform')).toBe('translate(100px, 0px)');
    expect(other.values.get('opacity')).toBe('1');
  });

  it('a new animation of a property takes it over from its current value (interrupt)', () => {
    const { clock, scheduler } = setup();
    const { element, values } = fakeElement([], 'panel');
    const slideIn = animate(
      element,
      { x: [-300, 0], opacity: [0, 1] },
      { duration: 400, scheduler, fill: 'forwards' },
    );
    clock.set(0);
    clock.set(200);
    expect(values.get('transform')).toBe('translate(-150px, 0px)');
    const slideOut = animate(element, { x: -300 }, { duration: 200, scheduler, fill: 'forwards' });
    clock.set(216); // slide-out's first frame: starts where the slide-in is now
    const x0 = -300 + 300 * (216 / 400);
    expect(values.get('transform')).toBe(`translate(${x0}px, 0px)`);
    clock.set(316);
    expect(values.get('transform')).toBe(`translate(${x0 + (-300 - x0) * 0.5}px, 0px)`);
    // The slide-in keeps the properties it still owns.
    expect(values.get('opacity')).toBe(String(316 / 400));
    clock.set(1000);
    expect(values.get('transform')).toBe('translate(-300px, 0px)');
    expect(slideIn.playState).toBe('finished');
    expect(slideOut.playState).toBe('finished');
  });

  it('interpolates lengths across units, several keyframes and strings with numbers', () => {
    const { clock, scheduler } = setup();
    const { element, values } = fakeElement([], 'a');
    animate(
      element,
      {
        left: ['10px', '50%'],
        top: [0, 100, 0],
        boxShadow: ['0px 0px 10px rgba(0,0,0,0.5)', '10px 5px 20px rgb(255,0,0)'],
        '--accent': ['0', '1'],
      },
      { duration: 1000, scheduler },
    );
    animate(
      element,
      { color: ['red', 'blue'] },
      { duration: 1000, scheduler, colorSpace: 'oklab' },
    );
    clock.set(0);
    clock.set(250);
    expect(values.get('left')).toBe('calc(7.5px + 12.5%)');
    expect(values.get('top')).toBe('50px');
    expect(printed(values.get('box-shadow'))).toBe('2.5px 1.25px 12.5px rgba(102, 0, 0, 0.627)');
    expect(values.get('--accent')).toBe('0.25');
    expect(values.get('color')).toBe(colorInterpolator('red', 'blue', 'oklab')(0.25));
    expect(values.get('color')).not.toBe(colorInterpolator('red', 'blue')(0.25));
    clock.set(750);
    expect(values.get('top')).toBe('50px');
  });

  it('rejects bad input at the boundary', () => {
    const { scheduler } = setup();
    const { element } = fakeElement([], 'a');
    expect(() => animate(null as unknown as AnimatableElement, {}, { scheduler })).toThrow(
      /animate: element must be/,
    );
    expect(() => animate(element, { x: ['1 2'] }, { scheduler })).toThrow(SyntaxError);
    expect(() => animate(element, { scale: ['2px'] }, { scheduler })).toThrow(
      /keyframes.scale must be unitless/,
    );
    expect(() => animate(element, { opacity: [0, Number.NaN] }, { scheduler })).toThrow(
      /keyframes.opacity\[1\]/,
    );
    expect(() => animate(element, { x: 1 }, { scheduler, colorSpace: 'hsl' as 'srgb' })).toThrow(
      RangeError,
    );
  });

  it('documentTimelineClock touches no DOM global until started', () => {
    const clock = documentTimelineClock();
    expect(typeof clock.start).toBe('function');
    expect(() => clock.start(() => {})).toThrow(/requestAnimationFrame is not available/);
  });
});

describe('animate (DOM) outside a tick', () => {
  it('finish() writes the end state in a microtask, in one pass', async () => {
    const clock = manualClock(0);
    const scheduler = new Scheduler({ clock });
    const log: Log = [];
    const { element, values } = fakeElement(log, 'a');
    const tween = animate(
      element,
      { x: [0, 100], opacity: [0, 1] },
      { duration: 1000, scheduler, fill: 'forwards' },
    );
    clock.set(0);
    clock.set(100);
    log.length = 0;
    tween.finish();
    expect(values.get('transform')).toBe('translate(10px, 0px)'); // not yet: the write is batched
    await Promise.resolve();
    expect(values.get('transform')).toBe('translate(100px, 0px)');
    expect(values.get('opacity')).toBe('1');
    expect(log).toEqual(['write a opacity', 'write a transform']);
  });
});

describe('casteljau/dom in Node (SSR)', () => {
  it('imports and runs its pure parts with no DOM global', async () => {
    expect(typeof (globalThis as { document?: unknown }).document).toBe('undefined');
    expect(typeof (globalThis as { window?: unknown }).window).toBe('undefined');
    const dom = await import('../../src/dom/index');
    expect(dom.composeTransform({ x: 1 })).toBe('translate(1px, 0px)');
    expect(dom.formatColor(dom.parseColor('#0f08'))).toBe('rgba(0, 255, 0, 0.533)');
  });
});
