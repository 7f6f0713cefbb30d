/**
 * CSS `linear()`: a piecewise-linear easing through a list of stops (CSS Easing 2 §2.2).
 */
import { assertFinite, rangeError, typeError } from '../internal/assert';
import { compatMode } from './compat';
import type { LinearPoint } from './registry';
import { registerEasing } from './registry';
import type { CompatOptions, EasingFunction } from './types';

const FN = 'piecewiseLinear';

/**
 * One stop of `piecewiseLinear`: an output progress value and, optionally, one or two input
 * positions in progress units (0.5 means CSS `50%`). Two positions make the output hold between
 * them (CSS `linear(… 0.5 25% 75% …)`).
 */
export interface LinearStop {
  readonly output: number;
  readonly input?: number | undefined;
  readonly inputEnd?: number | undefined;
}

/** A stop with its positions in the unit of the caller (progress, or CSS percent). */
export interface RawStop {
  readonly output: number;
  readonly a: number | undefined;
  readonly b: number | undefined;
}

/** Percent points (Chromium's storage) of every linear easing built here, for serializeEasing. */
// biome-ignore lint/complexity/noBannedTypes: keys are easing functions
const percentPoints = new WeakMap<Function, readonly LinearPoint[]>();

/**
 * The spec's "create a linear easing function" fill-in, in the caller's unit (`end` is 1 for
 * progress, 100 for percent): each position is raised to the largest one so far, a second
 * position adds a point with the same output, a first stop without a position gets 0, a last one
 * max(end, largest), and every run of stops without a position is spread evenly between its
 * neighbours. The run arithmetic is Chromium's (`ConsumeLinear`): each filled input is
 * previous + (next known − previous) / (distance in points), evaluated left to right, so parsing
 * percentages reproduces Chromium's stored inputs bit for bit.
 */
function fillIn(stops: readonly RawStop[], end: number): LinearPoint[] {
  const inputs: number[] = [];
  const outputs: number[] = [];
  let largest = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < stops.length; i++) {
    const stop = stops[i] as RawStop;
    outputs.push(stop.output);
    if (stop.a !== undefined) {
      largest = Math.max(largest, stop.a);
      inputs.push(largest);
      if (stop.b !== undefined) {
        largest = Math.max(largest, stop.b);
        outputs.push(stop.output);
        inputs.push(largest);
      }
    } else if (i === 0) {
      largest = 0;
      inputs.push(0);
    } else if (i === stops.length - 1) {
      inputs.push(Math.max(end, largest));
    } else {
      inputs.push(Number.NaN);
    }
  }
  let upper = 0;
  for (let i = 1; i < inputs.length; i++) {
    if (Number.isNaN(inputs[i])) {
      if (i > upper) {
        upper = i + 1;
        while (Number.isNaN(inputs[upper])) upper++;
      }
      const previous = inputs[i - 1] as number;
      inputs[i] = previous + ((inputs[upper] as number) - previous) / (upper - (i - 1));
    }
  }
  return inputs.map((input, i) => ({ input, output: outputs[i] as number }));
}

/**
 * Index of point A for input x (spec "linear easing function output", steps 2 and 3): the last
 * point whose input is ≤ x (found as Chromium does, by upper bound of `100·x < input` on the
 * percent inputs), or 0, stepped back by one when it is the last point.
 */
function segment(percent: readonly number[], x: number): number {
  let lo = 0;
  let hi = percent.length;
  const px = 100 * x;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (px < (percent[mid] as number)) hi = mid;
    else lo = mid + 1;
  }
  return Math.max(lo === percent.length ? lo - 2 : lo - 1, 0);
}

/**
 * Builds the easing, its derivative and the registration from filled-in points. Both modes pick
 * the segment as Chromium does, on the percent inputs (`100·x < input`), so every jump of a
 * `linear()` (two points at one input) falls exactly where Chrome puts it; they differ only in
 * the interpolation inside the segment.
 */
function build(
  progress: readonly LinearPoint[],
  percent: readonly LinearPoint[],
  compat: 'chromium' | undefined,
): EasingFunction {
  const chromium = compat === 'chromium';
  // Plain arrays (V8 keeps them as unboxed doubles): Float64Array.from with a map function
  // takes the generic iterator path and an ArrayBuffer each, ≈ 60 % of a construction.
  const out = progress.map((p) => p.output);
  const fin = progress.map((p) => p.input);
  const pin = percent.map((p) => p.input);
  /** Whether segment a has no width: its output is then point B's, its slope 0. */
  const flat = (a: number): boolean =>
    pin[a] === pin[a + 1] || (!chromium && fin[a] === fin[a + 1]);
  /** The width of segment a: Chromium divides its percent inputs by 100 per call. */
  const width = (a: number): number =>
    chromium
      ? ((pin[a + 1] as number) - (pin[a] as number)) / 100
      : (fin[a + 1] as number) - (fin[a] as number);
  const easing = (x: number): number => {
    const a = segment(pin, x);
    const oa = out[a] as number;
    const ob = out[a + 1] as number;
    if (flat(a)) return ob;
    if (chromium) return oa + ((x - (pin[a] as number) / 100) / width(a)) * (ob - oa);
    const t = (x - (fin[a] as number)) / width(a);
    const d = ob - oa;
    // From the nearer end: exact at both points, exact on flat segments and extensions.
    // Outputs near ±MAX_VALUE can overflow d; the weighted form stays finite inside.
    if (!Number.isFinite(d)) return oa * (1 - t) + ob * t;
    return t <= 0.5 ? oa + t * d : ob - (1 - t) * d;
  };
  const slope = (x: number): number => {
    const a = segment(pin, x);
    return flat(a) ? 0 : ((out[a + 1] as number) - (out[a] as number)) / width(a);
  };
  // Keep the percent points only where input·100 would not reproduce them (parsed CSS).
  if (percent.some((p, k) => p.input !== (progress[k] as LinearPoint).input * 100)) {
    percentPoints.set(easing, percent);
  }
  return registerEasing(easing, { type: 'linear-function', points: progress }, slope);
}

