/**
 * The preview: a box moved by casteljau (the DOM target of the tween runtime, on a Scheduler
 * whose clock is requestAnimationFrame) beside a box moved by the browser's own CSS
 * transition, with the same duration and easing; a play button, a scrubber, and the easing
 * and slope (velocity) curves with the current point marked.
 *
 * Scrubbing holds both at the same time t: the CSS transition's Animation object
 * (`getAnimations()[0]`, a CSSTransition) is paused with `currentTime = t`, so the browser
 * computes its value the way it does in any frame; the casteljau tween is paused with
 * `currentTime = t` and the scheduler is ticked at once, so it writes that time's value now.
 * Playing, the tween takes the transition's `startTime` once the transition is ready (both are
 * on the document timeline, which is also the scheduler's clock), so the two run frame for frame.
 */
import { animate } from 'casteljau/dom';
import { easingDerivative } from 'casteljau/easing';
import type { Scheduler, Tween } from 'casteljau/tween';
import { attr, frameTime, h, labelled, round, s, samplePath } from './dom';
import type { Store } from './state';

/** How far the boxes travel (px). */
const DISTANCE = 300;
const GRAPH_W = 180;
const GRAPH_H = 140;
const PAD = 14;

interface MiniGraph {
  readonly svg: SVGSVGElement;
  draw(f: (x: number) => number): void;
  mark(x: number): void;
}

/** A small plot of f on [0, 1] whose y range follows f's finite values (capped at ±12). */
function miniGraph(testid: string, title: string): MiniGraph {
  const path = s('path', { class: 'curve' });
  const zero = s('line', { class: 'axis' });
  const one = s('line', { class: 'axis faint' });
  const dot = s('circle', { class: 'marker', r: 5 });
  const lo = s('text', { class: 'label', x: 2, y: GRAPH_H - 2 });
  const hi = s('text', { class: 'label', x: 2, y: 10 });
  const svg = s(
    'svg',
    {
      class: 'mini-graph',
      viewBox: `0 0 ${GRAPH_W} ${GRAPH_H}`,
      width: GRAPH_W,
      height: GRAPH_H,
      'data-testid': testid,
    },
    s('title', {}, document.createTextNode(title)),
    zero,
    one,
    path,
    dot,
    lo,
    hi,
  );
  let f: (x: number) => number = (x) => x;
  let min = 0;
  let max = 1;
  const px = (x: number) => PAD + x * (GRAPH_W - 2 * PAD);
  const py = (y: number) => {
    const c = Math.min(max, Math.max(min, Number.isFinite(y) ? y : y > 0 ? max : min));
    return GRAPH_H - PAD - ((c - min) / (max - min)) * (GRAPH_H - 2 * PAD);
  };
  return {
    svg,
    draw(next) {
      f = next;
      min = 0;
      max = 1;
      for (let i = 0; i <= 400; i++) {
        const y = f(i / 400);
        if (Number.isFinite(y)) {
          min = Math.min(min, Math.max(-12, y));
          max = Math.max(max, Math.min(12, y));
        }
      }
      attr(path, { d: samplePath(f, 400, (x, y) => [px(x), py(y)]) });
      attr(zero, { x1: px(0), x2: px(1), y1: py(0), y2: py(0) });
      attr(one, { x1: px(0), x2: px(1), y1: py(1), y2: py(1) });
      lo.textContent = String(round(min, 2));
      hi.textContent = String(round(max, 2));
    },
    mark(x) {
      attr(dot, { cx: px(x), cy: py(f(x)) });
    },
  };
}

