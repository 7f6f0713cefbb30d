/**
 * The timing panel: every Web Animations timing member plus the playback rate. A bar shows the
 * phases (before, active, after), the iterations and the current time; the progress drawn over
 * it and the readout are `computeTiming` (casteljau/timing) at each local time. A box moved by
 * casteljau (on the Scheduler) runs beside one moved by `element.animate` with the same timing.
 */
import { animate } from 'casteljau/dom';
import type { EffectTiming, FillMode, NormalizedTiming, PlaybackDirection } from 'casteljau/timing';
import { computeTiming, createComputedTiming, normalizeTiming } from 'casteljau/timing';
import type { Scheduler, Tween } from 'casteljau/tween';
import { attr, frameTime, h, labelled, round, s } from './dom';
import type { Store } from './state';

const DISTANCE = 240;
const BAR_W = 360;
const BAR_H = 120;
const BAR_TOP = 18;
const BAR_BOTTOM = 96;
/** Iterations drawn when there are infinitely many. */
const SHOWN_ITERATIONS = 4;

interface Inputs {
  readonly delay: HTMLInputElement;
  readonly endDelay: HTMLInputElement;
  readonly duration: HTMLInputElement;
  readonly iterations: HTMLInputElement;
  readonly iterationStart: HTMLInputElement;
  readonly playbackRate: HTMLInputElement;
  readonly direction: HTMLSelectElement;
  readonly fill: HTMLSelectElement;
}

function select(name: string, options: readonly string[], value: string): HTMLSelectElement {
  const el = h('select', { 'data-testid': `timing-${name}`, 'aria-label': name });
  for (const option of options) el.append(h('option', { value: option }, option));
  el.value = value;
  return el;
}

