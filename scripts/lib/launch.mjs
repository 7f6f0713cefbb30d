/**
 * How the fixture generator and the browser tests start Chromium: the system binary, headless,
 * off the network. playwright-core never downloads a browser here; a missing binary is an error.
 */
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

/** The Chromium binary (override with CHROMIUM_PATH). */
export const chromiumPath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** Headless, no sandbox (containers), no GPU, no background network traffic. */
export const chromiumArgs = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

/** The command that installs Chromium on Debian and Ubuntu. */
export const installCommand = 'apt-get install -y chromium';

/** Launches the system Chromium; each launch gets a fresh temporary profile, removed on close. */
export async function launch() {
  if (!existsSync(chromiumPath)) {
    throw new Error(
      `no Chromium at ${chromiumPath}; run \`${installCommand}\` (or set CHROMIUM_PATH)`,
    );
  }
  return chromium.launch({ executablePath: chromiumPath, args: [...chromiumArgs] });
}

/** The blank document every probe animates in: one `#target` element. */
export const blankDocument =
  '<!doctype html><html><head><meta charset="utf-8"><title>casteljau</title></head>' +
  '<body><div id="target" style="width:100px;height:100px"></div></body></html>';