export function preview(store: Store, scheduler: Scheduler): HTMLElement {
  const ourBox = h('div', { class: 'box ours', 'data-testid': 'preview-casteljau' });
  const cssBox = h('div', { class: 'box css', 'data-testid': 'preview-css' });
  const play = h('button', { type: 'button', 'data-testid': 'preview-play' }, 'Play');
  const scrub = h('input', {
    type: 'range',
    min: 0,
    max: 1,
    step: 'any',
    value: 0,
    'aria-label': 'time (fraction of the duration)',
    'data-testid': 'preview-scrub',
  });
  const duration = h('input', {
    type: 'number',
    min: 1,
    step: 50,
    value: store.state.duration,
    'data-testid': 'preview-duration',
  });
  const readout = h('output', { class: 'readout', 'data-testid': 'preview-time' });
  const easingGraph = miniGraph('preview-easing', 'easing: progress against time');
  const slopeGraph = miniGraph('preview-slope', 'slope: d(progress)/d(time fraction)');

  const panel = h(
    'section',
    { class: 'panel preview', 'data-testid': 'preview' },
    h('h2', {}, 'Preview'),
    h(
      'div',
      { class: 'tracks', style: `--distance: ${DISTANCE}px` },
      h('div', { class: 'track-label' }, 'casteljau: tween runtime on requestAnimationFrame'),
      h('div', { class: 'track' }, ourBox),
      h('div', { class: 'track-label' }, "the browser's own CSS transition"),
      h('div', { class: 'track' }, cssBox),
    ),
    h('div', { class: 'controls' }, play, scrub, labelled('duration (ms)', duration), readout),
    h(
      'div',
      { class: 'graphs' },
      h('figure', {}, easingGraph.svg, h('figcaption', {}, 'easing')),
      h('figure', {}, slopeGraph.svg, h('figcaption', {}, 'slope (velocity)')),
    ),
  );

  let tween: Tween | undefined;
  let css: Animation | undefined;
  let playing = false;
  /** The time shown, in ms from the start. */
  let time = 0;

  function show(t: number): void {
    time = t;
    const d = store.state.duration;
    const x = Math.min(1, Math.max(0, t / d));
    if (document.activeElement !== scrub) scrub.value = String(x);
    easingGraph.mark(x);
    slopeGraph.mark(x);
    readout.textContent = `${t.toFixed(1)} ms · progress ${round(store.state.easing.easing(x), 4)}`;
  }

  /** Starts the CSS transition from 0 to DISTANCE (any running one is replaced). */
  function startTransition(d: number, text: string): Animation | undefined {
    cssBox.style.transition = 'none';
    cssBox.style.transform = 'translateX(0px)';
    cssBox.getBoundingClientRect(); // the before-change style
    cssBox.style.transition = `transform ${d}ms ${text}`;
    cssBox.style.transform = `translateX(${DISTANCE}px)`;
    return cssBox.getAnimations()[0];
  }

  /** Rebuilds both animations at time `at`, playing or held. */
  function build(at: number, run: boolean): void {
    const { duration: d, easing } = store.state;
    tween?.cancel();
    css?.cancel();
    css = startTransition(d, easing.text);
    tween = animate(
      ourBox,
      { x: [0, DISTANCE] },
      {
        duration: d,
        easing: easing.easing,
        fill: 'both',
        scheduler,
        onUpdate: (t) => show(t.currentTime ?? 0),
        onComplete: () => setPlaying(false),
      },
    );
    // Held at `at` until the CSS transition has started; then the tween takes the
    // transition's start time, so both count the same document-timeline time from then on.
    tween.pause();
    tween.currentTime = at;
    if (css) {
      if (!run) css.pause();
      css.currentTime = at;
    }
    scheduler.tick(frameTime());
    show(at);
    if (!run) return;
    const ours = tween;
    const theirs = css;
    if (!theirs) {
      ours.play();
      return;
    }
    theirs.ready.then(
      () => {
        const start = theirs.startTime;
        if (ours !== tween || ours.playState === 'idle') return;
        if (typeof start === 'number') ours.startTime = start;
        else ours.play();
      },
      () => {
        // Cancelled before it started (a newer build replaced it): nothing to follow.
      },
    );
  }

  function setPlaying(on: boolean): void {
    playing = on;
    play.textContent = on ? 'Pause' : 'Play';
  }

  /** Holds both boxes at time t (ms). */
  function seek(t: number): void {
    if (playing || !tween || !css || css.playState === 'finished' || css.playState === 'idle') {
      setPlaying(false);
      build(t, false);
      return;
    }
    css.currentTime = t;
    tween.currentTime = t;
    scheduler.tick(frameTime());
    show(t);
  }

  play.addEventListener('click', () => {
    if (playing) {
      setPlaying(false);
      build(time, false);
      return;
    }
    setPlaying(true);
    build(time >= store.state.duration ? 0 : time, true);
  });
  scrub.addEventListener('input', () => seek(scrub.valueAsNumber * store.state.duration));
  duration.addEventListener('change', () => {
    const d = duration.valueAsNumber;
    if (Number.isFinite(d) && d > 0) store.set({ duration: d });
    else duration.value = String(store.state.duration);
  });

  function redrawGraphs(): void {
    const f = store.state.easing.easing;
    easingGraph.draw(f);
    slopeGraph.draw(easingDerivative(f));
  }

  store.subscribe((state, previous) => {
    if (state.easing === previous.easing && state.duration === previous.duration) return;
    if (state.duration !== previous.duration) duration.value = String(state.duration);
    redrawGraphs();
    build(Math.min(time, state.duration), playing);
  });
  redrawGraphs();
  // Built once the panel is in the document (a CSS transition needs computed style).
  queueMicrotask(() => build(0, false));
  return panel;
}
