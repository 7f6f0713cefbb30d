/**
 * The proof that casteljau/dom animates like CSS: for every easing keyword, the steps() forms,
 * 20 random cubic-beziers and 10 linear() strings, one element is animated by casteljau on a
 * manual clock and its twin by Chromium's own Web Animation with the same easing string and
 * timing; both are held at the same 100 times and their computed styles compared.
 *
 * With `compat: 'chromium'` (Chromium's own cubic-bezier solver and timing tolerances) the
 * contract is the issue's: transform matrices within 0.001 px, opacity within 1e-6, colors
 * exactly as the browser rounds them. In the default exact mode the cubic-bezier solve is exact
 * where Chromium's stops at 1e-7, so numbers may differ in the last of the 6 significant digits
 * getComputedStyle prints: there the tolerance is 2 units of that digit (colors still exact).
 */
import { fileURLToPath } from 'node:url';
import { build } from 'esbuild';
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { describeBrowser, launchChromium, openBlankPage } from './chromium';

const root = fileURLToPath(new URL('../..', import.meta.url));

/** casteljau/dom plus a Scheduler and a manual clock, as one IIFE setting `window.casteljau`. */
async function bundle(): Promise<string> {
  const result = await build({
    stdin: {
      contents:
        "export * from './src/dom/index';\nexport { Scheduler, manualClock } from './src/tween/index';\n",
      resolveDir: root,
      loader: 'ts',
    },
    bundle: true,
    format: 'iife',
    globalName: 'casteljau',
    write: false,
    target: 'es2022',
  });
  return result.outputFiles[0]?.text ?? '';
}

/** mulberry32: a small seeded PRNG, so the random cases are the same on every run. */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const rnd = random(6);
const r3 = (x: number): number => Math.round(x * 1000) / 1000;

const easings: string[] = [
  'linear',
  'ease',
  'ease-in',
  'ease-out',
  'ease-in-out',
  'step-start',
  'step-end',
  'steps(4)',
  'steps(4, end)',
  'steps(3, start)',
  'steps(5, jump-start)',
  'steps(5, jump-end)',
  'steps(3, jump-none)',
  'steps(2, jump-both)',
  ...Array.from({ length: 20 }, () => {
    return `cubic-bezier(${r3(rnd())}, ${r3(rnd() * 3 - 1)}, ${r3(rnd())}, ${r3(rnd() * 3 - 1)})`;
  }),
  'linear(0, 1)',
  'linear(0, 0.25, 1)',
  'linear(0, 0.5 25%, 0.8 50%, 1)',
  'linear(0, 1.2 60%, 0.9 80%, 1)',
  'linear(0 0%, 0 20%, 1 80%, 1 100%)',
  'linear(0, 0.3 20% 40%, 1)',
  'linear(-0.2, 1.2)',
  'linear(0, 0.1, 0.4, 0.9, 1)',
  'linear(1, 0.5, 0)',
  'linear(0 10%, 1 90%)',
];

const directions = ['normal', 'reverse', 'alternate', 'alternate-reverse'] as const;

interface Case {
  easing: string;
  timing: { duration: number; delay: number; iterations: number; direction: string; fill: 'both' };
  times: number[];
}

const cases: Case[] = easings.map((easing, i) => {
  const duration = 1000;
  const delay = [0, 100, 250][i % 3] as number;
  const iterations = [1, 2, 1.5][i % 3] as number;
  const end = delay + duration * iterations;
  const times = new Set<number>([0, delay, delay + duration, end, end + 100]);
  while (times.size < 100) times.add(Math.round(rnd() * (end + 200) * 100) / 100);
  return {
    easing,
    timing: { duration, delay, iterations, direction: directions[i % 4] as string, fill: 'both' },
    times: [...times].sort((a, b) => a - b),
  };
});

interface Mismatch {
  easing: string;
  time: number;
  what: string;
  ours: string;
  theirs: string;
}

