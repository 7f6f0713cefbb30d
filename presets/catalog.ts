/**
 * Every preset with its name, kind and formula: the data behind `casteljau list` and the
 * playground's gallery. Aliases (`circleIn` …) are not listed twice.
 */
import type { EasingFunction } from '../src/easing/index';
import { backIn, backInOut, backOut, backOutIn } from './back';
import { bounceIn, bounceInOut, bounceOut, bounceOutIn } from './bounce';
import {
  easeInBack,
  easeInCirc,
  easeInCubic,
  easeInExpo,
  easeInOutBack,
  easeInOutCirc,
  easeInOutCubic,
  easeInOutExpo,
  easeInOutQuad,
  easeInOutQuart,
  easeInOutQuint,
  easeInOutSine,
  easeInQuad,
  easeInQuart,
  easeInQuint,
  easeInSine,
  easeOutBack,
  easeOutCirc,
  easeOutCubic,
  easeOutExpo,
  easeOutQuad,
  easeOutQuart,
  easeOutQuint,
  easeOutSine,
} from './css-standins';
import { elasticIn, elasticInOut, elasticOut, elasticOutIn } from './elastic';
import {
  circIn,
  circInOut,
  circOut,
  circOutIn,
  cubicIn,
  cubicInOut,
  cubicOut,
  cubicOutIn,
  expoIn,
  expoInOut,
  expoOut,
  expoOutIn,
  quadIn,
  quadInOut,
  quadOut,
  quadOutIn,
  quartIn,
  quartInOut,
  quartOut,
  quartOutIn,
  quintIn,
  quintInOut,
  quintOut,
  quintOutIn,
  sineIn,
  sineInOut,
  sineOut,
  sineOutIn,
} from './penner';
import { spring } from './spring';

/** One catalog entry. */
export interface PresetEntry {
  /** The export name, e.g. `quadInOut`. */
  readonly name: string;
  /** `formula`: exact maths; `cubic-bezier`: a CSS stand-in; `spring`: the default spring. */
  readonly kind: 'formula' | 'cubic-bezier' | 'spring';
  /** The definition in plain text; f is the family's "in" curve. */
  readonly formula: string;
  readonly easing: EasingFunction;
  /** For a stand-in: the formula preset it imitates and its measured max error against it. */
  readonly standsFor?: string;
  readonly maxError?: number;
  /** For the spring: its settling duration in ms. */
  readonly duration?: number;
}

/** [family, its "in" curve f]. */
const families: readonly [string, string][] = [
  ['quad', 'x²'],
  ['cubic', 'x³'],
  ['quart', 'x⁴'],
  ['quint', 'x⁵'],
  ['sine', '1 − cos(πx/2)'],
  ['expo', '(2^(10x) − 1)/1023'],
  ['circ', '1 − √(1 − x²)'],
  ['back', 'x²(2.70158x − 1.70158)'],
  ['elastic', '−2^(10(x−1))·sin((x − 1.075)·2π/0.3), rescaled to start at 0'],
  ['bounce', '1 − bounceOut(1 − x)'],
];
const variants: readonly [string, string][] = [
  ['In', ''],
  ['Out', '1 − f(1 − x)'],
  ['InOut', 'f(2x)/2, then 1 − f(2 − 2x)/2'],
  ['OutIn', '(1 − f(1 − 2x))/2, then (1 + f(2x − 1))/2'],
];
/** [stand-in, its control values, the preset it imitates, measured max error (re-measured by test/presets/css-standins.test.ts)]. */
const standinErrors: readonly [keyof typeof standins, string, string, number][] = [
  ['easeInSine', '0.12, 0, 0.39, 0', 'sineIn', 0.007556],
  ['easeOutSine', '0.61, 1, 0.88, 1', 'sineOut', 0.007556],
  ['easeInOutSine', '0.37, 0, 0.63, 1', 'sineInOut', 0.001972],
  ['easeInQuad', '0.11, 0, 0.5, 0', 'quadIn', 0.001926],
  ['easeOutQuad', '0.5, 1, 0.89, 1', 'quadOut', 0.001926],
  ['easeInOutQuad', '0.45, 0, 0.55, 1', 'quadInOut', 0.005256],
  ['easeInCubic', '0.32, 0, 0.67, 0', 'cubicIn', 0.002817],
  ['easeOutCubic', '0.33, 1, 0.68, 1', 'cubicOut', 0.002817],
  ['easeInOutCubic', '0.65, 0, 0.35, 1', 'cubicInOut', 0.009542],
  ['easeInQuart', '0.5, 0, 0.75, 0', 'quartIn', 0.005619],
  ['easeOutQuart', '0.25, 1, 0.5, 1', 'quartOut', 0.005619],
  ['easeInOutQuart', '0.76, 0, 0.24, 1', 'quartInOut', 0.02175],
  ['easeInQuint', '0.64, 0, 0.78, 0', 'quintIn', 0.01135],
  ['easeOutQuint', '0.22, 1, 0.36, 1', 'quintOut', 0.01135],
  ['easeInOutQuint', '0.83, 0, 0.17, 1', 'quintInOut', 0.03216],
  ['easeInExpo', '0.7, 0, 0.84, 0', 'expoIn', 0.01227],
  ['easeOutExpo', '0.16, 1, 0.3, 1', 'expoOut', 0.01227],
  ['easeInOutExpo', '0.87, 0, 0.13, 1', 'expoInOut', 0.03789],
  ['easeInCirc', '0.55, 0, 1, 0.45', 'circIn', 0.001799],
  ['easeOutCirc', '0, 0.55, 0.45, 1', 'circOut', 0.001799],
  ['easeInOutCirc', '0.85, 0, 0.15, 1', 'circInOut', 0.03867],
  ['easeInBack', '0.36, 0, 0.66, -0.56', 'backIn', 0.004895],
  ['easeOutBack', '0.34, 1.56, 0.64, 1', 'backOut', 0.004895],
  ['easeInOutBack', '0.68, -0.6, 0.32, 1.6', 'backInOut', 0.05532],
];

