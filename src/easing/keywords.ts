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

const one = (): number => 1;

/** `linear`: the identity, y = x for every x (derivative 1). Serializes as `linear`. */
export const linear: EasingFunction = /*#__PURE__*/ registerEasing(
  (x: number) => x,
  { type: 'keyword', name: 'linear' },
  one,
);

function keywordBezier(
  name: EasingKeyword,
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  options?: CompatOptions,
): EasingFunction {
  return registerEasing(cubicBezier(x1, y1, x2, y2, options), { type: 'keyword', name });
}

function keywordSteps(name: EasingKeyword, position: 'start' | 'end'): BeforeFlagEasingFunction {
  return registerEasing(steps(1, position), { type: 'keyword', name });
}

/** `ease` = cubic-bezier(0.25, 0.1, 0.25, 1), with the exact solver. */
export const ease: EasingFunction = /*#__PURE__*/ keywordBezier('ease', 0.25, 0.1, 0.25, 1);
/** `ease-in` = cubic-bezier(0.42, 0, 1, 1), with the exact solver. */
export const easeIn: EasingFunction = /*#__PURE__*/ keywordBezier('ease-in', 0.42, 0, 1, 1);
/** `ease-out` = cubic-bezier(0, 0, 0.58, 1), with the exact solver. */
export const easeOut: EasingFunction = /*#__PURE__*/ keywordBezier('ease-out', 0, 0, 0.58, 1);
/** `ease-in-out` = cubic-bezier(0.42, 0, 0.58, 1), with the exact solver. */
export const easeInOut: EasingFunction = /*#__PURE__*/ keywordBezier(
  'ease-in-out',
  0.42,
  0,
  0.58,
  1,
);
/** `step-start` = steps(1, start): 1 for x in (0, 1] (0 at 0 with the before flag). */
export const stepStart: BeforeFlagEasingFunction = /*#__PURE__*/ keywordSteps(
  'step-start',
  'start',
);
/** `step-end` = steps(1, end): 0 for x in [0, 1), 1 at 1 (0 at 1 with the before flag). */
export const stepEnd: BeforeFlagEasingFunction = /*#__PURE__*/ keywordSteps('step-end', 'end');

/**
 * The easing a CSS keyword names, built for `options` (`compat: 'chromium'` gives Chromium's
 * cubic-bezier solver for the four `ease` keywords; the other keywords are the same in both
 * modes). Used by `parseEasing`.
 */
export function keywordEasing(
  name: EasingKeyword,
  options?: CompatOptions,
): BeforeFlagEasingFunction {
  const chromium = options?.compat === 'chromium';
  switch (name) {
    case 'linear':
      return linear;
    case 'ease':
      return chromium ? keywordBezier(name, 0.25, 0.1, 0.25, 1, options) : ease;
    case 'ease-in':
      return chromium ? keywordBezier(name, 0.42, 0, 1, 1, options) : easeIn;
    case 'ease-out':
      return chromium ? keywordBezier(name, 0, 0, 0.58, 1, options) : easeOut;
    case 'ease-in-out':
      return chromium ? keywordBezier(name, 0.42, 0, 0.58, 1, options) : easeInOut;
    case 'step-start':
      return stepStart;
    case 'step-end':
      return stepEnd;
  }
}
