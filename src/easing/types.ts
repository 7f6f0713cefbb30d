/**
 * An easing maps input progress x to output progress y. Defined for every real x (CSS
 * extrapolates outside [0, 1]); NaN in gives NaN out.
 */
export type EasingFunction = (x: number) => number;

/**
 * An easing that also takes the Web Animations *before flag* (CSS Easing §2.3): true while
 * the animation has not yet reached its interval. Only step easings look at it; every
 * EasingFunction is assignable to this type and simply ignores the flag.
 */
export type BeforeFlagEasingFunction = (x: number, before?: boolean) => number;

/** The six `<step-position>` keywords of CSS `steps()`. */
export type StepPosition = 'jump-start' | 'jump-end' | 'jump-none' | 'jump-both' | 'start' | 'end';

/** The CSS easing keywords, spelled as in CSS. */
export type EasingKeyword =
  | 'linear'
  | 'ease'
  | 'ease-in'
  | 'ease-out'
  | 'ease-in-out'
  | 'step-start'
  | 'step-end';

/**
 * `compat: "chromium"` reproduces Chromium's own arithmetic bit for bit (for JS that must agree
 * with what Chrome renders); the default is the exact solver.
 */
export interface CompatOptions {
  readonly compat?: 'chromium' | undefined;
}
