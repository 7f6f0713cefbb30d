/**
 * DOM animation per frame in real Chromium: 1000 panels, each animating x, y, opacity and a
 * background color (linear, 60 s, so every frame is mid-flight), with casteljau, GSAP 3, anime.js 4 and Motion 14, each alone
 * in its own fresh page, in turn, for several rounds.
 *
 * Every contender is driven the same way: from one requestAnimationFrame callback per frame,
 * with the virtual time set to the frame's timestamp (Date.now and performance.now are stubbed
 * before the libraries load, so their own clocks follow it), calling the library's manual
 * step (casteljau: `manualClock.set`; GSAP: `gsap.updateRoot`; anime: `engine.update` with its
 * main loop off; Motion: `processFrame` with `useManualTiming`). Measured inside the page with
 * the real `performance.now`: script time of that step per frame (median and p95 over the
 * measured frames; it includes any style or layout work the step forces). Then, in a second
 * pass per contender with every style write and every layout/style read wrapped, the number of
 * reads that follow a write within the same frame (each one a forced synchronous style or
 * layout), and from the DevTools protocol the style recalcs and layouts per frame.
 * Correctness: after the frames, panel 0's computed transform and opacity must equal the
 * linear value for the elapsed time (within 1 % of the range) for a contender's figures to count.
 *
 *   npx tsx bench/dom.bench.ts
 */
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import { chromium } from 'playwright-core';

const root = fileURLToPath(new URL('..', import.meta.url));
const chromiumPath = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
if (!existsSync(chromiumPath)) {
  console.error(`dom.bench: no Chromium at ${chromiumPath}; run \`apt-get install -y chromium\``);
  process.exit(1);
}

const PANELS = 1000;
const WARMUP = 30;
const FRAMES = 150;
const ROUNDS = 3;
const DURATION = 60_000;

/**
 * Each contender is an entry module that defines `window.contender = { setup(panels), tick(t) }`.
 * `setup` starts the animations; `tick(t)` advances the library to time t (ms).
 */
const contenders: Record<string, string> = {
  casteljau: `
    import { animate } from './src/dom/index';
    import { Scheduler, manualClock } from './src/tween/index';
    const clock = manualClock(0);
    const scheduler = new Scheduler({ clock });
    window.contender = {
      setup(panels, t) {
        clock.set(t);
        for (const el of panels) {
          animate(el, { x: [0, 300], y: [0, 200], opacity: [0.2, 1], backgroundColor: ['rgb(255, 0, 0)', 'rgb(0, 0, 255)'] },
            { duration: ${DURATION}, scheduler });
        }
      },
      tick(t) { clock.set(t); },
    };`,
  gsap: `
    import { gsap } from 'gsap';
    gsap.ticker.remove(gsap.updateRoot);
    gsap.ticker.lagSmoothing(0);
    window.contender = {
      setup(panels, t) {
        gsap.updateRoot(t / 1000);
        gsap.fromTo(panels, { x: 0, y: 0, opacity: 0.2, backgroundColor: 'rgb(255, 0, 0)' },
          { x: 300, y: 200, opacity: 1, backgroundColor: 'rgb(0, 0, 255)', duration: ${DURATION / 1000}, ease: 'none' });
      },
      tick(t) { gsap.updateRoot(t / 1000); },
    };`,
  anime: `
    import { animate, engine } from 'animejs';
    engine.useDefaultMainLoop = false;
    window.contender = {
      setup(panels) {
        animate(panels, { x: [0, 300], y: [0, 200], opacity: [0.2, 1], backgroundColor: ['rgb(255, 0, 0)', 'rgb(0, 0, 255)'],
          duration: ${DURATION}, ease: 'linear' });
      },
      tick() { engine.update(); },
    };`,
  motion: `
    import { animate } from 'motion';
    import { processFrame } from 'motion-dom';
    import { MotionGlobalConfig } from 'motion-utils';
    MotionGlobalConfig.useManualTiming = true;
    window.contender = {
      setup(panels, t) {
        processFrame(t);
        animate(panels, { x: [0, 300], y: [0, 200], opacity: [0.2, 1], backgroundColor: ['rgb(255, 0, 0)', 'rgb(0, 0, 255)'] },
          { duration: ${DURATION / 1000}, ease: 'linear' });
      },
      tick(t) { processFrame(t); },
    };`,
};

