/**
 * The playground in real Chromium: the page is built with Vite's JS API into a temporary
 * directory (playground/serve.mjs) and served on 127.0.0.1; each test drives it through its
 * `data-testid`s the way a user would (mouse, keyboard, typing).
 */
import type { Browser, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildAndServe, type ServedPlayground } from '../../playground/serve.mjs';
import { describeBrowser, launchChromium } from './chromium';

const id = (name: string) => `[data-testid="${name}"]`;

/** A seeded generator (mulberry32), so the scrubbed times are the same on every run. */
function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describeBrowser('playground', () => {
  let browser: Browser;
  let served: ServedPlayground;
  let page: Page;
  /** Every console error or warning and every uncaught page error, for the whole session. */
  const problems: string[] = [];

  beforeAll(async () => {
    [served, browser] = await Promise.all([buildAndServe(), launchChromium()]);
    page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
    page.on('console', (message) => {
      if (message.type() === 'error' || message.type() === 'warning') {
        problems.push(`${message.type()}: ${message.text()}`);
      }
    });
    page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
    await page.goto(served.url);
    await page.waitForSelector(id('css-text'));
  });

  afterAll(async () => {
    await browser?.close();
    await served?.close();
  });

  const text = async (name: string) => (await page.locator(id(name)).textContent()) ?? '';
  const paste = async (value: string) => {
    await page.locator(id('easing-input')).fill(value);
  };
  /** Holds the preview at fraction x of its duration; returns both boxes' translations (px). */
  const scrubTo = (x: number) =>
    page.evaluate(
      ({ x, scrubSel, oursSel, cssSel }) => {
        const scrub = document.querySelector<HTMLInputElement>(scrubSel);
        if (!scrub) throw new Error('no scrubber');
        scrub.value = String(x);
        scrub.dispatchEvent(new Event('input', { bubbles: true }));
        const tx = (sel: string) => {
          const el = document.querySelector(sel);
          if (!el) throw new Error(`no ${sel}`);
          return new DOMMatrixReadOnly(getComputedStyle(el).transform).m41;
        };
        return { ours: tx(oursSel), css: tx(cssSel), value: scrub.valueAsNumber };
      },
      {
        x,
        scrubSel: id('preview-scrub'),
        oursSel: id('preview-casteljau'),
        cssSel: id('preview-css'),
      },
    );

  it('loads with the default easing and no console errors or warnings', async () => {
    expect(await text('css-text')).toBe('ease-in-out');
    expect(await page.locator(id('editor-curve')).getAttribute('d')).toMatch(/^M.+C/);
    expect(problems).toEqual([]);
  });

  it('dragging a handle changes the CSS text and the drawn curve', async () => {
    await paste('cubic-bezier(0.25, 0.25, 0.75, 0.75)');
    expect(await text('css-text')).toBe('cubic-bezier(0.25, 0.25, 0.75, 0.75)');
    const curve = page.locator(id('editor-curve'));
    const before = await curve.getAttribute('d');
    const box = await page.locator(id('handle-1')).boundingBox();
    if (!box) throw new Error('handle 1 is not visible');
    const cx = box.x + box.width / 2;
    const cy = box.y + box.height / 2;
    await page.mouse.move(cx, cy);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(cx + 8 * i, cy - 30 * i);
    await page.mouse.up();
    const css = await text('css-text');
    const m = /^cubic-bezier\(([^)]*)\)$/.exec(css);
    expect(m, css).not.toBeNull();
    const [x1, y1, x2, y2] = (m?.[1] ?? '').split(',').map(Number);
    // Moved right and up (y grows upwards on the graph); the other handle stayed.
    expect(x1).toBeGreaterThan(0.3);
    expect(y1).toBeGreaterThan(0.6);
    expect([x2, y2]).toEqual([0.75, 0.75]);
    expect(await page.locator(id('x1')).inputValue()).toBe(String(x1));
    expect(await curve.getAttribute('d')).not.toBe(before);
  });

  it('drags y past 1 (overshoot) while x stays in [0, 1]', async () => {
    await paste('cubic-bezier(0.5, 0.5, 0.5, 0.5)');
    const box = await page.locator(id('handle-2')).boundingBox();
    if (!box) throw new Error('handle 2 is not visible');
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + 2000, box.y - 400, { steps: 4 });
    await page.mouse.up();
    const [, , x2, y2] = (/\(([^)]*)\)/.exec(await text('css-text'))?.[1] ?? '')
      .split(',')
      .map(Number);
    expect(x2).toBe(1);
    expect(y2).toBeGreaterThan(1);
  });

  it('moves a handle with the arrow keys, by 0.01 and by 0.001 under Shift', async () => {
    await paste('cubic-bezier(0.3, 0.2, 0.6, 0.9)');
    await page.locator(id('handle-2')).focus();
    await page.keyboard.press('ArrowUp');
    expect(await text('css-text')).toBe('cubic-bezier(0.3, 0.2, 0.6, 0.91)');
    await page.keyboard.press('Shift+ArrowLeft');
    expect(await text('css-text')).toBe('cubic-bezier(0.3, 0.2, 0.599, 0.91)');
    await page.locator(id('handle-1')).focus();
    await page.keyboard.press('ArrowDown');
    expect(await text('css-text')).toBe('cubic-bezier(0.3, 0.19, 0.599, 0.91)');
  });

  it('loads a pasted ease-in-out into the handles, and shows the parser message for bad text', async () => {
    await paste('ease-in-out');
    expect(await text('css-text')).toBe('ease-in-out');
    const handles = await Promise.all(
      ['x1', 'y1', 'x2', 'y2'].map((n) => page.locator(id(n)).inputValue()),
    );
    expect(handles).toEqual(['0.42', '0', '0.58', '1']);
    expect(await text('easing-error')).toBe('');

    await paste('steps(2, middle)');
    expect(await text('easing-error')).toBe(
      'parseEasing: expected a <step-position> at position 9 in "steps(2, middle)"',
    );
    expect(await page.locator(id('easing-input')).getAttribute('aria-invalid')).toBe('true');
    expect(await text('css-text')).toBe('ease-in-out'); // the last good easing stays

    await paste('steps(4, jump-both)');
    expect(await text('easing-error')).toBe('');
    expect(await text('css-text')).toBe('steps(4, jump-both)');
    // Not a cubic-bezier: drawn by sampling, handles hidden.
    expect(await page.locator(id('handle-1')).isVisible()).toBe(false);
    expect(await page.locator(id('editor-curve')).getAttribute('d')).not.toMatch(/C/);
  });

  for (const easing of [
    'ease-in-out',
    'cubic-bezier(0.68, -0.6, 0.32, 1.6)',
    'steps(5, jump-none)',
    'linear(0, 0.25 30%, 1.1 70%, 1)',
  ]) {
    it(`holds both preview boxes within 0.5 px at 20 scrubbed times: ${easing}`, async () => {
      await paste(easing);
      expect(await text('easing-error')).toBe('');
      const random = prng(7);
      const rows: string[] = [];
      let spread = 0;
      for (let i = 0; i < 20; i++) {
        const x = i === 0 ? 0 : i === 19 ? 1 : Math.round(random() * 1e4) / 1e4;
        const { ours, css, value } = await scrubTo(x);
        expect(value).toBe(x);
        spread = Math.max(spread, Math.abs(ours));
        const diff = Math.abs(ours - css);
        if (diff > 0.5) rows.push(`x=${x}: casteljau ${ours}px, CSS ${css}px, |Δ| ${diff} > 0.5`);
      }
      expect(rows).toEqual([]);
      expect(spread).toBeGreaterThan(100); // the boxes really moved
    });
  }

  it('plays both boxes to the end', async () => {
    await paste('ease-out');
    await page.locator(id('preview-duration')).fill('300');
    await page.locator(id('preview-duration')).dispatchEvent('change');
    await scrubTo(0);
    await page.locator(id('preview-play')).click();
    await page.waitForFunction(
      ([play, css]) =>
        document.querySelector(play)?.textContent === 'Play' &&
        document.querySelector(css)?.getAnimations().length === 0,
      [id('preview-play'), id('preview-css')],
      { timeout: 5000 },
    );
    const [ours, css] = await page.evaluate(
      (sels) =>
        sels.map((sel) => {
          const el = document.querySelector(sel);
          return el ? new DOMMatrixReadOnly(getComputedStyle(el).transform).m41 : Number.NaN;
        }),
      [id('preview-casteljau'), id('preview-css')],
    );
    expect(ours).toBe(300);
    expect(css).toBe(300);
  });

  it('a preset click loads it: a stand-in loads its handles', async () => {
    await page.locator(id('preset-easeOutBack')).click();
    expect(await text('css-text')).toBe('cubic-bezier(0.34, 1.56, 0.64, 1)');
    expect(await page.locator(id('y1')).inputValue()).toBe('1.56');
    expect(await text('easing-origin')).toBe('loaded from: easeOutBack');
    expect(await page.locator(id('preset-easeOutBack')).getAttribute('aria-pressed')).toBe('true');
  });

  it('a formula preset loads as linear(), with its point count, error and cubic-bezier fit', async () => {
    await page.locator(id('preset-elasticOut')).click();
    expect(await text('easing-origin')).toBe('loaded from: elasticOut');
    const css = await text('css-text');
    expect(css).toMatch(/^linear\(0, .*, 1\)$/);
    expect(await text('preset-linear')).toBe(css);
    const points = Number(await text('preset-points'));
    expect(points).toBe(css.split(',').length);
    const error = Number(await text('preset-error'));
    expect(error, `linear() error ${error} at accuracy 1e-3`).toBeLessThanOrEqual(1e-3);
    expect(error).toBeGreaterThan(0);
    // A coarser accuracy: fewer points, a larger error still within it.
    await page.locator(id('preset-accuracy')).fill('-2');
    const coarse = Number(await text('preset-points'));
    const coarseError = Number(await text('preset-error'));
    expect(coarse).toBeLessThan(points);
    expect(coarseError, `linear() error ${coarseError} at accuracy 1e-2`).toBeLessThanOrEqual(1e-2);
    expect(await text('css-text')).toBe(await text('preset-linear'));
    await page.waitForFunction(
      (sel) => /^cubic-bezier\(/.test(document.querySelector(sel)?.textContent ?? ''),
      id('preset-fit'),
    );
    expect(await text('preset-fit-error')).toMatch(/^max error \d\.\d\de[-+]\d+$/);
  });

  it('the spring preset sets the preview duration to its settling time', async () => {
    await page.locator(id('preset-spring')).click();
    expect(await text('easing-origin')).toBe('loaded from: spring');
    const duration = Number(await page.locator(id('preview-duration')).inputValue());
    expect(duration).toBeGreaterThan(1000);
    expect(duration).toBeLessThan(1500); // spring() settles in about 1270 ms
  });

  it('the timing panel: both boxes agree along the bar and the readout follows computeTiming', async () => {
    await paste('ease-in');
    const readAt = (t: number) =>
      page.evaluate(
        ({ t, scrubSel, a, b, r }) => {
          const scrub = document.querySelector<HTMLInputElement>(scrubSel);
          if (!scrub) throw new Error('no timing scrubber');
          scrub.value = String(t);
          scrub.dispatchEvent(new Event('input', { bubbles: true }));
          const tx = (sel: string) => {
            const el = document.querySelector(sel);
            if (!el) throw new Error(`no ${sel}`);
            const m = getComputedStyle(el).transform;
            return m === 'none' ? 0 : new DOMMatrixReadOnly(m).m41;
          };
          return { ours: tx(a), wa: tx(b), readout: document.querySelector(r)?.textContent ?? '' };
        },
        {
          t,
          scrubSel: id('timing-scrub'),
          a: id('timing-casteljau'),
          b: id('timing-waapi'),
          r: id('timing-readout'),
        },
      );
    // Defaults: delay 200, duration 800, 2 iterations alternate, endDelay 200, fill both.
    const expected: [number, string][] = [
      [100, 'phase before · iteration 0'],
      [600, 'phase active · iteration 0'],
      [1400, 'phase active · iteration 1'],
      [1900, 'phase after · iteration 1'],
    ];
    for (const [t, phase] of expected) {
      const { ours, wa, readout } = await readAt(t);
      expect(readout).toContain(phase);
      expect(
        Math.abs(ours - wa),
        `t=${t}: casteljau ${ours}px, element.animate ${wa}px`,
      ).toBeLessThanOrEqual(0.5);
    }
    // Alternate: at 600 ms (progress x = 0.5 forwards) and 1400 ms (x = 0.5 backwards) alike.
    const a = await readAt(600);
    const b = await readAt(1400);
    expect(Math.abs(a.ours - b.ours)).toBeLessThan(1e-6);
    await page.locator(id('timing-iterations')).fill('-1');
    await page.locator(id('timing-iterations')).dispatchEvent('change');
    expect(await text('timing-error')).toMatch(/iterations/);
    await page.locator(id('timing-iterations')).fill('2');
    await page.locator(id('timing-iterations')).dispatchEvent('change');
    expect(await text('timing-error')).toBe('');
  });

  describe('paths', () => {
    type P = { x: number; y: number };
    const segments = async (): Promise<P[][]> =>
      JSON.parse((await page.locator(id('path-canvas')).getAttribute('data-segments')) ?? '[]');
    /** A dense polyline of the segments (independent of casteljau's arc length): points and cumulative lengths. */
    const polyline = (segs: P[][]) => {
      const pts: P[] = [];
      const n = 4000;
      for (const [a, b, c, d] of segs) {
        for (let i = pts.length === 0 ? 0 : 1; i <= n; i++) {
          const t = i / n;
          const u = 1 - t;
          pts.push({
            x: u * u * u * a.x + 3 * u * u * t * b.x + 3 * u * t * t * c.x + t * t * t * d.x,
            y: u * u * u * a.y + 3 * u * u * t * b.y + 3 * u * t * t * c.y + t * t * t * d.y,
          });
        }
      }
      const cum = [0];
      for (let i = 1; i < pts.length; i++) {
        cum.push(cum[i - 1] + Math.hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y));
      }
      return { pts, cum };
    };
    /** Distance along the polyline of its vertex nearest to q. */
    const distanceOf = (line: { pts: P[]; cum: number[] }, q: P) => {
      let best = 0;
      let bestD = Number.POSITIVE_INFINITY;
      line.pts.forEach((p, i) => {
        const d = Math.hypot(p.x - q.x, p.y - q.y);
        if (d < bestD) {
          bestD = d;
          best = i;
        }
      });
      expect(bestD, `marker (${q.x}, ${q.y}) is ${bestD} px off the path`).toBeLessThan(0.1);
      return line.cum[best];
    };
    const markersAt = (x: number) =>
      page.evaluate(
        ({ x, scrubSel, a, b }) => {
          const scrub = document.querySelector<HTMLInputElement>(scrubSel);
          if (!scrub) throw new Error('no path scrubber');
          scrub.value = String(x);
          scrub.dispatchEvent(new Event('input', { bubbles: true }));
          const at = (sel: string) => {
            const el = document.querySelector(sel);
            return { x: Number(el?.getAttribute('cx')), y: Number(el?.getAttribute('cy')) };
          };
          return { speed: at(a), raw: at(b) };
        },
        { x, scrubSel: id('path-scrub'), a: id('path-marker-speed'), b: id('path-marker-t') },
      );
    /** Clicks at canvas coordinates q, mapped to the screen by the SVG's own transform. */
    const clickAt = async (q: P) => {
      const at = await page.evaluate(
        ({ q, sel }) => {
          const svg = document.querySelector<SVGSVGElement>(sel);
          const m = svg?.getScreenCTM();
          if (!m) throw new Error('no path canvas');
          const p = new DOMPoint(q.x, q.y).matrixTransform(m);
          return { x: p.x, y: p.y };
        },
        { q, sel: id('path-canvas') },
      );
      await page.mouse.click(at.x, at.y);
    };
    const placed: P[] = [
      { x: 40, y: 280 },
      { x: 90, y: 230 },
      { x: 420, y: 50 },
      { x: 600, y: 270 },
    ];

    it('adding four points creates a path; the constant-speed marker moves by equal arc lengths', async () => {
      await page.locator(id('path-clear')).click();
      expect(await segments()).toEqual([]);
      for (const q of placed) await clickAt(q);
      const segs = await segments();
      expect(segs.length).toBe(3);
      expect(segs.map((s) => s[0])).toEqual(placed.slice(0, 3));
      expect(segs[2][3]).toEqual(placed[3]);
      const code = await text('path-code');
      expect(code).toContain('catmullRom(points, { alpha: 0.5 })');
      for (const q of placed) expect(code).toContain(`{ x: ${q.x}, y: ${q.y} }`);

      const line = polyline(segs);
      const length = line.cum[line.cum.length - 1];
      const speed: number[] = [];
      const raw: number[] = [];
      for (let k = 0; k < 10; k++) {
        const m = await markersAt(k / 10);
        speed.push(distanceOf(line, m.speed));
        raw.push(distanceOf(line, m.raw));
      }
      const rows: string[] = [];
      let rawWorst = 0;
      for (let k = 1; k < 10; k++) {
        const step = speed[k] - speed[k - 1];
        if (Math.abs(step - length / 10) > 0.5) {
          rows.push(`step ${k}: ${step} px, expected ${length / 10} ± 0.5`);
        }
        rawWorst = Math.max(rawWorst, Math.abs(raw[k] - raw[k - 1] - length / 10));
      }
      expect(rows).toEqual([]);
      // The raw-t marker does not move evenly on these unevenly spaced points.
      expect(rawWorst).toBeGreaterThan(20);
    });

    it('natural spline and hand-edited (mirrored) handles', async () => {
      const before = await segments();
      await page.locator(id('path-kind')).selectOption('natural');
      expect(await text('path-code')).toContain('naturalSpline(points)');
      expect(await segments()).not.toEqual(before);

      await page.locator(id('path-kind')).selectOption('hand');
      await page.locator(id('path-mode')).selectOption('mirrored');
      const handle = page.locator('.path-handle[data-knot="1"][data-side="out"]');
      const box = await handle.boundingBox();
      if (!box) throw new Error('no handle');
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.down();
      await page.mouse.move(box.x + 40, box.y - 30, { steps: 3 });
      await page.mouse.up();
      const segs = await segments();
      const k = segs[1][0];
      const out = segs[1][1];
      const into = segs[0][2];
      expect(Math.abs(out.x + into.x - 2 * k.x) + Math.abs(out.y + into.y - 2 * k.y)).toBeLessThan(
        1e-9,
      );
      expect(await text('path-code')).toContain(
        "modes: ['mirrored', 'mirrored', 'mirrored', 'mirrored']",
      );
      // Back to Catmull–Rom: a fifth point, then dragging it (the hand-edited path is rebuilt
      // from the current shape next time, never edited with a stale knot count).
      await page.locator(id('path-kind')).selectOption('catmull-rom');
      await clickAt({ x: 620, y: 40 });
      expect((await segments()).length).toBe(4);
      const knot = await page.locator(id('path-knot-4')).boundingBox();
      if (!knot) throw new Error('no knot 4');
      await page.mouse.move(knot.x + knot.width / 2, knot.y + knot.height / 2);
      await page.mouse.down();
      await page.mouse.move(knot.x - 40, knot.y + 60, { steps: 3 });
      await page.mouse.up();
      const moved = (await segments())[3][3];
      expect(moved.x).toBeLessThan(600);
      expect(moved.y).toBeGreaterThan(60);
      await page.locator(id('path-kind')).selectOption('hand');
      expect((await segments()).length).toBe(4);
    });
  });

  it('has logged no console error or warning', () => {
    expect(problems).toEqual([]);
  });
});
