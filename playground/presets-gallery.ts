/**
 * The presets gallery: every entry of `presetCatalog` as a thumbnail; a click loads it into the
 * editor and the preview. A formula preset or a spring is exported as a `linear()` (an accuracy
 * slider shows its point count and its measured error) and as the best `cubic-bezier()` fit
 * with its error; a cubic-bezier stand-in loads its handles.
 */
import type { EasingFunction } from 'casteljau/easing';
import { parseEasing } from 'casteljau/easing';
import {
  type CubicBezierFit,
  fitCubicBezier,
  type PresetEntry,
  presetCatalog,
  type Spring,
  spring,
  toLinear,
} from 'casteljau/presets';
import { h, labelled, round, s, samplePath } from './dom';
import { fromText, type Store } from './state';

const THUMB = 56;
/** Samples used to measure the error of an exported `linear()` against the exact easing. */
const ERROR_SAMPLES = 4000;

/** The largest |f − g| over ERROR_SAMPLES + 1 evenly spaced inputs of [0, 1]. */
function maxDifference(f: EasingFunction, g: EasingFunction): number {
  let worst = 0;
  for (let i = 0; i <= ERROR_SAMPLES; i++) {
    const x = i / ERROR_SAMPLES;
    worst = Math.max(worst, Math.abs(f(x) - g(x)));
  }
  return worst;
}

function range(f: EasingFunction): [number, number] {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i <= 200; i++) {
    const y = f(i / 200);
    lo = Math.min(lo, y);
    hi = Math.max(hi, y);
  }
  return [lo, hi];
}

function thumbnail(f: EasingFunction): SVGSVGElement {
  const [lo, hi] = range(f);
  const pad = 4;
  const map = (x: number, y: number) =>
    [
      pad + x * (THUMB - 2 * pad),
      THUMB - pad - ((y - lo) / (hi - lo)) * (THUMB - 2 * pad),
    ] as const;
  const [, y0] = map(0, 0);
  const [, y1] = map(0, 1);
  return s(
    'svg',
    { viewBox: `0 0 ${THUMB} ${THUMB}`, width: THUMB, height: THUMB, class: 'thumb' },
    s('line', { x1: pad, x2: THUMB - pad, y1: y0, y2: y0, class: 'axis' }),
    s('line', { x1: pad, x2: THUMB - pad, y1: y1, y2: y1, class: 'axis faint' }),
    s('path', { d: samplePath(f, 80, map), class: 'curve' }),
  );
}

/** The accuracy slider's value is log10(accuracy). */
const ACCURACY_MIN = -4;
const ACCURACY_MAX = -1;
const ACCURACY_DEFAULT = -3;

