export { TweenBatch, type TweenBatchOptions } from './batch';
export {
  type Clock,
  type FrameTimeSource,
  type ManualClock,
  manualClock,
  type RafClockOptions,
  rafClock,
} from './clock';
export { animate, documentScheduler } from './document';
export type { Effect } from './effect';
export {
  type FollowPathOptions,
  followPath,
  PathEffect,
  type PathSample,
  type PathTarget,
} from './follow-path';
export { lerpArray } from './interpolate';
export {
  type EasingInput,
  type FromTo,
  type Keyframe,
  KeyframeEffect,
  type Keyframes,
  type KeyframeValue,
  type PropertyIndexedKeyframes,
} from './keyframes';
export type {
  ApexOptions,
  ProjectileArc,
  ProjectileOptions,
  VelocityOptions,
} from './projectile';
export { projectileArc } from './projectile';
export { retarget } from './retarget';
export {
  type AnimateOptions,
  type FixedStep,
  type LagSmoothing,
  type PlayState,
  Scheduler,
  type SchedulerOptions,
  type SchedulerSystem,
  Tween,
  type TweenCallback,
} from './scheduler';
export { type StaggerFrom, type StaggerFunction, type StaggerOptions, stagger } from './stagger';
export { type Position, Timeline, type TimelineOptions, timeline } from './timeline';
