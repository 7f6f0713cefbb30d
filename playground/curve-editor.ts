/**
 * The cubic-bezier editor: the graph with two draggable handles (mouse, touch and pen through
 * pointer events; arrow keys, finer under Shift), numeric inputs, the live CSS text with a copy
 * button, and a field that loads any pasted CSS easing or shows the parser's message in place.
 */
import { attr, h, labelled, round, s, samplePath } from './dom';
import { type EasingState, fromHandles, fromText, type Handles, type Store } from './state';

const WIDTH = 340;
const HEIGHT = 420;
const LEFT = 50;
const PLOT_W = 260;
const TOP = 20;
const PLOT_H = 380;
/** Keyboard steps in curve units. */
const STEP = 0.01;
const FINE_STEP = 0.001;

type HandleIndex = 1 | 2;

interface View {
  /** Lowest and highest y shown. */
  lo: number;
  hi: number;
}

/** The visible y range: [-0.25, 1.25] widened to hold the handles and the curve's extremes. */
function viewFor(state: EasingState): View {
  let lo = -0.25;
  let hi = 1.25;
  const hs = state.handles;
  const ys: number[] = hs ? [hs.y1, hs.y2] : [];
  for (let i = 0; i <= 100; i++) ys.push(state.easing(i / 100));
  for (const y of ys) {
    if (Number.isFinite(y)) {
      lo = Math.min(lo, y - 0.1);
      hi = Math.max(hi, y + 0.1);
    }
  }
  return { lo, hi };
}