export function presetsGallery(store: Store): HTMLElement {
  const grid = h('div', { class: 'gallery', role: 'list' });
  const title = h('h3', { 'data-testid': 'preset-name' });
  const formula = h('p', { class: 'hint', 'data-testid': 'preset-formula' });
  const accuracy = h('input', {
    type: 'range',
    min: ACCURACY_MIN,
    max: ACCURACY_MAX,
    step: 0.25,
    value: ACCURACY_DEFAULT,
    'aria-label': 'linear() accuracy (log10)',
    'data-testid': 'preset-accuracy',
  });
  const accuracyText = h('span', { class: 'mono' });
  const points = h('span', { class: 'mono', 'data-testid': 'preset-points' });
  const linearError = h('span', { class: 'mono', 'data-testid': 'preset-error' });
  const linearText = h('code', { class: 'css-text export', 'data-testid': 'preset-linear' });
  const fitText = h('code', { class: 'css-text export', 'data-testid': 'preset-fit' });
  const fitError = h('span', { class: 'mono', 'data-testid': 'preset-fit-error' });
  const springInputs = {
    mass: h('input', {
      type: 'number',
      min: 0.01,
      step: 0.1,
      value: 1,
      'data-testid': 'spring-mass',
    }),
    stiffness: h('input', {
      type: 'number',
      min: 1,
      step: 10,
      value: 100,
      'data-testid': 'spring-stiffness',
    }),
    damping: h('input', {
      type: 'number',
      min: 0.1,
      step: 1,
      value: 10,
      'data-testid': 'spring-damping',
    }),
  };
  const springError = h('p', { class: 'error' });
  const springRow = h(
    'div',
    { class: 'spring-row', hidden: true },
    labelled('mass', springInputs.mass),
    labelled('stiffness', springInputs.stiffness),
    labelled('damping', springInputs.damping),
    springError,
  );
  const exportBlock = h(
    'div',
    { class: 'export-block', 'data-testid': 'preset-export' },
    springRow,
    h(
      'div',
      { class: 'row' },
      labelled('linear() accuracy', accuracy),
      accuracyText,
      h('span', { class: 'hint' }, 'points:'),
      points,
      h('span', { class: 'hint' }, 'max error:'),
      linearError,
    ),
    linearText,
    h('div', { class: 'row' }, h('span', { class: 'hint' }, 'best cubic-bezier():'), fitError),
    fitText,
  );
  const details = h(
    'div',
    { class: 'preset-details', 'data-testid': 'preset-details' },
    title,
    formula,
    exportBlock,
  );
  const panel = h(
    'section',
    { class: 'panel wide presets', 'data-testid': 'presets' },
    h('h2', {}, `Presets (${presetCatalog.length})`),
    h('div', { class: 'presets-layout' }, grid, details),
  );

  /** The exact easing being exported (a formula preset or the current spring). */
  let exact: { name: string; easing: EasingFunction; duration?: number } | undefined;

  function exportLinear(): void {
    if (!exact) return;
    const acc = 10 ** accuracy.valueAsNumber;
    accuracyText.textContent = acc.toExponential(0);
    const text = toLinear(exact.easing, { accuracy: acc });
    if (text === undefined) {
      linearText.textContent = 'no linear() certifies here';
      points.textContent = '–';
      linearError.textContent = '–';
      return;
    }
    linearText.textContent = text;
    points.textContent = String(text.split(',').length);
    linearError.textContent = maxDifference(exact.easing, parseEasing(text)).toExponential(2);
    const state = fromText(text, exact.name, true);
    store.set(
      exact.duration === undefined
        ? { easing: state }
        : { easing: state, duration: exact.duration },
    );
  }

  /** Fits take a fraction of a second: each is computed once, after the preset has loaded. */
  const fits = new Map<string, CubicBezierFit | undefined>();
  let fitToken = 0;
  function exportFit(key: string): void {
    const target = exact;
    if (!target) return;
    const token = ++fitToken;
    const show = (fit: CubicBezierFit | undefined) => {
      fitText.textContent = fit ? fit.text : 'no fit';
      fitError.textContent = fit ? `max error ${fit.maxError.toExponential(2)}` : '';
    };
    if (fits.has(key)) {
      show(fits.get(key));
      return;
    }
    fitText.textContent = 'fitting…';
    fitError.textContent = '';
    setTimeout(() => {
      if (token !== fitToken) return;
      const fit = fitCubicBezier(target.easing, { accuracy: 1 });
      fits.set(key, fit);
      show(fit);
    }, 50);
  }

  function select(entry: PresetEntry, easing?: Spring): void {
    for (const item of grid.children) item.setAttribute('aria-pressed', 'false');
    grid.querySelector(`[data-name="${entry.name}"]`)?.setAttribute('aria-pressed', 'true');
    title.textContent = entry.name;
    formula.textContent = entry.standsFor
      ? `${entry.formula}: stands in for ${entry.standsFor}, max error ${entry.maxError}`
      : entry.formula;
    springRow.hidden = entry.kind !== 'spring';
    if (entry.kind === 'cubic-bezier') {
      exact = undefined;
      exportBlock.hidden = true;
      store.set({ easing: fromText(entry.formula, entry.name) });
      return;
    }
    exportBlock.hidden = false;
    exact =
      entry.kind === 'spring'
        ? {
            name: entry.name,
            easing: easing?.easing ?? entry.easing,
            duration: round(easing?.duration ?? entry.duration ?? 1000, 0),
          }
        : { name: entry.name, easing: entry.easing };
    exportLinear();
    exportFit(entry.formula);
  }

  for (const entry of presetCatalog) {
    const [lo, hi] = range(entry.easing);
    const overshoots = lo < -1e-9 || hi > 1 + 1e-9;
    const item = h(
      'button',
      {
        type: 'button',
        class: `preset kind-${entry.kind}`,
        role: 'listitem',
        title: entry.formula,
        'aria-pressed': 'false',
        'data-name': entry.name,
        'data-testid': `preset-${entry.name}`,
      },
      thumbnail(entry.easing),
      h('span', { class: 'preset-label' }, entry.name),
    );
    if (overshoots) item.classList.add('overshoots');
    item.addEventListener('click', () => select(entry));
    grid.append(item);
  }

  accuracy.addEventListener('input', exportLinear);
  for (const input of Object.values(springInputs)) {
    input.addEventListener('change', () => {
      const entry = presetCatalog.find((e) => e.kind === 'spring');
      if (!entry) return;
      try {
        const sp = spring({
          mass: springInputs.mass.valueAsNumber,
          stiffness: springInputs.stiffness.valueAsNumber,
          damping: springInputs.damping.valueAsNumber,
        });
        springError.textContent = '';
        select(
          {
            ...entry,
            formula: `spring(): m = ${springInputs.mass.value}, k = ${springInputs.stiffness.value}, c = ${springInputs.damping.value} (ζ = ${round(sp.dampingRatio, 3)}, ${sp.regime}), settles in ${round(sp.duration, 0)} ms`,
          },
          sp,
        );
      } catch (e) {
        springError.textContent = e instanceof Error ? e.message : String(e);
      }
    });
  }
  exportBlock.hidden = true;
  title.textContent = 'Pick a preset';
  return panel;
}