async function bundle(source: string): Promise<string> {
  const out = await build({
    stdin: { contents: source, resolveDir: root, loader: 'ts' },
    bundle: true,
    format: 'iife',
    write: false,
    minify: true,
    target: 'es2022',
    logLevel: 'error',
  });
  return out.outputFiles[0]?.text ?? '';
}

/** Runs before any library: the virtual clock, and (when counting) the read/write wrappers. */
const prelude = (count: boolean): string => `
  window.__realNow = performance.now.bind(performance);
  window.__fake = 0;
  Date.now = () => window.__fake;
  performance.now = () => window.__fake;
  window.__writes = 0; window.__forced = 0; window.__reads = 0;
  window.__run = (frames, start) => new Promise((resolve) => {
    const times = [];
    let k = 0;
    window.__forced = 0;
    window.__reads = 0;
    const frame = (ts) => {
      window.__fake = ts;
      if (window.__mo) window.__mo.takeRecords();
      window.__writes = 0;
      const t0 = window.__realNow();
      if (start && k === 0) {
        window.__t0 = ts;
        window.contender.setup([...document.querySelectorAll('.p')], ts);
      }
      window.contender.tick(ts);
      times.push(window.__realNow() - t0);
      k++;
      if (k < frames) requestAnimationFrame(frame);
      else resolve({ times, forced: window.__forced, reads: window.__reads, first: window.__t0, last: ts });
    };
    requestAnimationFrame(frame);
  });
  if (${count}) {
    // Inline-style writes are seen through a MutationObserver (Chromium's CSS properties are
    // data properties, so setters cannot be wrapped); its records are taken synchronously at
    // each read, so a read that follows a write in the same frame is counted as forced.
    window.__mo = new MutationObserver(() => {});
    window.__mo.observe(document.body, { attributes: true, attributeFilter: ['style'], subtree: true });
    const read = () => {
      window.__reads++;
      window.__writes += window.__mo.takeRecords().length;
      if (window.__writes > 0) window.__forced++;
    };
    const gcs = window.getComputedStyle;
    window.getComputedStyle = function (...a) { read(); return gcs.apply(this, a); };
    const rect = Element.prototype.getBoundingClientRect;
    Element.prototype.getBoundingClientRect = function () { read(); return rect.call(this); };
    for (const name of ['offsetWidth', 'offsetHeight', 'offsetLeft', 'offsetTop', 'clientWidth', 'clientHeight']) {
      const d = Object.getOwnPropertyDescriptor(HTMLElement.prototype, name) || Object.getOwnPropertyDescriptor(Element.prototype, name);
      if (d && d.get) Object.defineProperty(HTMLElement.prototype, name, { ...d, get() { read(); return d.get.call(this); } });
    }
  }`;

const page0 =
  '<!doctype html><html><head><style>.p{position:absolute;width:20px;height:20px;opacity:0.2;background:rgb(255,0,0)}</style></head><body></body></html>';

interface Frames {
  times: number[];
  forced: number;
  reads: number;
  first: number;
  last: number;
}

interface Run {
  median: number;
  p95: number;
  forced: number;
  reads: number;
  recalcs: number;
  layouts: number;
  ok: boolean;
  detail: string;
  version: string;
}