export function curveEditor(store: Store): HTMLElement {
  let view = viewFor(store.state.easing);
  const px = (x: number) => LEFT + x * PLOT_W;
  const py = (y: number) => TOP + ((view.hi - y) / (view.hi - view.lo)) * PLOT_H;
  const ux = (sx: number) => (sx - LEFT) / PLOT_W;
  const uy = (sy: number) => view.hi - ((sy - TOP) / PLOT_H) * (view.hi - view.lo);

  const grid = s('g', { class: 'grid' });
  const curve = s('path', { class: 'curve', 'data-testid': 'editor-curve' });
  const arm1 = s('line', { class: 'arm' });
  const arm2 = s('line', { class: 'arm' });
  const handle = (i: HandleIndex) =>
    s('circle', {
      class: `handle handle-${i}`,
      r: 9,
      tabindex: 0,
      role: 'slider',
      'aria-label': `control point ${i}: arrows move it, Shift for a finer step`,
      'data-testid': `handle-${i}`,
    });
  const h1 = handle(1);
  const h2 = handle(2);
  const svg = s(
    'svg',
    {
      class: 'editor-graph',
      viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
      width: WIDTH,
      height: HEIGHT,
      'data-testid': 'editor-graph',
    },
    grid,
    arm1,
    arm2,
    curve,
    h1,
    h2,
  );

  const number = (name: string, min?: number, max?: number) =>
    h('input', { type: 'number', step: STEP, min, max, 'data-testid': name, 'aria-label': name });
  const inputs = {
    x1: number('x1', 0, 1),
    y1: number('y1'),
    x2: number('x2', 0, 1),
    y2: number('y2'),
  };
  const numbers = h(
    'div',
    { class: 'numbers' },
    labelled('x1', inputs.x1),
    labelled('y1', inputs.y1),
    labelled('x2', inputs.x2),
    labelled('y2', inputs.y2),
  );

  const cssText = h('code', { class: 'css-text', 'data-testid': 'css-text' });
  const copy = h('button', { type: 'button', 'data-testid': 'copy' }, 'Copy');
  const copied = h('span', { class: 'hint', 'aria-live': 'polite' });
  const origin = h('span', { class: 'hint', 'data-testid': 'easing-origin' });
  const paste = h('input', {
    type: 'text',
    class: 'paste',
    placeholder: 'paste any CSS easing: ease-in-out, steps(4, jump-both), linear(0, 0.5 20%, 1)…',
    spellcheck: 'false',
    'aria-label': 'CSS easing to load',
    'data-testid': 'easing-input',
  });
  const error = h('p', { class: 'error', role: 'alert', 'data-testid': 'easing-error' });

  const panel = h(
    'section',
    { class: 'panel editor', 'data-testid': 'curve-editor' },
    h('h2', {}, 'Curve'),
    svg,
    numbers,
    h('div', { class: 'css-row' }, cssText, copy, copied),
    origin,
    paste,
    error,
  );

  function drawGrid(): void {
    grid.replaceChildren();
    const line = (x1: number, y1: number, x2: number, y2: number, cls: string) =>
      s('line', { x1, y1, x2, y2, class: cls });
    const label = (x: number, y: number, text: string, anchor = 'end') =>
      s('text', { x, y, 'text-anchor': anchor, class: 'label' }, document.createTextNode(text));
    grid.append(
      s('rect', { x: px(0), y: py(1), width: PLOT_W, height: py(0) - py(1), class: 'unit' }),
      line(px(0), py(0), px(1), py(0), 'axis'),
      line(px(0), py(1), px(1), py(1), 'axis'),
      line(px(0), TOP, px(0), TOP + PLOT_H, 'axis'),
      line(px(1), TOP, px(1), TOP + PLOT_H, 'axis'),
      label(LEFT - 6, py(0) + 4, '0'),
      label(LEFT - 6, py(1) + 4, '1'),
      label(px(1), HEIGHT - 4, 'time →'),
      label(LEFT - 6, TOP + 10, `${round(view.hi, 2)}`),
      label(LEFT - 6, TOP + PLOT_H, `${round(view.lo, 2)}`),
    );
  }

  function draw(state: EasingState): void {
    const hs = state.handles;
    if (hs) {
      attr(curve, {
        d: `M${px(0)},${py(0)} C${px(hs.x1)},${py(hs.y1)} ${px(hs.x2)},${py(hs.y2)} ${px(1)},${py(1)}`,
      });
      attr(arm1, { x1: px(0), y1: py(0), x2: px(hs.x1), y2: py(hs.y1) });
      attr(arm2, { x1: px(1), y1: py(1), x2: px(hs.x2), y2: py(hs.y2) });
      attr(h1, { cx: px(hs.x1), cy: py(hs.y1), 'aria-valuetext': `${hs.x1}, ${hs.y1}` });
      attr(h2, { cx: px(hs.x2), cy: py(hs.y2), 'aria-valuetext': `${hs.x2}, ${hs.y2}` });
      for (const [name, value] of Object.entries(hs)) {
        const input = inputs[name as keyof Handles];
        if (document.activeElement !== input) input.value = String(value);
      }
    } else {
      // Steps, linear() and presets: drawn by sampling, with a point every 0.1 % of x.
      attr(curve, { d: samplePath(state.easing, 1000, (x, y) => [px(x), py(y)]) });
    }
    svg.classList.toggle('no-handles', !hs);
    for (const input of Object.values(inputs)) {
      input.disabled = !hs;
      if (!hs) input.value = '';
    }
    cssText.textContent = state.text;
    origin.textContent = `loaded from: ${state.origin}`;
  }

  function redraw(): void {
    view = viewFor(store.state.easing);
    drawGrid();
    draw(store.state.easing);
  }

  function setHandles(next: Handles): void {
    store.set({ easing: fromHandles(next) });
  }

  function moveHandle(i: HandleIndex, x: number, y: number): void {
    const hs = store.state.easing.handles;
    if (!hs) return;
    const cx = round(Math.min(1, Math.max(0, x)));
    const cy = round(y);
    setHandles(i === 1 ? { ...hs, x1: cx, y1: cy } : { ...hs, x2: cx, y2: cy });
  }

  // Dragging: the view is frozen while a handle is held, so the scale does not move under it.
  let dragging: HandleIndex | 0 = 0;
  const toSvg = (event: PointerEvent): [number, number] => {
    const m = svg.getScreenCTM();
    if (!m) return [0, 0];
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
    return [p.x, p.y];
  };
  for (const [el, i] of [
    [h1, 1],
    [h2, 2],
  ] as const) {
    el.addEventListener('pointerdown', (event) => {
      if (!store.state.easing.handles) return;
      event.preventDefault();
      el.setPointerCapture(event.pointerId);
      el.focus();
      dragging = i;
      svg.classList.add('dragging');
    });
    el.addEventListener('pointermove', (event) => {
      if (dragging !== i) return;
      const [sx, sy] = toSvg(event);
      moveHandle(i, ux(sx), uy(sy));
    });
    const release = () => {
      if (dragging !== i) return;
      dragging = 0;
      svg.classList.remove('dragging');
      redraw();
    };
    el.addEventListener('pointerup', release);
    el.addEventListener('pointercancel', release);
    el.addEventListener('keydown', (event) => {
      const hs = store.state.easing.handles;
      if (!hs) return;
      const step = event.shiftKey ? FINE_STEP : STEP;
      const dx = { ArrowLeft: -step, ArrowRight: step }[event.key] ?? 0;
      const dy = { ArrowDown: -step, ArrowUp: step }[event.key] ?? 0;
      if (dx === 0 && dy === 0) return;
      event.preventDefault();
      const x = i === 1 ? hs.x1 : hs.x2;
      const y = i === 1 ? hs.y1 : hs.y2;
      moveHandle(i, x + dx, y + dy);
    });
  }

  for (const [name, input] of Object.entries(inputs)) {
    input.addEventListener('input', () => {
      const hs = store.state.easing.handles;
      const value = input.valueAsNumber;
      if (!hs || !Number.isFinite(value)) return;
      const held = name.startsWith('x') ? Math.min(1, Math.max(0, value)) : value;
      setHandles({ ...hs, [name]: held });
    });
    input.addEventListener('change', redraw);
  }

  copy.addEventListener('click', () => {
    const text = store.state.easing.text;
    navigator.clipboard.writeText(text).then(
      () => {
        copied.textContent = 'copied';
      },
      () => {
        // No clipboard permission (an insecure origin, say): select the text for Ctrl+C.
        const range = document.createRange();
        range.selectNodeContents(cssText);
        getSelection()?.removeAllRanges();
        getSelection()?.addRange(range);
        copied.textContent = 'selected: press Ctrl+C';
      },
    );
  });

  paste.addEventListener('input', () => {
    const text = paste.value;
    if (text.trim() === '') {
      error.textContent = '';
      paste.removeAttribute('aria-invalid');
      return;
    }
    try {
      store.set({ easing: fromText(text) });
      error.textContent = '';
      paste.removeAttribute('aria-invalid');
    } catch (e) {
      error.textContent = e instanceof Error ? e.message : String(e);
      paste.setAttribute('aria-invalid', 'true');
    }
  });

  store.subscribe((state, previous) => {
    if (state.easing === previous.easing) return;
    copied.textContent = '';
    if (state.easing.origin !== 'paste' && document.activeElement !== paste) {
      paste.value = '';
      error.textContent = '';
      paste.removeAttribute('aria-invalid');
    }
    if (dragging) draw(state.easing);
    else redraw();
  });
  redraw();
  return panel;
}