export function timingPanel(store: Store, scheduler: Scheduler): HTMLElement {
  const text = (name: string, value: string) =>
    h('input', {
      type: 'text',
      inputmode: 'decimal',
      value,
      size: 7,
      'aria-label': name,
      'data-testid': `timing-${name}`,
    });
  const inputs: Inputs = {
    delay: text('delay', '200'),
    endDelay: text('endDelay', '200'),
    duration: text('duration', '800'),
    iterations: text('iterations', '2'),
    iterationStart: text('iterationStart', '0'),
    playbackRate: text('playbackRate', '1'),
    direction: select(
      'direction',
      ['normal', 'reverse', 'alternate', 'alternate-reverse'],
      'alternate',
    ),
    fill: select('fill', ['none', 'forwards', 'backwards', 'both', 'auto'], 'both'),
  };
  const ourBox = h('div', { class: 'box ours', 'data-testid': 'timing-casteljau' });
  const waBox = h('div', { class: 'box css', 'data-testid': 'timing-waapi' });
  const play = h('button', { type: 'button', 'data-testid': 'timing-play' }, 'Play');
  const scrub = h('input', {
    type: 'range',
    step: 'any',
    'aria-label': 'local time (ms)',
    'data-testid': 'timing-scrub',
  });
  const readout = h('output', { class: 'readout mono', 'data-testid': 'timing-readout' });
  const error = h('p', { class: 'error', role: 'alert', 'data-testid': 'timing-error' });
  const phases = s('g');
  const progressPath = s('path', { class: 'curve' });
  const marker = s('line', {
    class: 'now',
    y1: 4,
    y2: BAR_BOTTOM + 6,
    'data-testid': 'timing-marker',
  });
  const bar = s(
    'svg',
    {
      class: 'timing-bar',
      viewBox: `0 0 ${BAR_W} ${BAR_H}`,
      width: BAR_W,
      height: BAR_H,
      'data-testid': 'timing-bar',
    },
    phases,
    progressPath,
    marker,
  );

  const panel = h(
    'section',
    { class: 'panel timing', 'data-testid': 'timing' },
    h('h2', {}, 'Timing'),
    h(
      'div',
      { class: 'timing-fields' },
      labelled('delay', inputs.delay),
      labelled('endDelay', inputs.endDelay),
      labelled('duration', inputs.duration),
      labelled('iterations', inputs.iterations, 'a number ≥ 0, or Infinity'),
      labelled('iterationStart', inputs.iterationStart),
      labelled('playbackRate', inputs.playbackRate),
      labelled('direction', inputs.direction),
      labelled('fill', inputs.fill),
    ),
    error,
    bar,
    h('div', { class: 'controls' }, play, scrub),
    readout,
    h(
      'div',
      { class: 'tracks', style: `--distance: ${DISTANCE}px` },
      h('div', { class: 'track-label' }, 'casteljau (Scheduler, same timing, same easing)'),
      h('div', { class: 'track' }, ourBox),
      h('div', { class: 'track-label' }, 'element.animate (Web Animations)'),
      h('div', { class: 'track' }, waBox),
    ),
  );

  let timing: NormalizedTiming | undefined;
  let input: EffectTiming | undefined;
  let rate = 1;
  let lo = 0;
  let hi = 1;
  let tween: Tween | undefined;
  let wa: Animation | undefined;
  let loop = 0;
  const out = createComputedTiming();
  const bx = (t: number) => 8 + ((t - lo) / (hi - lo)) * (BAR_W - 16);

  function read(): boolean {
    const num = (el: HTMLInputElement) => Number(el.value.trim());
    const next: EffectTiming = {
      delay: num(inputs.delay),
      endDelay: num(inputs.endDelay),
      duration: num(inputs.duration),
      iterations: num(inputs.iterations),
      iterationStart: num(inputs.iterationStart),
      direction: inputs.direction.value as PlaybackDirection,
      fill: inputs.fill.value as FillMode,
      easing: store.state.easing.text,
    };
    const r = num(inputs.playbackRate);
    try {
      if (!Number.isFinite(r))
        throw new RangeError(
          `playbackRate must be a finite number, got ${inputs.playbackRate.value}`,
        );
      timing = normalizeTiming(next);
      input = next;
      rate = r;
      error.textContent = '';
      return true;
    } catch (e) {
      error.textContent = e instanceof Error ? e.message : String(e);
      return false;
    }
  }

  function drawBar(t: NormalizedTiming): void {
    const finite = Number.isFinite(t.activeDuration);
    const active = finite ? t.activeDuration : SHOWN_ITERATIONS * t.duration;
    lo = Math.min(0, t.delay);
    hi = Math.max(t.delay + active + (finite ? t.endDelay : 0), t.delay + active, lo + 1);
    phases.replaceChildren();
    const rect = (a: number, b: number, cls: string, label?: string) => {
      const x = bx(Math.max(lo, a));
      const w = Math.max(0, bx(Math.min(hi, b)) - x);
      phases.append(
        s('rect', { x, y: BAR_TOP, width: w, height: BAR_BOTTOM - BAR_TOP, class: cls }),
      );
      if (label && w > 14) {
        phases.append(
          s(
            'text',
            { x: x + w / 2, y: 12, 'text-anchor': 'middle', class: 'label' },
            document.createTextNode(label),
          ),
        );
      }
    };
    const fillsBackwards = t.fill === 'backwards' || t.fill === 'both';
    const fillsForwards = t.fill === 'forwards' || t.fill === 'both';
    rect(lo, t.delay, fillsBackwards ? 'phase before filled' : 'phase before', 'before');
    // Iterations: iteration k covers active time [(k − iterationStart)·d, (k + 1 − iterationStart)·d].
    if (t.duration > 0) {
      const first = Math.floor(t.iterationStart);
      const last = t.iterationStart + (finite ? t.iterations : SHOWN_ITERATIONS);
      for (let k = first; k < last && k < first + 200; k++) {
        const a = Math.max(0, (k - t.iterationStart) * t.duration);
        const b = Math.min(active, (k + 1 - t.iterationStart) * t.duration);
        if (b > a) rect(t.delay + a, t.delay + b, `phase active it${k % 2}`, `#${k}`);
      }
    } else {
      rect(t.delay, t.delay + active, 'phase active it0', 'active');
    }
    if (finite)
      rect(t.delay + active, hi, fillsForwards ? 'phase after filled' : 'phase after', 'after');
    else rect(t.delay + active, hi, 'phase more', '… ∞');
    phases.append(
      s('line', { x1: bx(lo), x2: bx(hi), y1: BAR_BOTTOM, y2: BAR_BOTTOM, class: 'axis' }),
      s(
        'text',
        { x: bx(lo), y: BAR_H - 4, class: 'label' },
        document.createTextNode(`${round(lo, 1)} ms`),
      ),
      s(
        'text',
        { x: bx(hi), y: BAR_H - 4, 'text-anchor': 'end', class: 'label' },
        document.createTextNode(finite ? `${round(hi, 1)} ms` : '∞'),
      ),
    );
    // Transformed progress over the bar, from computeTiming at 600 local times (gaps: no effect).
    let minP = 0;
    let maxP = 1;
    const samples: (number | null)[] = [];
    for (let i = 0; i <= 600; i++) {
      const p = computeTiming(t, lo + ((hi - lo) * i) / 600, { playbackRate: rate }, out).progress;
      samples.push(p);
      if (p !== null) {
        minP = Math.min(minP, p);
        maxP = Math.max(maxP, p);
      }
    }
    let d = '';
    let pen = false;
    samples.forEach((p, i) => {
      if (p === null) {
        pen = false;
        return;
      }
      const x = bx(lo + ((hi - lo) * i) / 600);
      const y = BAR_BOTTOM - 4 - ((p - minP) / (maxP - minP)) * (BAR_BOTTOM - BAR_TOP - 8);
      d += `${pen ? 'L' : 'M'}${x.toFixed(2)},${y.toFixed(2)}`;
      pen = true;
    });
    attr(progressPath, { d });
    attr(scrub, { min: lo, max: hi });
  }

  function show(localTime: number): void {
    if (!timing) return;
    const x = bx(Math.min(hi, Math.max(lo, localTime)));
    attr(marker, { x1: x, x2: x });
    if (document.activeElement !== scrub) scrub.value = String(localTime);
    const c = computeTiming(timing, localTime, { playbackRate: rate }, out);
    readout.textContent =
      `local time ${localTime.toFixed(1)} ms · phase ${c.phase} · iteration ${c.currentIteration ?? '–'} · ` +
      `progress ${c.progress === null ? 'null' : round(c.progress, 4)}`;
  }

  function stopLoop(): void {
    cancelAnimationFrame(loop);
    loop = 0;
    play.textContent = 'Play';
  }

  function frame(): void {
    if (!tween || !wa) return;
    show(tween.currentTime ?? 0);
    // The Web Animation leads (the tween waits for its start time): run while it runs.
    if (wa.playState === 'running' || wa.pending) loop = requestAnimationFrame(frame);
    else stopLoop();
  }

  /** Rebuilds both animations at local time `at`, held or playing. */
  function build(at: number, run: boolean): void {
    tween?.cancel();
    wa?.cancel();
    stopLoop();
    if (!read() || !timing || !input) return;
    drawBar(timing);
    const { easing, ...rest } = input;
    tween = animate(
      ourBox,
      { x: [0, DISTANCE] },
      { ...rest, easing: store.state.easing.easing, playbackRate: rate, scheduler },
    );
    const webTiming: KeyframeAnimationOptions = { ...rest, easing: store.state.easing.text };
    wa = waBox.animate(
      [{ transform: 'translateX(0px)' }, { transform: `translateX(${DISTANCE}px)` }],
      webTiming,
    );
    wa.playbackRate = rate;
    // Both held at `at`; playing, the tween follows the Web Animation's start time once it is
    // ready (the scheduler's clock is the document timeline, the Web Animation's timeline).
    tween.pause();
    tween.currentTime = at;
    if (!run) wa.pause();
    wa.currentTime = at;
    scheduler.tick(frameTime());
    show(at);
    if (!run) return;
    play.textContent = 'Pause';
    loop = requestAnimationFrame(frame);
    const ours = tween;
    const theirs = wa;
    theirs.ready.then(
      () => {
        if (ours !== tween) return;
        const start = theirs.startTime;
        if (typeof start === 'number') ours.startTime = start;
        else ours.play();
      },
      () => {
        // Cancelled before it started: a newer build replaced it.
      },
    );
  }

  play.addEventListener('click', () => {
    if (loop) {
      build(tween?.currentTime ?? 0, false);
      return;
    }
    if (!timing) return;
    // From the start (the end when the rate is negative), as play() does at a finished end.
    const current = tween?.currentTime ?? lo;
    const atEnd = rate >= 0 ? current >= timing.endTime : current <= 0;
    build(atEnd ? (rate >= 0 ? 0 : timing.endTime) : current, true);
  });
  scrub.addEventListener('input', () => {
    const t = scrub.valueAsNumber;
    if (loop || !tween || !wa || wa.playState !== 'paused') {
      build(t, false);
      return;
    }
    // Both are held: seek them (no rebuild), and write casteljau's value now.
    tween.currentTime = t;
    wa.currentTime = t;
    scheduler.tick(frameTime());
    show(t);
  });
  for (const el of Object.values(inputs)) {
    el.addEventListener('change', () => build(0, false));
  }
  store.subscribe((state, previous) => {
    if (state.easing !== previous.easing) build(tween?.currentTime ?? 0, false);
  });
  queueMicrotask(() => build(0, false));
  return panel;
}
