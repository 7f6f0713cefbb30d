/**
 * Every preset with its name, kind and formula: the data behind `casteljau list` and the
 * playground's gallery. Aliases (`circleIn` …) are not listed twice.
 */
import type { EasingFunction } from '../src/easing/index';
import { describeEasing } from '../src/easing/index';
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

/** [family, its "in" curve f, its In, Out, InOut and OutIn presets]. */
const families: readonly [string, string, readonly EasingFunction[]][] = [
  ['quad', 'x²', [quadIn, quadOut, quadInOut, quadOutIn]],
  ['cubic', 'x³', [cubicIn, cubicOut, cubicInOut, cubicOutIn]],
  ['quart', 'x⁴', [quartIn, quartOut, quartInOut, quartOutIn]],
  ['quint', 'x⁵', [quintIn, quintOut, quintInOut, quintOutIn]],
  ['sine', '1 − cos(πx/2)', [sineIn, sineOut, sineInOut, sineOutIn]],
  ['expo', '(2^(10x) − 1)/1023', [expoIn, expoOut, expoInOut, expoOutIn]],
  ['circ', '1 − √(1 − x²)', [circIn, circOut, circInOut, circOutIn]],
  ['back', 'x²(2.70158x − 1.70158)', [backIn, backOut, backInOut, backOutIn]],
  [
    'elastic',
    '−2^(10(x−1))·sin((x − 1.075)·2π/0.3), rescaled to start at 0',
    [elasticIn, elasticOut, elasticInOut, elasticOutIn],
  ],
  ['bounce', '1 − bounceOut(1 − x)', [bounceIn, bounceOut, bounceInOut, bounceOutIn]],
];
/** [shape, its formula in terms of f], in the order of the families' presets. */
const shapes: readonly [string, string][] = [
  ['In', ''],
  ['Out', '1 − f(1 − x)'],
  ['InOut', 'f(2x)/2, then 1 − f(2 − 2x)/2'],
  ['OutIn', '(1 − f(1 − 2x))/2, then (1 + f(2x − 1))/2'],
];
/**
 * [family, its easeIn…, easeOut… and easeInOut… stand-ins, their measured max errors against
 * the formula presets …In, …Out, …InOut (re-measured by test/presets/css-standins.test.ts)].
 * In and Out are mirror images (x1, y1, x2, y2 ↦ 1 − x2, 1 − y2, 1 − x1, 1 − y1), so their
 * errors agree.
 */
const standins: readonly [string, readonly EasingFunction[], readonly number[]][] = [
  ['Sine', [easeInSine, easeOutSine, easeInOutSine], [0.007556, 0.007556, 0.001972]],
  ['Quad', [easeInQuad, easeOutQuad, easeInOutQuad], [0.001926, 0.001926, 0.005256]],
  ['Cubic', [easeInCubic, easeOutCubic, easeInOutCubic], [0.002817, 0.002817, 0.009542]],
  ['Quart', [easeInQuart, easeOutQuart, easeInOutQuart], [0.005619, 0.005619, 0.02175]],
  ['Quint', [easeInQuint, easeOutQuint, easeInOutQuint], [0.01135, 0.01135, 0.03216]],
  ['Expo', [easeInExpo, easeOutExpo, easeInOutExpo], [0.01227, 0.01227, 0.03789]],
  ['Circ', [easeInCirc, easeOutCirc, easeInOutCirc], [0.001799, 0.001799, 0.03867]],
  ['Back', [easeInBack, easeOutBack, easeInOutBack], [0.004895, 0.004895, 0.05532]],
];

function build(): PresetEntry[] {
  const entries: PresetEntry[] = [];
  for (const [family, f, easings] of families) {
    easings.forEach((easing, i) => {
      const [shape, formula] = shapes[i];
      const name = family + shape;
      entries.push({
        name,
        kind: 'formula',
        formula:
          name === 'bounceOut'
            ? '7.5625(x − c)² + h on four arcs (c = 0, 6/11, 9/11, 21/22; h = 0, ¾, 15/16, 63/64)'
            : i === 0
              ? f
              : `${formula}, f = ${family}In`,
        easing,
      });
    });
  }
  const s = spring();
  entries.push({
    name: 'spring',
    kind: 'spring',
    formula: 'spring(): m = 1, k = 100, c = 10 (ζ = 0.5), settles within 0.001',
    easing: s.easing,
    duration: s.duration,
  });
  for (const [family, easings, errors] of standins) {
    easings.forEach((easing, i) => {
      const shape = shapes[i][0];
      const d = describeEasing(easing);
      entries.push({
        name: `ease${shape}${family}`,
        kind: 'cubic-bezier',
        formula:
          d?.type === 'cubic-bezier' ? `cubic-bezier(${d.x1}, ${d.y1}, ${d.x2}, ${d.y2})` : '',
        easing,
        standsFor: family.toLowerCase() + shape,
        maxError: errors[i],
      });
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
