export {
  ease,
  easeIn,
  easeInOut,
  easeOut,
  linear,
  stepEnd,
  stepStart,
} from '../src/easing/index';
export { back, backIn, backInOut, backOut, backOutIn } from './back';
export { bounceIn, bounceInOut, bounceOut, bounceOutIn } from './bounce';
export type { PresetEntry } from './catalog';
export { findPreset, presetCatalog } from './catalog';
export * from './css-standins';
export type { ElasticOptions } from './elastic';
export { elastic, elasticIn, elasticInOut, elasticOut, elasticOutIn } from './elastic';
export type { CubicBezierFit, FitCubicBezierOptions } from './fit-cubic-bezier';
export { fitCubicBezier } from './fit-cubic-bezier';
export * from './penner';
export type { Variant } from './shape';
export type { Spring, SpringPerceptualOptions, SpringPhysicsOptions } from './spring';
export { spring } from './spring';
export type { ToLinearOptions } from './to-linear';
export { toLinear } from './to-linear';