describeBrowser('casteljau/dom matches Chromium CSS animations', () => {
  let browser: Browser;
  let page: Page;
  beforeAll(async () => {
    browser = await launchChromium();
    page = await openBlankPage(browser);
    await page.addScriptTag({ content: await bundle() });
  });
  afterAll(async () => {
    await browser?.close();
  });

  async function compare(compat: 'chromium' | undefined) {
    return page.evaluate(
      ({ all, compat }: { all: Case[]; compat: 'chromium' | undefined }) => {
        type Api = {
          Scheduler: new (o: object) => { tick(t: number): void };
          manualClock: (t: number) => { set(t: number): void };
          animate: (el: Element, kf: object, t: object) => { cancel(): void };
        };
        const api = (window as unknown as { casteljau: Api }).casteljau;
        const matrix = (text: string): number[] => {
          if (text === 'none') return [1, 0, 0, 1, 0, 0];
          const m = /^matrix\(([^)]*)\)$/.exec(text);
          if (!m) return [Number.NaN];
          return (m[1] as string).split(',').map(Number);
        };
        // Exact mode: 2 units of the 6th significant digit, the resolution of getComputedStyle.
        const tolerance = (x: number, base: number): number =>
          compat ? base : Math.max(base, 2 * 10 ** (Math.floor(Math.log10(Math.abs(x) || 1)) - 5));
        const mismatches: Mismatch[] = [];
        let compared = 0;
        let worstMatrix = 0;
        let worstOpacity = 0;
        for (const c of all) {
          const ours = document.createElement('div');
          const theirs = document.createElement('div');
          document.body.append(ours, theirs);
          const clock = api.manualClock(0);
          const scheduler = new api.Scheduler(compat ? { clock, compat } : { clock });
          api.animate(
            ours,
            {
              x: [0, 200],
              y: [10, -40],
              rotate: [0, 90],
              scale: [1, 1.5],
              opacity: [0.2, 1],
              backgroundColor: ['rgb(255, 0, 0)', 'rgba(0, 0, 255, 0.5)'],
            },
            { ...c.timing, easing: c.easing, scheduler },
          );
          const waapi = theirs.animate(
            {
              transform: [
                'translate(0px, 10px) rotate(0deg) scale(1)',
                'translate(200px, -40px) rotate(90deg) scale(1.5)',
              ],
              opacity: [0.2, 1],
              backgroundColor: ['rgb(255, 0, 0)', 'rgba(0, 0, 255, 0.5)'],
            },
            { ...(c.timing as KeyframeAnimationOptions), easing: c.easing },
          );
          waapi.pause();
          clock.set(0);
          for (const t of c.times) {
            clock.set(t);
            waapi.currentTime = t;
            const a = getComputedStyle(ours);
            const b = getComputedStyle(theirs);
            const ma = matrix(a.transform);
            const mb = matrix(b.transform);
            let dm = ma.length === mb.length ? 0 : Number.POSITIVE_INFINITY;
            let over = ma.length !== mb.length;
            for (let k = 0; k < ma.length; k++) {
              const d = Math.abs((ma[k] as number) - (mb[k] as number));
              dm = Math.max(dm, d);
              if (!(d <= tolerance(mb[k] as number, 0.001))) over = true;
            }
            if (over)
              mismatches.push({
                easing: c.easing,
                time: t,
                what: 'transform',
                ours: a.transform,
                theirs: b.transform,
              });
            const dop = Math.abs(Number(a.opacity) - Number(b.opacity));
            if (!(dop <= tolerance(Number(b.opacity), 1e-6)))
              mismatches.push({
                easing: c.easing,
                time: t,
                what: 'opacity',
                ours: a.opacity,
                theirs: b.opacity,
              });
            if (a.backgroundColor !== b.backgroundColor) {
              mismatches.push({
                easing: c.easing,
                time: t,
                what: 'color',
                ours: a.backgroundColor,
                theirs: b.backgroundColor,
              });
            }
            worstMatrix = Math.max(worstMatrix, dm);
            worstOpacity = Math.max(worstOpacity, dop);
            compared++;
          }
          waapi.cancel();
          ours.remove();
          theirs.remove();
        }
        return { mismatches, compared, worstMatrix, worstOpacity };
      },
      { all: cases, compat },
    );
  }

  it(`compat 'chromium': ${cases.length} easings × 100 held times within 0.001 px, 1e-6, exact colors`, async () => {
    const result = await compare('chromium');
    const summary = result.mismatches
      .slice(0, 15)
      .map((m) => `${m.easing} @ ${m.time} ms ${m.what}: ours ${m.ours}, Chromium ${m.theirs}`)
      .join('\n');
    expect(result.compared).toBe(cases.length * 100);
    expect(
      result.mismatches.length,
      `${result.mismatches.length} mismatches (tolerances 0.001 px, 1e-6, exact colour):\n${summary}`,
    ).toBe(0);
    expect(result.worstMatrix).toBeLessThanOrEqual(0.001);
    expect(result.worstOpacity).toBeLessThanOrEqual(1e-6);
  });

  it(`exact mode: ${cases.length} easings × 100 held times within the 6-digit print resolution, exact colors`, async () => {
    const result = await compare(undefined);
    const summary = result.mismatches
      .slice(0, 15)
      .map((m) => `${m.easing} @ ${m.time} ms ${m.what}: ours ${m.ours}, Chromium ${m.theirs}`)
      .join('\n');
    expect(result.compared).toBe(cases.length * 100);
    expect(result.mismatches.length, `${result.mismatches.length} mismatches:\n${summary}`).toBe(0);
  });

  it('shares the document timeline with a Web Animation started in the same frame', async () => {
    const result = await page.evaluate(
      () =>
        new Promise<{ diffs: number[]; frames: number }>((resolve) => {
          type Api = { animate: (el: Element, kf: object, t: object) => unknown };
          const api = (window as unknown as { casteljau: Api }).casteljau;
          const ours = document.createElement('div');
          const theirs = document.createElement('div');
          ours.style.position = 'absolute';
          theirs.style.position = 'absolute';
          document.body.append(ours, theirs);
          // Same task: casteljau on the default scheduler (document.timeline time), and a
          // main-thread Web Animation (left is not composited).
          api.animate(ours, { left: ['0px', '1000px'] }, { duration: 2000, easing: 'ease-in-out' });
          theirs.animate({ left: ['0px', '1000px'] }, { duration: 2000, easing: 'ease-in-out' });
          const diffs: number[] = [];
          let frames = 0;
          const frame = () => {
            frames++;
            // casteljau's rAF callback ran earlier in this frame; both are at this frame's time.
            const a = Number.parseFloat(getComputedStyle(ours).left);
            const b = Number.parseFloat(getComputedStyle(theirs).left);
            if (frames > 2) diffs.push(Math.abs(a - b));
            if (frames < 30) requestAnimationFrame(frame);
            else resolve({ diffs, frames });
          };
          requestAnimationFrame(frame);
        }),
    );
    const worst = Math.max(...result.diffs);
    expect(result.diffs.length).toBe(28);
    // Chromium prints left with 6 significant digits: 0.01 px covers values up to 1000 px.
    expect(worst, `worst |left − left| ${worst} px, tolerance 0.01 px`).toBeLessThanOrEqual(0.01);
  });

  it('reads start values from computed style once, restores on cancel, keeps the end with commit', async () => {
    const result = await page.evaluate(() => {
      type Tween = { cancel(): void; finish(): void };
      type Api = {
        Scheduler: new (o: object) => unknown;
        manualClock: (t: number) => { set(t: number): void };
        animate: (el: Element, kf: object, t: object) => Tween;
      };
      const api = (window as unknown as { casteljau: Api }).casteljau;
      const sheet = document.createElement('style');
      sheet.textContent = '.card { opacity: 0.25; background-color: rgb(0, 128, 0); width: 40px; }';
      document.head.append(sheet);
      const el = document.createElement('div');
      el.className = 'card';
      el.style.transform = 'rotate(5deg)';
      document.body.append(el);
      const clock = api.manualClock(0);
      const scheduler = new api.Scheduler({ clock });
      const tween = api.animate(
        el,
        { opacity: 1, backgroundColor: 'rgb(0, 0, 255)', width: '80px', x: 100 },
        { duration: 1000, scheduler },
      );
      clock.set(0);
      clock.set(500);
      const mid = getComputedStyle(el);
      const during = {
        opacity: mid.opacity,
        color: mid.backgroundColor,
        width: mid.width,
        transform: mid.transform,
      };
      tween.cancel();
      const after = getComputedStyle(el);
      const cancelled = { opacity: after.opacity, inline: el.style.cssText };
      const committed = api.animate(
        el,
        { opacity: [0, 0.75] },
        { duration: 100, scheduler, commit: true },
      );
      clock.set(600);
      committed.finish();
      clock.set(800);
      return { during, cancelled, committedOpacity: el.style.opacity };
    });
    expect(result.during).toEqual({
      opacity: String(0.25 + 0.75 * 0.5),
      color: 'rgb(0, 64, 128)',
      width: '60px',
      transform: 'matrix(1, 0, 0, 1, 50, 0)',
    });
    expect(result.cancelled).toEqual({ opacity: '0.25', inline: 'transform: rotate(5deg);' });
    expect(result.committedOpacity).toBe('0.75');
  });
});
