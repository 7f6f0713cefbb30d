import type { Browser } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { describeBrowser, launchChromium, openBlankPage } from './chromium';

describeBrowser('Chromium smoke test', () => {
  let browser: Browser;
  beforeAll(async () => {
    browser = await launchChromium();
  });
  afterAll(async () => {
    await browser?.close();
  });

  it('reports a version', () => {
    expect(browser.version()).toMatch(/^\d+\.\d+\.\d+\.\d+$/);
  });

  it('runs el.animate and reads back a progress', async () => {
    const page = await openBlankPage(browser);
    const read = await page.evaluate(() => {
      const el = document.getElementById('target');
      if (!el) throw new Error('no #target');
      const a = el.animate([{ opacity: 0 }, { opacity: 1 }], {
        duration: 1000,
        easing: 'steps(4)',
        fill: 'both',
      });
      a.pause();
      a.currentTime = 600;
      const t = a.effect?.getComputedTiming();
      return { progress: t?.progress ?? null, opacity: getComputedStyle(el).opacity };
    });
    // steps(4, end) at 0.6 gives floor(2.4) / 4 = 0.5, and opacity follows it.
    expect(read.progress).toBe(0.5);
    expect(read.opacity).toBe('0.5');
    await page.close();
  });
});