async function runOne(name: string, code: string, count: boolean): Promise<Run> {
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--no-first-run',
      '--disable-background-networking',
    ],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    await page.setContent(page0);
    await page.addScriptTag({ content: prelude(count) });
    await page.addScriptTag({ content: code });
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Performance.enable');
    const metrics = async (): Promise<Record<string, number>> => {
      const { metrics: list } = (await cdp.send('Performance.getMetrics')) as {
        metrics: { name: string; value: number }[];
      };
      return Object.fromEntries(list.map((m) => [m.name, m.value]));
    };
    await page.evaluate(
      ({ n }) => {
        for (let i = 0; i < n; i++) {
          const el = document.createElement('div');
          el.className = 'p';
          el.style.left = `${(i % 40) * 20}px`;
          el.style.top = `${Math.floor(i / 40) * 20}px`;
          document.body.append(el);
        }
      },
      { n: PANELS },
    );
    // Warm-up frames start the animations; the measured ones follow. (The driver lives in the
    // prelude as plain JS: tsx would otherwise inject its __name helper into the page.)
    const run = (frames: number, start: boolean) =>
      page.evaluate(
        ([f, s]) =>
          (window as unknown as { __run(f: number, s: boolean): Promise<Frames> }).__run(f, s),
        [frames, start] as [number, boolean],
      );
    await run(WARMUP, true);
    const before = await metrics();
    const result = await run(FRAMES, false);
    const after = await metrics();
    const check = await page.evaluate(() => {
      const el = document.querySelector('.p') as HTMLElement;
      const cs = getComputedStyle(el);
      return { transform: cs.transform, opacity: cs.opacity, color: cs.backgroundColor };
    });
    if (count) {
      // The counter itself must work: one write then one layout read is one forced read.
      const probe = await page.evaluate(() => {
        const w = window as unknown as {
          __writes: number;
          __forced: number;
          __mo: MutationObserver;
        };
        const el = document.querySelector('.p') as HTMLElement;
        w.__mo.takeRecords();
        w.__writes = 0;
        w.__forced = 0;
        el.style.opacity = '0.5';
        void el.offsetWidth;
        return w.__forced;
      });
      if (probe !== 1) throw new Error(`dom.bench: the forced-read counter is broken (${probe})`);
    }
    const elapsed = result.last - result.first;
    const p = Math.min(elapsed / DURATION, 1);
    const m = /matrix\(([^)]*)\)/.exec(check.transform);
    const parts = m ? (m[1] as string).split(',').map(Number) : [];
    const x = parts[4] ?? Number.NaN;
    const y = parts[5] ?? Number.NaN;
    const op = Number(check.opacity);
    // One frame of slack: a library may start its clock on the frame after setup.
    const slack = 17 / DURATION;
    const near = (v: number, want: number, range: number) =>
      Math.abs(v - want) <= range * (0.01 + slack);
    const ok = near(x, 300 * p, 300) && near(y, 200 * p, 200) && near(op, 0.2 + 0.8 * p, 0.8);
    const sorted = [...result.times].sort((a, b) => a - b);
    const at = (q: number) =>
      sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] as number;
    return {
      median: at(0.5),
      p95: at(0.95),
      forced: result.forced / FRAMES,
      reads: result.reads / FRAMES,
      recalcs: ((after.RecalcStyleCount ?? 0) - (before.RecalcStyleCount ?? 0)) / FRAMES,
      layouts: ((after.LayoutCount ?? 0) - (before.LayoutCount ?? 0)) / FRAMES,
      ok,
      version: browser.version(),
      detail: `${name}: x=${x.toFixed(2)} (want ${(300 * p).toFixed(2)}), y=${y.toFixed(2)}, opacity=${op}, color=${check.color}`,
    };
  } finally {
    await browser.close();
  }
}

const codes: Record<string, string> = {};
for (const [name, source] of Object.entries(contenders)) codes[name] = await bundle(source);

const timing: Record<string, number[]> = {};
const p95s: Record<string, number[]> = {};
const counts: Record<string, Run> = {};
const names = Object.keys(codes);
let version = '';
for (let round = 0; round < ROUNDS; round++) {
  const order = round % 2 === 0 ? names : [...names].reverse();
  for (const name of order) {
    const r = await runOne(name, codes[name] as string, false);
    if (!r.ok) throw new Error(`dom.bench: ${name} gave wrong values: ${r.detail}`);
    timing[name] = [...(timing[name] ?? []), r.median];
    p95s[name] = [...(p95s[name] ?? []), r.p95];
    version = r.version;
    if (round === 0) console.log(`  check ok: ${r.detail}`);
  }
}
for (const name of names) counts[name] = await runOne(name, codes[name] as string, true);

const best = (xs: number[]) => Math.min(...xs);
const fastest = Math.min(...names.map((n) => best(timing[n] as number[])));
console.log(
  `\n${PANELS} panels × (x, y, opacity, background-color), Chromium ${version}, ` +
    `${FRAMES} frames after ${WARMUP} warm-up, best of ${ROUNDS} rounds\n`,
);
console.log(
  '| contender | script ms/frame (median) | p95 | ratio to fastest | forced reads/frame | style reads/frame | recalcs/frame | layouts/frame |',
);
console.log('|---|---|---|---|---|---|---|---|');
for (const name of names) {
  const c = counts[name] as Run;
  const med = best(timing[name] as number[]);
  console.log(
    `| ${name} | ${med.toFixed(3)} | ${best(p95s[name] as number[]).toFixed(3)} | ${(med / fastest).toFixed(2)} | ${c.forced.toFixed(2)} | ${c.reads.toFixed(2)} | ${c.recalcs.toFixed(2)} | ${c.layouts.toFixed(2)} |`,
  );
}
