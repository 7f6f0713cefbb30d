export type {
  BeforeFlagEasingFunction,
  CompatOptions,
  EasingFunction,
  EasingKeyword,
  StepPosition,
} from './types';
export { cubicBezier } from './cubic-bezier';
export { easingDerivative } from './derivative';
