/**
 * Shared harness for the browser suite: finds the system Chromium, launches it headless with
 * flags that keep it off the network, and wraps vitest's `describe` so a machine without
 * Chromium skips loudly (or fails, under `CI=true`).
 *
 * Nothing here ever downloads a browser: playwright-core is pointed at `/usr/bin/chromium`
 * (override with `CHROMIUM_PATH`) and fails if it is not there.
 */
import { existsSync } from 'node:fs';
import type { Browser, Page } from 'playwright-core';
import { describe, it } from 'vitest';
import {
  blankDocument,
  chromiumArgs,
  chromiumPath,
  installCommand,
  launch,
} from '../../scripts/lib/launch.mjs';

export { blankDocument, chromiumArgs, chromiumPath, installCommand };

/** True when the Chromium binary (`/usr/bin/chromium`, or `CHROMIUM_PATH`) exists on this machine. */
export const chromiumAvailable: boolean = existsSync(chromiumPath);

/**
 * Launches the system Chromium headless with {@link chromiumArgs}. Playwright gives every
 * launch its own fresh temporary profile, deleted on `browser.close()`.
 * Throws when the binary is missing (it never downloads one).
 */
export function launchChromium(): Promise<Browser> {
  return launch();
}

/** Opens a new page holding {@link blankDocument}, ready for `el.animate(...)`. */
export async function openBlankPage(browser: Browser): Promise<Page> {
  const page = await browser.newPage();
  await page.setContent(blankDocument);
  return page;
}

/**
 * `describe` for tests that need a real Chromium. With Chromium present it is vitest's
 * `describe`. Without it: under `CI=true` it registers one failing test whose message names
 * `apt-get install -y chromium`; elsewhere it prints a loud warning naming that command and
 * registers the suite as skipped (vitest fails a file with no tests at all, so "register
 * nothing" would turn a missing browser into a red run; a skipped suite runs no hook and no
 * test, and shows up as skipped in the report).
 */
export function describeBrowser(name: string, body: () => void): void {
  if (chromiumAvailable) {
    describe(name, body);
    return;
  }
  const message =
    `Chromium not found at ${chromiumPath}: the browser suite "${name}" needs it. ` +
    `Install it with \`${installCommand}\` (or set CHROMIUM_PATH).`;
  if (process.env.CI === 'true') {
    describe(name, () => {
      it('needs Chromium', () => {
        throw new Error(message);
      });
    });
    return;
  }
  const bar = '!'.repeat(78);
  console.warn(`\n${bar}\n!! SKIPPED: ${message}\n${bar}\n`);
  describe.skip(name, body);
}