/**
 * A piecewise-linear easing: CSS `linear()` with the stops given as data.
 *
 * Each stop is a bare output number, or `{ output, input?, inputEnd? }` with the positions in
 * progress units (`input: 0.25` is CSS `25%`). Missing positions are filled in as the spec says:
 * a position is raised to the largest one before it, the first stop defaults to 0 and the last to
 * max(1, largest), runs without positions are spaced evenly. For x between two points the output
 * is interpolated linearly; where two points share an input the later output wins; before the
 * first point and after the last the line through the outer two points is extended.
 *
 * Both modes choose the segment as Chromium's `gfx::LinearTimingFunction` does, on the inputs in
 * percent (input·100) with `100·x < input`, so a jump (two points at one input) happens at
 * exactly the x where Chrome's happens. Default interpolation: in progress units,
 * t = (x − xA)/(xB − xA), so every stop is hit exactly (y = output at
 * x = input) and the ends are exact; it is written from the nearer point,
 * yA + t·(yB − yA) for t ≤ 1/2 and yB − (1 − t)·(yB − yA) beyond, so a flat tail stays exactly
 * flat. `options.compat = 'chromium'` interpolates as Chromium does,
 * yA + ((x − inA/100)/((inB − inA)/100))·(yB − yA): bit-identical to what Chrome computes for the
 * serialized `linear()` text. Inside a segment the two differ by a few units in the last place.
 *
 * The derivative (registered) is the slope of the segment used, 0 where two points share an input.
 *
 * @param stops at least two stops (Chromium 156 rejects a single stop, as the current WPT
 *   syntax test does; the CSSWG resolved to allow one in w3c/csswg-drafts#10580)
 * @throws RangeError for fewer than two stops or a non-finite number; TypeError for a stop that
 *   is neither a number nor an object with a numeric `output`
 * @see https://drafts.csswg.org/css-easing-2/#the-linear-easing-function
 */
export function piecewiseLinear(
  stops: readonly (number | LinearStop)[],
  options?: CompatOptions,
): EasingFunction {
  if (!Array.isArray(stops)) typeError(FN, 'stops', 'an array of stops', stops);
  if (stops.length < 2) rangeError(FN, 'stops', 'an array of at least 2 stops', stops);
  const compat = compatMode(FN, options);
  const raw: RawStop[] = stops.map((stop, i) => {
    if (typeof stop === 'number') {
      assertFinite(FN, `stops[${i}]`, stop);
      return { output: stop, a: undefined, b: undefined };
    }
    if (typeof stop !== 'object' || stop === null) {
      typeError(FN, `stops[${i}]`, 'a number or { output, input?, inputEnd? }', stop);
    }
    assertFinite(FN, `stops[${i}].output`, stop.output);
    if (stop.input !== undefined) assertFinite(FN, `stops[${i}].input`, stop.input);
    if (stop.inputEnd !== undefined) {
      assertFinite(FN, `stops[${i}].inputEnd`, stop.inputEnd);
      if (stop.input === undefined) {
        typeError(FN, `stops[${i}].input`, 'a number when inputEnd is given', stop.input);
      }
    }
    return { output: stop.output, a: stop.input, b: stop.inputEnd };
  });
  const progress = fillIn(raw, 1);
  const percent = progress.map((p) => ({ input: p.input * 100, output: p.output }));
  return build(progress, percent, compat);
}

/**
 * `linear()` from parsed CSS stops whose positions are percentages (used by `parseEasing`): the
 * fill-in runs in percent, exactly as Chromium stores it, so the serialization and the
 * `chromium` mode reproduce Chrome; the default mode evaluates on input/100.
 */
export function linearFromPercentStops(
  stops: readonly RawStop[],
  options?: CompatOptions,
): EasingFunction {
  const percent = fillIn(stops, 100);
  const progress = percent.map((p) => ({ input: p.input / 100, output: p.output }));
  return build(progress, percent, options?.compat);
}

/**
 * The percent points (Chromium's stored inputs) of a linear easing built here, when they are
 * not simply input·100 of its description's points; undefined otherwise.
 */
export function linearPercentPoints(easing: EasingFunction): readonly LinearPoint[] | undefined {
  return percentPoints.get(easing);
}
