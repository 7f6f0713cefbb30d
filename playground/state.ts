/**
 * The playground's one piece of shared state: the current easing (and the preview duration).
 * Every panel reads it and may replace it; subscribers are told after each change.
 */
import type { BeforeFlagEasingFunction } from 'casteljau/easing';
import { cubicBezier, parseEasing, serializeEasing } from 'casteljau/easing';

/** The two control points of a cubic-bezier easing (the ends are (0, 0) and (1, 1)). */
export interface Handles {
  readonly x1: number;
  readonly y1: number;
  readonly x2: number;
  readonly y2: number;
}

export interface EasingState {
  /** The canonical CSS text (`serializeEasing`), which the browser box runs. */
  readonly text: string;
  /** The easing the casteljau box runs: `parseEasing(text)`. */
  readonly easing: BeforeFlagEasingFunction;
  /** The handles when the easing is a cubic-bezier (the keywords `ease…` and `linear` included). */
  readonly handles: Handles | undefined;
  /** What loaded it, shown as a caption: `editor`, `paste`, or a preset's name. */
  readonly origin: string;
}

export interface AppState {
  readonly easing: EasingState;
  /** Preview duration in ms. */
  readonly duration: number;
}

const KEYWORD_HANDLES: Readonly<Record<string, Handles>> = {
  linear: { x1: 0, y1: 0, x2: 1, y2: 1 },
  ease: { x1: 0.25, y1: 0.1, x2: 0.25, y2: 1 },
  'ease-in': { x1: 0.42, y1: 0, x2: 1, y2: 1 },
  'ease-out': { x1: 0, y1: 0, x2: 0.58, y2: 1 },
  'ease-in-out': { x1: 0.42, y1: 0, x2: 0.58, y2: 1 },
};

/** The handles of a serialized easing, when it is a cubic-bezier or one of its keywords. */
export function handlesOf(text: string): Handles | undefined {
  const keyword = KEYWORD_HANDLES[text];
  if (keyword) return keyword;
  const m = /^cubic-bezier\(([^)]*)\)$/.exec(text);
  if (!m) return undefined;
  const [x1, y1, x2, y2] = m[1].split(',').map(Number);
  return { x1, y1, x2, y2 };
}

/** The state for a cubic-bezier with these handles. Throws RangeError for x outside [0, 1]. */
export function fromHandles(handles: Handles, origin = 'editor'): EasingState {
  const easing = cubicBezier(handles.x1, handles.y1, handles.x2, handles.y2);
  return { text: serializeEasing(easing), easing, handles, origin };
}

/**
 * The state for any CSS easing text; the text shown is its canonical form (`serializeEasing`),
 * or the text as given with `keepText` (a generated `linear()`, shorter than Chromium's form).
 * Throws the parser's SyntaxError for invalid text.
 */
export function fromText(text: string, origin = 'paste', keepText = false): EasingState {
  const parsed = parseEasing(text);
  const canonical = serializeEasing(parsed);
  return {
    text: keepText ? text.trim() : canonical,
    easing: parsed,
    handles: handlesOf(canonical),
    origin,
  };
}

type Listener = (state: AppState, previous: AppState) => void;

/** A minimal observable store. */
export class Store {
  private _state: AppState;
  private readonly _listeners: Listener[] = [];

  constructor(initial: AppState) {
    this._state = initial;
  }

  get state(): AppState {
    return this._state;
  }

  set(patch: Partial<AppState>): void {
    const previous = this._state;
    this._state = { ...previous, ...patch };
    for (const listener of this._listeners) listener(this._state, previous);
  }

  subscribe(listener: Listener): void {
    this._listeners.push(listener);
  }
}
