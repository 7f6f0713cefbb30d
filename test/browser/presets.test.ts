/**
 * Chromium, given each preset's exported `linear()` text, computes values within `accuracy` of
 * the JavaScript easing at 1000 random inputs: read back as `getComputedTiming().progress` of a
 * paused animation (fill both) whose `currentTime` is set to x·D. D = 2³⁰ s and dyadic x = k/2²⁰
 * make x·D/1000 exact in Chromium's seconds, and shrink its 1 µs boundary snap to 1e−15 (see
 * docs/fixtures.md), so Chromium evaluates exactly the input we do.
 */
import fc from 'fast-check';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { presetCatalog } from '../../presets/catalog';
import { toLinear } from '../../presets/to-linear';
import { readLinear } from '../presets/close';
import { describeBrowser, launchChromium, openBlankPage } from './chromium';

/** 2³⁰ s in ms. */
const D = 1073741824000;
/** 1000 random dyadic inputs k/2²⁰ in [0, 1]. */
const inputs = fc
  .sample(fc.integer({ min: 0, max: 2 ** 20 }), { numRuns: 1000, seed: 42 })
  .map((k) => k / 2 ** 20);

describeBrowser('presets: exported linear() in Chromium', () => {
  let browser: Browser;
  let page: Page;
  beforeAll(async () => {
    browser = await launchChromium();
    page = await openBlankPage(browser);
  });
  afterAll(async () => {
    await browser?.close();
  });

  for (const accuracy of [0.001, 0.0001]) {
    it.each(presetCatalog.map((e) => [e.name, e] as const))(
      `%s: Chromium's linear() is within ${accuracy} of the easing at 1000 random inputs`,
      async (name, entry) => {
        const easing = toLinear(entry.easing, { accuracy });
        expect(easing, name).toBeTypeOf('string');
        if (easing === undefined) return;
        const read = await page.evaluate(
          ({ easing, xs, duration }) => {
            const el = document.getElementById('target');
            if (!el) throw new Error('no #target');
            const a = el.animate([{ opacity: 0 }, { opacity: 1 }], {
              easing,
              duration,
              fill: 'both',
            });
            a.pause();
            const out = xs.map((x) => {
              a.currentTime = x * duration;
              return a.effect?.getComputedTiming().progress ?? null;
            });
            const serialized = a.effect?.getTiming().easing ?? null;
            a.cancel();
            return { out, serialized };
          },
          { easing, xs: inputs, duration: D },
        );
        // Chromium accepted the text (an invalid easing throws in animate()).
        expect(read.serialized?.startsWith('linear(')).toBe(true);
        const ours = readLinear(easing).at;
        let worst = 0;
        let where = 0;
        inputs.forEach((x, i) => {
          const y = read.out[i];
          if (typeof y !== 'number') expect.fail(`${name}: no progress at x = ${x}`);
          // Chromium computes the same polyline as we read it…
          if (!(Math.abs(y - ours(x)) <= 1e-9)) {
            expect.fail(`${name}: Chromium ${y} vs our reading ${ours(x)} at x = ${x}`);
          }
          const e = Math.abs(y - entry.easing(x));
          if (e > worst) {
            worst = e;
            where = x;
          }
        });
        // …and it is within accuracy of the exact easing.
        if (!(worst <= accuracy))
          expect.fail(`${name}: Chromium off by ${worst} > ${accuracy} at x = ${where}`);
      },
    );
  }
});
