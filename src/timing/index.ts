export type {
  AnimationPhase,
  ComputedTiming,
  ComputeTimingOptions,
  EffectTiming,
  FillMode,
  NormalizedTiming,
  NormalizeTimingOptions,
  PlaybackDirection,
} from './types';
