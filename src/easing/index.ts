export type {
  BeforeFlagEasingFunction,
  CompatOptions,
  EasingFunction,
  EasingKeyword,
  StepPosition,
} from './types';
