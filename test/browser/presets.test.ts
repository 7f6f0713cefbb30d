/**
 * Chromium, given each preset's exported `linear()` text, computes values within `accuracy` of
 * the JavaScript easing at 1000 random inputs: read back as `getComputedTiming().progress` of a
 * paused animation (duration 1000 ms, fill both) whose `currentTime` is set to x·1000.
 */
import fc from 'fast-check';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { presetCatalog } from '../../presets/catalog';
import { toLinear } from '../../presets/to-linear';
import { readLinear } from '../presets/close';
import { describeBrowser, launchChromium, openBlankPage } from './chromium';

/** 1000 inputs in [0, 1] on the microsecond grid (x = k/10⁶), so currentTime = x·1000 ms is exact. */
const inputs = fc
  .sample(fc.integer({ min: 0, max: 1_000_000 }), { numRuns: 1000, seed: 42 })
  .map((k) => k / 1_000_000);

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
          ({ easing, xs }) => {
            const el = document.getElementById('target');
            if (!el) throw new Error('no #target');
            const a = el.animate([{ opacity: 0 }, { opacity: 1 }], {
              easing,
              duration: 1000,
              fill: 'both',
            });
            a.pause();
            const out = xs.map((x) => {
              a.currentTime = x * 1000;
              return a.effect?.getComputedTiming().progress ?? null;
            });
            const serialized = a.effect?.getTiming().easing ?? null;
            a.cancel();
            return { out, serialized };
          },
          { easing, xs: inputs },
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
