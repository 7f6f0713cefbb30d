/**
 * The cubic-bezier() stand-ins that CSS users copy from easings.net, each under its own name and
 * each documenting its measured maximum error max |bezier(x) − formula(x)| over [0, 1] (sampled
 * at 200 001 points; re-measured by test/presets/css-standins.test.ts) against the formula
 * preset it imitates. They are real CSS (`serializeEasing` prints them), so they cost nothing to
 * hand to the browser, but they are not the formulas: `easeInOutBack` is off by 0.055.
 * For a closer cubic-bezier use `fitCubicBezier`; for any accuracy use `toLinear`.
 */
import { cubicBezier } from '../src/easing/index';

/** `cubic-bezier(0.12, 0, 0.39, 0)`, stands in for `sineIn`: max error 0.007556. */
export const easeInSine = /*#__PURE__*/ cubicBezier(0.12, 0, 0.39, 0);
/** `cubic-bezier(0.61, 1, 0.88, 1)`, stands in for `sineOut`: max error 0.007556. */
export const easeOutSine = /*#__PURE__*/ cubicBezier(0.61, 1, 0.88, 1);
/** `cubic-bezier(0.37, 0, 0.63, 1)`, stands in for `sineInOut`: max error 0.001972. */
export const easeInOutSine = /*#__PURE__*/ cubicBezier(0.37, 0, 0.63, 1);
/** `cubic-bezier(0.11, 0, 0.5, 0)`, stands in for `quadIn`: max error 0.001926. */
export const easeInQuad = /*#__PURE__*/ cubicBezier(0.11, 0, 0.5, 0);
/** `cubic-bezier(0.5, 1, 0.89, 1)`, stands in for `quadOut`: max error 0.001926. */
export const easeOutQuad = /*#__PURE__*/ cubicBezier(0.5, 1, 0.89, 1);
/** `cubic-bezier(0.45, 0, 0.55, 1)`, stands in for `quadInOut`: max error 0.005256. */
export const easeInOutQuad = /*#__PURE__*/ cubicBezier(0.45, 0, 0.55, 1);
/** `cubic-bezier(0.32, 0, 0.67, 0)`, stands in for `cubicIn`: max error 0.002817. */
export const easeInCubic = /*#__PURE__*/ cubicBezier(0.32, 0, 0.67, 0);
/** `cubic-bezier(0.33, 1, 0.68, 1)`, stands in for `cubicOut`: max error 0.002817. */
export const easeOutCubic = /*#__PURE__*/ cubicBezier(0.33, 1, 0.68, 1);
/** `cubic-bezier(0.65, 0, 0.35, 1)`, stands in for `cubicInOut`: max error 0.009542. */
export const easeInOutCubic = /*#__PURE__*/ cubicBezier(0.65, 0, 0.35, 1);
/** `cubic-bezier(0.5, 0, 0.75, 0)`, stands in for `quartIn`: max error 0.005619. */
export const easeInQuart = /*#__PURE__*/ cubicBezier(0.5, 0, 0.75, 0);
/** `cubic-bezier(0.25, 1, 0.5, 1)`, stands in for `quartOut`: max error 0.005619. */
export const easeOutQuart = /*#__PURE__*/ cubicBezier(0.25, 1, 0.5, 1);
/** `cubic-bezier(0.76, 0, 0.24, 1)`, stands in for `quartInOut`: max error 0.02175. */
export const easeInOutQuart = /*#__PURE__*/ cubicBezier(0.76, 0, 0.24, 1);
/** `cubic-bezier(0.64, 0, 0.78, 0)`, stands in for `quintIn`: max error 0.01135. */
export const easeInQuint = /*#__PURE__*/ cubicBezier(0.64, 0, 0.78, 0);
/** `cubic-bezier(0.22, 1, 0.36, 1)`, stands in for `quintOut`: max error 0.01135. */
export const easeOutQuint = /*#__PURE__*/ cubicBezier(0.22, 1, 0.36, 1);
/** `cubic-bezier(0.83, 0, 0.17, 1)`, stands in for `quintInOut`: max error 0.03216. */
export const easeInOutQuint = /*#__PURE__*/ cubicBezier(0.83, 0, 0.17, 1);
/** `cubic-bezier(0.7, 0, 0.84, 0)`, stands in for `expoIn`: max error 0.01227. */
export const easeInExpo = /*#__PURE__*/ cubicBezier(0.7, 0, 0.84, 0);
/** `cubic-bezier(0.16, 1, 0.3, 1)`, stands in for `expoOut`: max error 0.01227. */
export const easeOutExpo = /*#__PURE__*/ cubicBezier(0.16, 1, 0.3, 1);
/** `cubic-bezier(0.87, 0, 0.13, 1)`, stands in for `expoInOut`: max error 0.03789. */
export const easeInOutExpo = /*#__PURE__*/ cubicBezier(0.87, 0, 0.13, 1);
/** `cubic-bezier(0.55, 0, 1, 0.45)`, stands in for `circIn`: max error 0.001799. */
export const easeInCirc = /*#__PURE__*/ cubicBezier(0.55, 0, 1, 0.45);
/** `cubic-bezier(0, 0.55, 0.45, 1)`, stands in for `circOut`: max error 0.001799. */
export const easeOutCirc = /*#__PURE__*/ cubicBezier(0, 0.55, 0.45, 1);
/** `cubic-bezier(0.85, 0, 0.15, 1)`, stands in for `circInOut`: max error 0.03867. */
export const easeInOutCirc = /*#__PURE__*/ cubicBezier(0.85, 0, 0.15, 1);
/** `cubic-bezier(0.36, 0, 0.66, -0.56)`, stands in for `backIn`: max error 0.004895. */
export const easeInBack = /*#__PURE__*/ cubicBezier(0.36, 0, 0.66, -0.56);
/** `cubic-bezier(0.34, 1.56, 0.64, 1)`, stands in for `backOut`: max error 0.004895. */
export const easeOutBack = /*#__PURE__*/ cubicBezier(0.34, 1.56, 0.64, 1);
/** `cubic-bezier(0.68, -0.6, 0.32, 1.6)`, stands in for `backInOut`: max error 0.05532. */
export const easeInOutBack = /*#__PURE__*/ cubicBezier(0.68, -0.6, 0.32, 1.6);
