// Records how Chromium parses and serializes Web Animations easing strings, for
// test/easing/parse.test.ts. Run: node test/easing/chromium-parse-probe.mjs <inputs.json>
// (a JSON array of strings); writes test/easing/chromium-parse-probe.json.
// Each string is given to element.animate([...], { easing }) in a fresh 1280x720 page; the result
// is effect.getTiming().easing, null when Chromium throws, or "crash" when the renderer dies.
import fs from 'node:fs';
import { chromium } from 'playwright-core';

const inputs = JSON.parse(fs.readFileSync(process.argv[2], 'utf8'));
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox'],
});
const probe = (texts) =>
  texts.map((text) => {
    try {
      const a = document.body.animate([{ opacity: 0 }, { opacity: 1 }], {
        duration: 1000,
        easing: text,
      });
      const serialized = a.effect.getTiming().easing;
      a.cancel();
      return { text, serialized };
    } catch {
      return { text, serialized: null };
    }
  });
const entries = [];
let page = await browser.newPage();
for (let i = 0; i < inputs.length; i += 25) {
  const chunk = inputs.slice(i, i + 25);
  try {
    entries.push(...(await page.evaluate(probe, chunk)));
  } catch {
    for (const text of chunk) {
      try {
        page = await browser.newPage();
        entries.push(...(await page.evaluate(probe, [text])));
      } catch {
        entries.push({ text, serialized: 'crash' });
      }
    }
  }
}
const out = {
  chromium: browser.version(),
  generator: 'test/easing/chromium-parse-probe.mjs',
  entries,
};
fs.writeFileSync(
  new URL('./chromium-parse-probe.json', import.meta.url),
  `${JSON.stringify(out, null, 1)}\n`,
);
await browser.close();
console.log(`${entries.length} entries, Chromium ${out.chromium}`);
