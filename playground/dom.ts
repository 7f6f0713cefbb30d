/** Tiny DOM helpers: build HTML and SVG elements from attribute records. */

type Attrs = Readonly<Record<string, string | number | boolean | undefined>>;

const SVG_NS = 'http://www.w3.org/2000/svg';

function setAll(el: Element, attrs: Attrs): void {
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    el.setAttribute(name, value === true ? '' : String(value));
  }
}

/** An HTML element with attributes and children (strings become text nodes). */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  setAll(el, attrs);
  el.append(...children);
  return el;
}

/** An SVG element with attributes and children. */
export function s<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: Node[]
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  setAll(el, attrs);
  el.append(...children);
  return el;
}

/** Sets attributes on an existing element (for per-frame updates). */
export function attr(el: Element, attrs: Attrs): void {
  setAll(el, attrs);
}

/** A labelled control: `<label>text <control></label>`. */
export function labelled(text: string, control: HTMLElement, title?: string): HTMLLabelElement {
  return h('label', { class: 'field', title }, h('span', {}, text), control);
}

/** Rounds for display and for CSS text: at most `digits` decimals, no trailing zeros. */
export function round(value: number, digits = 3): number {
  const f = 10 ** digits;
  const r = Math.round(value * f) / f;
  return Object.is(r, -0) ? 0 : r;
}

/** The current animation-frame time (ms) on the document timeline. */
export function frameTime(): number {
  const t = document.timeline.currentTime;
  return typeof t === 'number' ? t : performance.now();
}

/** Samples f on [0, 1] at n + 1 points as an SVG polyline path through `map`. */
export function samplePath(
  f: (x: number) => number,
  n: number,
  map: (x: number, y: number) => readonly [number, number],
): string {
  let d = '';
  for (let i = 0; i <= n; i++) {
    const x = i / n;
    const [px, py] = map(x, f(x));
    d += `${i === 0 ? 'M' : 'L'}${px.toFixed(2)},${py.toFixed(2)}`;
  }
  return d;
}
