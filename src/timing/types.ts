import type { BeforeFlagEasingFunction, CompatOptions, EasingFunction } from '../easing/types';

/** Web Animations `FillMode`; `auto` means `none` for keyframe effects. */
export type FillMode = 'none' | 'forwards' | 'backwards' | 'both' | 'auto';

/** Web Animations `PlaybackDirection`. */
export type PlaybackDirection = 'normal' | 'reverse' | 'alternate' | 'alternate-reverse';

/** The three phases of an animation effect (Web Animations §4.6.7). */
export type AnimationPhase = 'before' | 'active' | 'after';

/**
 * A Web Animations `EffectTiming` dictionary as a user writes it. Times in milliseconds.
 * `easing` is a CSS easing string or an easing function.
 */
export interface EffectTiming {
  readonly delay?: number;
  readonly endDelay?: number;
  readonly duration?: number | 'auto';
  readonly iterations?: number;
  readonly iterationStart?: number;
  readonly direction?: PlaybackDirection;
  readonly fill?: FillMode;
  readonly easing?: string | EasingFunction | BeforeFlagEasingFunction;
}

/**
 * A validated timing with every default filled in and the derived times computed once.
 * `duration: "auto"` becomes 0 (the iteration duration of a keyframe effect).
 */
export interface NormalizedTiming {
  readonly delay: number;
  readonly endDelay: number;
  readonly duration: number;
  readonly iterations: number;
  readonly iterationStart: number;
  readonly direction: PlaybackDirection;
  readonly fill: FillMode;
  /** The easing function; step easings honour the before flag. */
  readonly easing: BeforeFlagEasingFunction;
  /** The easing as CSS text when it has one (`serializeEasing`), else undefined. */
  readonly easingText: string | undefined;
  /** duration × iterations (0 when either is 0), Web Animations §4.6.6. */
  readonly activeDuration: number;
  /** max(delay + activeDuration + endDelay, 0). */
  readonly endTime: number;
}

/** What `effect.getComputedTiming()` reports, plus the phase. */
export interface ComputedTiming {
  activeDuration: number;
  endTime: number;
  localTime: number | null;
  /** Transformed progress; null when the effect is not in effect. */
  progress: number | null;
  /** null when not in effect. */
  currentIteration: number | null;
  phase: AnimationPhase;
}

export interface NormalizeTimingOptions extends CompatOptions {}

export interface ComputeTimingOptions extends CompatOptions {
  /** The animation's playback rate; its sign decides the boundary phases and the before flag. Default 1. */
  readonly playbackRate?: number;
}
