/**
 * The code that runs inside the page: `installProbe` is passed to `page.evaluate` (so it must
 * stay self-contained) and defines `window.__probe`, whose methods read Chromium's own easing
 * outputs, parse results and computed timings. Node-side wrappers below batch the calls.
 */
import { blankDocument } from './launch.mjs';

/** Runs in the page. Defines window.__probe. */
export function installProbe(durationMs) {
  const D = durationMs;
  const el = document.getElementById('target');
  for (const name of ['--v', '--w']) {
    try {
      CSS.registerProperty({ name, syntax: '<number>', inherits: false, initialValue: '0' });
    } catch {
      // already registered
    }
  }
  const KF = [{ opacity: 0 }, { opacity: 1 }];
  const progressOf = (a) => a.effect.getComputedTiming().progress;
  const make = (easing, timing) => {
    try {
      const a = el.animate(KF, { ...timing, easing });
      a.pause();
      return a;
    } catch {
      return null;
    }
  };
  const run = (easing, timing, inputs, setup) => {
    const a = make(easing, timing);
    if (!a) return null;
    const id = make('linear', timing);
    const ins = [];
    const outs = [];
    for (const x of inputs) {
      setup(a, x);
      setup(id, x);
      ins.push(progressOf(id));
      outs.push(progressOf(a));
    }
    a.cancel();
    id.cancel();
    return { inputs: ins, outputs: outs };
  };
  window.__probe = {
    /** Active phase: duration D, currentTime x·D. Identity animation gives the input Chromium used. */
    progress: (easing, inputs) =>
      run(easing, { duration: D, fill: 'both' }, inputs, (a, x) => {
        a.currentTime = x * D;
      }),
    /** Before phase going forwards (before flag set): delay D, fill backwards, iterationStart x, time 0. */
    before: (easing, inputs) =>
      run(easing, { duration: D, delay: D, fill: 'backwards' }, inputs, (a, x) => {
        a.effect.updateTiming({ iterationStart: x });
        a.currentTime = 0;
      }),
    /**
     * After phase in a reverse-direction iteration (before flag set, since the current direction
     * is backwards): direction reverse, iterations 1 − x, fill forwards, time 2D, so the directed
     * progress is 1 − (1 − x). A negative playback rate does not set the flag (see docs/fixtures.md).
     */
    beforeAfterPhase: (easing, inputs) =>
      run(easing, { duration: D, fill: 'forwards', direction: 'reverse' }, inputs, (a, x) => {
        a.effect.updateTiming({ iterations: 1 - x });
        a.currentTime = 2 * D;
      }),
    /** After phase at playbackRate −1 (normal direction): iterations x, fill forwards, time 2D. */
    afterPhaseNegativeRate: (easing, inputs) =>
      run(easing, { duration: D, fill: 'forwards' }, inputs, (a, x) => {
        a.playbackRate = -1;
        a.effect.updateTiming({ iterations: x });
        a.currentTime = 2 * D;
      }),
    /**
     * Keyframe easing on a registered <number> property: effect easing linear(lo, lo + span)
     * maps effect progress p to segment progress lo + span·p exactly (span a power of two), so
     * the keyframe easing sees inputs outside [0, 1]. The identity runs on --w.
     */
    custom: (easing, inputs, span) => {
      const lo = 0.5 - span / 2;
      const timing = { duration: D, fill: 'both', easing: `linear(${lo}, ${lo + span})` };
      let a;
      try {
        a = el.animate([{ '--v': 0, easing }, { '--v': 1 }], timing);
      } catch {
        return null;
      }
      const id = el.animate([{ '--w': 0 }, { '--w': 1 }], timing);
      a.pause();
      id.pause();
      const ins = [];
      const outs = [];
      for (const x of inputs) {
        const t = ((x - lo) / span) * D;
        a.currentTime = t;
        id.currentTime = t;
        const map = el.computedStyleMap();
        ins.push(map.get('--w').value);
        outs.push(map.get('--v').value);
      }
      a.cancel();
      id.cancel();
      return { inputs: ins, outputs: outs };
    },
    /**
     * How many of `times` survive the currentTime round trip exactly, and how many give a linear
     * progress equal to the JS value time / duration computed in milliseconds.
     */
    exactness: (times, duration) => {
      const a = el.animate(KF, { duration, fill: 'both' });
      a.pause();
      let readBack = 0;
      let progress = 0;
      for (const t of times) {
        a.currentTime = t;
        if (a.currentTime === t) readBack++;
        if (a.effect.getComputedTiming().progress === t / duration) progress++;
      }
      a.cancel();
      return { readBack, progress, of: times.length };
    },
    /** effect.getTiming().easing after el.animate(..., { easing: text }), or null when it throws. */
    parse: (text) => {
      try {
        const a = el.animate(KF, { duration: 1000, easing: text });
        const s = a.effect.getTiming().easing;
        a.cancel();
        return s;
      } catch {
        return null;
      }
    },
    /** null when el.animate(keyframes, timing) accepts the timing, else the error's name and message. */
    validate: (timing) => {
      try {
        el.animate(KF, timing).cancel();
        return null;
      } catch (e) {
        return { name: e.name, message: e.message };
      }
    },
    /** getComputedTiming() of a paused animation at each local time, after setting the playback rate. */
    timing: (timing, playbackRate, times) => {
      let a;
      try {
        a = el.animate(KF, timing);
      } catch (e) {
        return { error: String(e) };
      }
      a.pause();
      a.playbackRate = playbackRate;
      const samples = [];
      for (const time of times) {
        // null: cancel, which leaves the animation without a current time (always the last sample).
        if (time === null) a.cancel();
        else a.currentTime = time;
        const c = a.effect.getComputedTiming();
        samples.push({
          time,
          activeDuration: c.activeDuration,
          endTime: c.endTime,
          localTime: c.localTime,
          progress: c.progress,
          currentIteration: c.currentIteration,
        });
      }
      a.cancel();
      return { samples };
    },
  };
}

/** Opens a page with the blank document and the probe installed. */
export async function openProbePage(browser, durationMs) {
  const page = await browser.newPage();
  await page.setContent(blankDocument);
  await page.evaluate(installProbe, durationMs);
  return page;
}

/**
 * Runs a batch of probe calls in one round trip. `calls` is an array of [method, ...args];
 * the result is the array of their results.
 */
export function probeBatch(page, calls) {
  return page.evaluate((cs) => cs.map(([m, ...args]) => window.__probe[m](...args)), calls);
}
