/**
 * The worked examples of docs/dom.md that use casteljau/dom, run on a manual clock against
 * stand-in elements (the camera rail and grenade examples are in test/tween/follow-path.test.ts).
 */
import { describe, expect, it } from 'vitest';
import { type AnimatableElement, animate } from '../../src/dom/animate';
import { manualClock } from '../../src/tween/clock';
import { Scheduler } from '../../src/tween/scheduler';
import { stagger } from '../../src/tween/stagger';

/** A stand-in element: its inline style is a Map, written through the CSSOM attributes. */
function element(): { el: AnimatableElement; css: Map<string, string> } {
  const css = new Map<string, string>();
  const methods = {
    setProperty: (k: string, v: string) => void css.set(k, v),
    removeProperty: (k: string) => (css.delete(k) ? '' : ''),
    getPropertyValue: (k: string) => css.get(k) ?? '',
  };
  const style = new Proxy(methods, {
    set(_t, k: string, v: string) {
      if (v === '') css.delete(k);
      else css.set(k, v);
      return true;
    },
  });
  return { el: { style } as unknown as AnimatableElement, css };
}

describe('docs/dom.md examples', () => {
  it('a UI panel slides in, and an interrupt sends it back from where it is', () => {
    const clock = manualClock();
    const scheduler = new Scheduler({ clock });
    const { el: panel, css } = element();

    // --- example ---
    const open = () =>
      animate(
        panel,
        { x: ['-100%', '0%'], opacity: [0, 1] },
        { duration: 300, easing: 'ease-out', fill: 'forwards', scheduler },
      );
    const close = () =>
      animate(
        panel,
        { x: '-100%', opacity: 0 },
        { duration: 200, easing: 'ease-in', fill: 'forwards', scheduler },
      );
    open();
    clock.set(0);
    clock.set(150); // half-way in, the user closes it again
    const halfway = css.get('transform');
    close();
    // --- end ---

    clock.set(150 + 1e-9); // close() starts from the current value: no jump
    const x = (text: string | undefined) =>
      Number.parseFloat((text ?? '').slice('translate('.length));
    expect(
      Math.abs(x(css.get('transform')) - x(halfway)),
      'jump in %, tolerance 1e-6',
    ).toBeLessThan(1e-6);
    expect(x(halfway)).toBeLessThan(-20);
    clock.set(400);
    expect(css.get('transform')).toBe('translate(-100%, 0px)');
    expect(css.get('opacity')).toBe('0');
  });

  it('1000 cards fade up, staggered by 5 ms', () => {
    const clock = manualClock();
    const scheduler = new Scheduler({ clock });
    const cards = Array.from({ length: 1000 }, () => element());

    // --- example ---
    const offset = stagger(5);
    cards.forEach(({ el }, i) => {
      animate(
        el,
        { y: [20, 0], opacity: [0, 1] },
        {
          duration: 400,
          delay: offset(i, cards.length),
          easing: 'ease-out',
          fill: 'backwards',
          scheduler,
        },
      );
    });
    // --- end ---

    clock.set(0);
    clock.set(1000);
    // Card i started at 5·i ms: card 100 is 500 ms in (done), card 150 is 250 ms in, card 300 waits.
    expect(cards[100]?.css.has('opacity')).toBe(false); // fill backwards only: done, style restored
    const mid = Number(cards[150]?.css.get('opacity'));
    expect(mid).toBeGreaterThan(0);
    expect(mid).toBeLessThan(1);
    expect(cards[300]?.css.get('opacity')).toBe('0');
    expect(cards[300]?.css.get('transform')).toBe('translate(0px, 20px)');
  });
});
