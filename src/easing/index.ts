export { cubicBezier } from './cubic-bezier';
export { easingDerivative } from './derivative';
export { ease, easeIn, easeInOut, easeOut, linear, stepEnd, stepStart } from './keywords';
export type { LinearStop } from './linear';
export { piecewiseLinear } from './linear';
export { parseEasing, tryParseEasing } from './parse';
export type { EasingDescription, LinearPoint } from './registry';
export { describeEasing, withDerivative } from './registry';
export { serializeEasing } from './serialize';
export { steps } from './steps';
export type {
  BeforeFlagEasingFunction,
  CompatOptions,
  EasingFunction,
  EasingKeyword,
  StepPosition,
} from './types';
