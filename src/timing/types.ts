import type { BeforeFlagEasingFunction, CompatOptions, EasingFunction } from '../easing/types';

/** Web Animations `FillMode`; `auto` means `none` for keyframe effects. */
export type FillMode = 'none' | 'forwards' | 'backwards' | 'both' | 'auto';

/** Web Animations `PlaybackDirection`. */
export type PlaybackDirection = 'normal' | 'reverse' | 'alternate' | 'alternate-reverse';

/** The three phases of an animation effect (Web Animations §4.6.7). */
export type AnimationPhase = 'before' | 'active' | 'after';

/**
 * The phase reported by `computeTiming`: one of the three phases, or `idle` when the local time
 * is unresolved (null), where the effect is in no phase (Chromium's `kPhaseNone`).
 */
export type EffectPhase = AnimationPhase | 'idle';

/** The current direction of an iteration (Web Animations §4.9.1): forwards or reverse. */
export type IterationDirection = 'forwards' | 'reverse';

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

/**
 * What `effect.getComputedTiming()` reports, plus the phase and the intermediate values of the
 * model. `computeTiming` always writes every field (the optional ones too), so an object reused
 * as `out` keeps one shape.
 */
export interface ComputedTiming {
  activeDuration: number;
  endTime: number;
  /** The local time used (in `chromium` mode, after the 1 µs boundary snap); null when idle. */
  localTime: number | null;
  /** Transformed progress; null when the effect is not in effect. */
  progress: number | null;
  /** null when not in effect. */
  currentIteration: number | null;
  phase: EffectPhase;
  /** Active time in ms (§4.8.3); null when not in effect. */
  activeTime?: number | null;
  /** Directed progress, the easing's input (§4.9.1); null when not in effect. */
  directedProgress?: number | null;
  /** The current direction (§4.9.1); null when not in effect. */
  currentDirection?: IterationDirection | null;
  /** The before flag passed to the easing (§4.10); false when not in effect. */
  beforeFlag?: boolean;
}

export interface NormalizeTimingOptions extends CompatOptions {}

export interface ComputeTimingOptions extends CompatOptions {
  /** The animation's playback rate; its sign decides the boundary phases and the before flag. Default 1. */
  readonly playbackRate?: number;
}
