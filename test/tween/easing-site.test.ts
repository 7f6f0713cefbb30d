import { describe, expect, it } from 'vitest';
import {
  cubicBezier,
  ease,
  easeIn,
  easeInOut,
  easeOut,
  easingDerivative,
  linear,
  parseEasing,
  piecewiseLinear,
  stepEnd,
  stepStart,
  steps,
} from '../../src/easing/index';
import type { EasingFunction } from '../../src/easing/types';
import { EASING_SITES, easingSite } from '../../src/tween/easing-site';
import { Scheduler } from '../../src/tween/scheduler';

const source = (f: EasingFunction) => Function.prototype.toString.call(f);

// What `easingSite` relies on: the easings it puts on one call site are closures of one function
// literal (the same source text), so V8 can inline them all there; the families differ.
const FAMILIES: Record<string, EasingFunction[]> = {
  'cubic-bezier': [
    cubicBezier(0.3, 0.1, 0.3, 1),
    cubicBezier(0.4, 0, 0.2, 1),
    cubicBezier(0, 1.5, 1, -0.5),
    ease,
    easeIn,
    easeOut,
    easeInOut,
    parseEasing('cubic-bezier(0.1, 0.7, 1, 0.1)'),
    parseEasing('ease-out'),
  ],
  steps: [steps(4), steps(3, 'jump-both'), stepStart, stepEnd, parseEasing('steps(2, start)')],
  'linear-function': [
    piecewiseLinear([0, 0.3, 1]),
    parseEasing('linear(0, 0.25 75%, 1)'),
    parseEasing('linear(0, 1)'),
  ],
  identity: [cubicBezier(0.2, 0.2, 0.7, 0.7), cubicBezier(0, 0, 1, 1)],
  linear: [linear, parseEasing('linear')],
  chromium: [
    cubicBezier(0.3, 0.1, 0.3, 1, { compat: 'chromium' }),
    parseEasing('ease-in', { compat: 'chromium' }),
  ],
};

describe('easingSite', () => {
  it("puts each family of casteljau's easings on one site, and each family is one literal", () => {
    const sites = new Map<string, number>();
    for (const [name, members] of Object.entries(FAMILIES)) {
      const first = members[0] as EasingFunction;
      for (const f of members) {
        expect(source(f), name).toBe(source(first));
        expect(easingSite(f), name).toBe(easingSite(first));
      }
      sites.set(name, easingSite(first));
    }
    // Six families, six sites: the first five distinct, the sixth on the shared last site.
    const values = [...sites.values()];
    expect(new Set(values.slice(0, EASING_SITES - 1)).size).toBe(EASING_SITES - 1);
    expect(values[EASING_SITES - 1]).toBe(EASING_SITES - 1);
    const sources = new Set(Object.values(FAMILIES).map((m) => source(m[0] as EasingFunction)));
    expect(sources.size).toBe(Object.keys(FAMILIES).length);
    // Any other function is its own family; once the sites are taken it shares the last.
    const user = (x: number) => x * x;
    expect(easingSite(user)).toBe(EASING_SITES - 1);
    expect(easingSite(user)).toBe(easingSite(user));
  });

  it('keeps a cubic-bezier on its family site after its velocity derivative is attached', () => {
    // easingDerivative (which retarget uses) attaches the exact slope to a default-mode
    // cubic-bezier with withDerivative; that must not make it look like Chromium mode's solver.
    const f = cubicBezier(0.2, 0.6, 0.35, 1);
    const expected = easingSite(cubicBezier(0.3, 0.1, 0.3, 1));
    easingDerivative(f);
    expect(easingSite(f)).toBe(expected);
    const g = cubicBezier(0.2, 0.6, 0.35, 1, { compat: 'chromium' });
    easingDerivative(g);
    expect(easingSite(g)).toBe(easingSite(cubicBezier(0.3, 0.1, 0.3, 1, { compat: 'chromium' })));
    expect(easingSite(g)).not.toBe(expected);
  });

  it('samples every tween with its own easing whatever site it is called from', () => {
    const easings: EasingFunction[] = [
      ...Object.values(FAMILIES).flat(),
      (x) => x * x,
      (x) => Math.sqrt(x),
      (x) => 1 - (1 - x) ** 3,
    ];
    const s = new Scheduler();
    s.tick(0);
    const objects = easings.map(() => ({ v: 0 }));
    const directions = ['normal', 'reverse', 'alternate'] as const;
    objects.forEach((o, i) => {
      s.animate(
        o,
        { v: [10, 110] },
        {
          duration: 1000,
          iterations: 3,
          direction: directions[i % 3],
          easing: easings[i] as EasingFunction,
        },
      );
    });
    s.tick(0); // the tweens start here
    for (const time of [1, 137.5, 500, 999, 1250, 2600]) {
      s.tick(time);
      objects.forEach((o, i) => {
        const iteration = Math.floor(time / 1000);
        const simple = time / 1000 - iteration;
        const d = directions[i % 3];
        const reversed = d === 'reverse' || (d === 'alternate' && iteration % 2 === 1);
        const e = (easings[i] as EasingFunction)(reversed ? 1 - simple : simple);
        expect(o.v, `easing ${i} at ${time}`).toBeCloseTo(10 * (1 - e) + 110 * e, 12);
      });
    }
  });
});
