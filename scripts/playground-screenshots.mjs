/**
 * `npm run playground:screenshots`: builds the playground (Vite JS API), serves it on
 * 127.0.0.1, opens it in the system Chromium and writes screenshots:
 *   docs/playground.png          the whole page, with a preset loaded and the preview mid-way
 *   docs/playground-editor.png   the curve editor and the preview (an overshooting curve)
 *   docs/playground-paths.png    the paths panel
 * Exits with status 1 if the page logs a console error or warning.
 */
import { fileURLToPath } from 'node:url';
import { buildAndServe } from '../playground/serve.mjs';
import { launch } from './lib/launch.mjs';

const docs = (name) => fileURLToPath(new URL(`../docs/${name}`, import.meta.url));
const id = (name) => `[data-testid="${name}"]`;

const served = await buildAndServe();
const browser = await launch();
const problems = [];
try {
  const page = await browser.newPage({
    viewport: { width: 1400, height: 900 },
    deviceScaleFactor: 1,
  });
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(served.url);
  await page.waitForSelector(id('css-text'));

  const scrub = (sel, value) =>
    page.evaluate(
      ({ sel, value }) => {
        const el = document.querySelector(sel);
        el.value = String(value);
        el.dispatchEvent(new Event('input', { bubbles: true }));
      },
      { sel, value },
    );

  // The editor with an overshooting curve, the preview held at 45 %.
  await page.locator(id('easing-input')).fill('cubic-bezier(0.68, -0.55, 0.27, 1.55)');
  await scrub(id('preview-scrub'), 0.45);
  await scrub(id('timing-scrub'), 1150);
  await scrub(id('path-scrub'), 0.62);
  const top = await page.locator(id('curve-editor')).boundingBox();
  const right = await page.locator(id('timing')).boundingBox();
  if (top && right) {
    await page.screenshot({
      path: docs('playground-editor.png'),
      clip: { x: 0, y: 0, width: right.x + right.width + 20, height: top.y + top.height + 16 },
    });
  }
  await page.locator(id('paths')).screenshot({ path: docs('playground-paths.png') });

  // The whole page with a preset loaded (its linear() export and cubic-bezier fit shown).
  await page.locator(id('preset-backOut')).click();
  await page.waitForFunction(
    (sel) => /^cubic-bezier\(/.test(document.querySelector(sel)?.textContent ?? ''),
    id('preset-fit'),
    { timeout: 30_000 },
  );
  await scrub(id('preview-scrub'), 0.45);
  await page.screenshot({ path: docs('playground.png'), fullPage: true });
} finally {
  await browser.close();
  await served.close();
}
if (problems.length > 0) {
  console.error(`playground logged:\n${problems.join('\n')}`);
  process.exit(1);
}
console.log('wrote docs/playground.png, docs/playground-editor.png, docs/playground-paths.png');
