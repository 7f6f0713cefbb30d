/**
 * The CSS easing keywords (CSS Easing 1 §2.1, §2.2.1, §2.3.1), each described as its keyword so
 * that `serializeEasing` writes `ease` and not `cubic-bezier(0.25, 0.1, 0.25, 1)`.
 */
import { cubicBezier } from './cubic-bezier';
import { registerEasing } from './registry';
import { steps } from './steps';
import type {
  BeforeFlagEasingFunction,
  CompatOptions,
  EasingFunction,
  EasingKeyword,
} from './types';

/** The control points of the four cubic keywords. */
const CURVES = {
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
} as const;
type CurveKeyword = keyof typeof CURVES;

function keywordBezier(name: CurveKeyword, options?: CompatOptions): EasingFunction {
  const [x1, y1, x2, y2] = CURVES[name];
  return registerEasing(cubicBezier(x1, y1, x2, y2, options), { type: 'keyword', name });
}

const keywordSteps = (name: EasingKeyword, position: 'start' | 'end'): BeforeFlagEasingFunction =>
  registerEasing(steps(1, position), { type: 'keyword', name });

/** `linear`: the identity, y = x for every x (derivative 1). Serializes as `linear`. */
export const linear: EasingFunction = /*#__PURE__*/ registerEasing(
  (x: number) => x,
  { type: 'keyword', name: 'linear' },
  () => 1,
);
/** `ease` = cubic-bezier(0.25, 0.1, 0.25, 1), with the exact solver. */
export const ease: EasingFunction = /*#__PURE__*/ keywordBezier('ease');
/** `ease-in` = cubic-bezier(0.42, 0, 1, 1), with the exact solver. */
export const easeIn: EasingFunction = /*#__PURE__*/ keywordBezier('ease-in');
/** `ease-out` = cubic-bezier(0, 0, 0.58, 1), with the exact solver. */
export const easeOut: EasingFunction = /*#__PURE__*/ keywordBezier('ease-out');
/** `ease-in-out` = cubic-bezier(0.42, 0, 0.58, 1), with the exact solver. */
export const easeInOut: EasingFunction = /*#__PURE__*/ keywordBezier('ease-in-out');
/** `step-start` = steps(1, start): 1 for x in (0, 1] (0 at 0 with the before flag). */
export const stepStart: BeforeFlagEasingFunction = /*#__PURE__*/ keywordSteps(
  'step-start',
  'start',
);
/** `step-end` = steps(1, end): 0 for x in [0, 1), 1 at 1 (0 at 1 with the before flag). */
export const stepEnd: BeforeFlagEasingFunction = /*#__PURE__*/ keywordSteps('step-end', 'end');

const KEYWORDS = /*#__PURE__*/ new Map<string, BeforeFlagEasingFunction>([
  ['linear', linear],
  ['ease', ease],
  ['ease-in', easeIn],
  ['ease-out', easeOut],
  ['ease-in-out', easeInOut],
  ['step-start', stepStart],
  ['step-end', stepEnd],
]);

/** Whether `name` (already lower-cased) is one of the CSS easing keywords. */
export const isKeyword = (name: string): name is EasingKeyword => KEYWORDS.has(name);

/**
 * The easing a CSS keyword names, built for `options` (`compat: 'chromium'` gives Chromium's
 * cubic-bezier solver for the four `ease` keywords; the other keywords are the same in both
 * modes). Used by `parseEasing`.
 */
export function keywordEasing(
  name: EasingKeyword,
  options?: CompatOptions,
): BeforeFlagEasingFunction {
  return options?.compat === 'chromium' && name in CURVES
    ? keywordBezier(name as CurveKeyword, options)
    : (KEYWORDS.get(name) as BeforeFlagEasingFunction);
}