// Named imports and object literals, not namespace imports: a bundler can then drop the whole
// catalog (and every preset it names) from a bundle that does not use it, even from dist/.
/** The formula presets by name. */
const all: Readonly<Record<string, EasingFunction>> = {
  circIn,
  circInOut,
  circOut,
  circOutIn,
  cubicIn,
  cubicInOut,
  cubicOut,
  cubicOutIn,
  expoIn,
  expoInOut,
  expoOut,
  expoOutIn,
  quadIn,
  quadInOut,
  quadOut,
  quadOutIn,
  quartIn,
  quartInOut,
  quartOut,
  quartOutIn,
  quintIn,
  quintInOut,
  quintOut,
  quintOutIn,
  sineIn,
  sineInOut,
  sineOut,
  sineOutIn,
  backIn,
  backInOut,
  backOut,
  backOutIn,
  elasticIn,
  elasticInOut,
  elasticOut,
  elasticOutIn,
  bounceIn,
  bounceInOut,
  bounceOut,
  bounceOutIn,
};
const standins = {
  easeInBack,
  easeInCirc,
  easeInCubic,
  easeInExpo,
  easeInOutBack,
  easeInOutCirc,
  easeInOutCubic,
  easeInOutExpo,
  easeInOutQuad,
  easeInOutQuart,
  easeInOutQuint,
  easeInOutSine,
  easeInQuad,
  easeInQuart,
  easeInQuint,
  easeInSine,
  easeOutBack,
  easeOutCirc,
  easeOutCubic,
  easeOutExpo,
  easeOutQuad,
  easeOutQuart,
  easeOutQuint,
  easeOutSine,
};

function build(): PresetEntry[] {
  const entries: PresetEntry[] = [];
  for (const [family, f] of families) {
    for (const [variant, shape] of variants) {
      const name = family + variant;
      const easing = all[name];
      if (easing === undefined) continue;
      const formula =
        name === 'bounceOut'
          ? '7.5625(x − c)² + h on four arcs (c = 0, 6/11, 9/11, 21/22; h = 0, ¾, 15/16, 63/64)'
          : variant === 'In'
            ? f
            : `${shape}, f = ${family}In`;
      entries.push({ name, kind: 'formula', formula, easing });
    }
  }
  const s = spring();
  entries.push({
    name: 'spring',
    kind: 'spring',
    formula: 'spring(): m = 1, k = 100, c = 10 (ζ = 0.5), settles within 0.001',
    easing: s.easing,
    duration: s.duration,
  });
  for (const [name, values, standsFor, maxError] of standinErrors) {
    const easing = standins[name];
    entries.push({
      name,
      kind: 'cubic-bezier',
      formula: `cubic-bezier(${values})`,
      easing,
      standsFor,
      maxError,
    });
  }
  return entries;
}

/** Every preset, in gallery order: the Penner families, back, elastic, bounce, spring, stand-ins. */
export const presetCatalog: readonly PresetEntry[] = /*#__PURE__*/ build();

/** The catalog entry named `name`, or `undefined`. */
export function findPreset(name: string): PresetEntry | undefined {
  return presetCatalog.find((entry) => entry.name === name);
}
