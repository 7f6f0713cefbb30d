export type { AnimatableElement, DomAnimateOptions, DomKeyframes, DomValue } from './animate';
export { animate, DomEffect, documentTimelineClock } from './animate';
export type { ColorSpace, RgbaColor } from './color';
export {
  colorInterpolator,
  colorToCss,
  formatColor,
  hslToRgb,
  mixColor,
  oklabToRgb,
  parseColor,
  rgbToOklab,
  tryParseColor,
} from './color';
export type { ComplexValue } from './complex';
export { complexInterpolator, parseComplex } from './complex';
export { namedColorNames } from './named-colors';
export type { TransformChannel } from './transform';
export { composeTransform, TRANSFORM_CHANNELS } from './transform';
export type { AngleUnit, CssUnit, Dimension, LengthUnit } from './units';
export { dimensionInterpolator, formatDimension, parseDimension } from './units';
