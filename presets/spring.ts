/**
 * A damped harmonic oscillator as an easing: the analytic solution of m·d″ + c·d′ + k·d = 0 for
 * the displacement d from the target (d(0) = 1, d′(0) = −v₀), read as progress 1 − d, over the
 * time it takes to settle.
 *
 * With ω₀ = √(k/m) and ζ = c/(2√(km)):
 * - under-damped (ζ < 1), ω = ω₀√(1 − ζ²):   d(t) = e^(−ζω₀t)·(cos ωt + (ζω₀ − v₀)·sin(ωt)/ω)
 * - critically damped (ζ = 1):                d(t) = e^(−ω₀t)·(1 + (ω₀ − v₀)·t)
 * - over-damped (ζ > 1), γ = ω₀√(ζ² − 1), r = −ω₀/(ζ + √(ζ² − 1)) (the slow root):
 *                                             d(t) = e^(rt)·(1 + (r + v₀)·expm1(−2γt)/(2γ))
 * Each form stays accurate as ζ → 1 (sin(ωt)/ω and expm1(−2γt)/(2γ) have no cancellation).
 *
 * The settling duration T is the last time |d(t)| equals `restDelta`: after T the motion stays
 * within `restDelta` of the target for ever (found exactly: between two extrema of d, or after
 * the last one, |d| is monotone, and bisection finds the crossing to double precision).
 * The easing is y(x) = (1 − d(xT))/(1 − d(T)) for x in [0, 1]: the physics rescaled by
 * 1/(1 − d(T)), a factor within `restDelta` of 1, so that y(1) is exactly 1 (and y(0) exactly 0).
 *
 * Physics units are the ones every spring tool uses: seconds, so stiffness in s⁻² per unit mass,
 * damping in s⁻¹ per unit mass and velocity in distances per second. Durations (the perceptual
 * `duration` given and the settling `duration` returned) are in milliseconds, like all of
 * casteljau.
 */
import type { EasingFunction } from '../src/easing/index';
import { withDerivative } from '../src/easing/index';
import { assertFinite, assertPositive, rangeError, typeError } from '../src/internal/assert';

/** A spring by its physics. Defaults: mass 1, stiffness 100, damping 10 (ζ = 0.5), velocity 0. */
export interface SpringPhysicsOptions {
  /** m > 0. */
  readonly mass?: number;
  /** k > 0, in s⁻²·mass. */
  readonly stiffness?: number;
  /** c > 0, in s⁻¹·mass. */
  readonly damping?: number;
  /** Initial velocity v₀ towards the target, in distances per second; default 0. */
  readonly velocity?: number;
  /** The settling threshold, a fraction of the distance in (0, 1); default 0.001. */
  readonly restDelta?: number;
}

/**
 * A spring by feel, as Apple defines `Spring(duration:bounce:)` (SwiftUI, WWDC 2023 "Animate with
 * springs"): mass 1, stiffness (2π/duration)², damping ratio ζ = 1 − bounce for bounce ≥ 0 and
 * 1/(1 + bounce) for bounce < 0, damping 4πζ/duration (durations in seconds there).
 */
export interface SpringPerceptualOptions {
  /** The perceptual duration in ms (the period of the undamped oscillator), > 0. */
  readonly duration: number;
  /** In (−1, 1): 0 is critically damped, towards 1 bouncier, below 0 over-damped; default 0. */
  readonly bounce?: number;
  /** Initial velocity v₀ towards the target, in distances per second; default 0. */
  readonly velocity?: number;
  /** The settling threshold, a fraction of the distance in (0, 1); default 0.001. */
  readonly restDelta?: number;
}

/** A spring ready to animate: give `easing` and `duration` to an animation. */
export interface Spring {
  /** Progress in [0, 1] ↦ position, exactly 0 at 0 and 1 at 1; exact derivative registered. */
  readonly easing: EasingFunction;
  /** Settling duration in ms: after it, |position − 1| stays ≤ restDelta. */
  readonly duration: number;
  /** ζ = c/(2√(km)). */
  readonly dampingRatio: number;
  /** ω₀ = √(k/m), in rad/s. */
  readonly naturalFrequency: number;
  readonly regime: 'under-damped' | 'critically-damped' | 'over-damped';
}

type Motion = [d: (t: number) => number, dd: (t: number) => number, extremum: number];

/** d(t), d′(t) and the time of d's last extremum (≤ 0 if none) for one damping regime. */
function motion(w0: number, zeta: number, v0: number): Motion {
  if (zeta < 1) {
    const a = zeta * w0;
    const w = w0 * Math.sqrt(1 - zeta * zeta);
    const k = a - v0;
    return [
      (t) => Math.exp(-a * t) * (Math.cos(w * t) + (k * Math.sin(w * t)) / w),
      (t) =>
        -Math.exp(-a * t) * (v0 * Math.cos(w * t) + ((w0 * w0 - a * v0) * Math.sin(w * t)) / w),
      Number.NaN, // infinitely many: handled by settle()
    ];
  }
  if (zeta === 1) {
    const k = w0 - v0;
    return [
      (t) => Math.exp(-w0 * t) * (1 + k * t),
      (t) => -Math.exp(-w0 * t) * (v0 + w0 * k * t),
      k === 0 ? 0 : -v0 / (w0 * k),
    ];
  }
  const root = Math.sqrt(zeta * zeta - 1);
  const g = w0 * root;
  const r = -w0 / (zeta + root);
  const k = r + v0;
  const b = k / (2 * g); // d = (1 − b)·e^(rt) + b·e^((r − 2γ)t)
  return [
    (t) => Math.exp(r * t) * (1 + (k * Math.expm1(-2 * g * t)) / (2 * g)),
    (t) =>
      Math.exp(r * t) *
      (r * (1 + (k * Math.expm1(-2 * g * t)) / (2 * g)) - k * Math.exp(-2 * g * t)),
    // d′ = 0 ⇔ e^(2γt) = −b(r − 2γ)/((1 − b)r)
    Math.log((-b * (r - 2 * g)) / ((1 - b) * r)) / (2 * g),
  ];
}

/** The first t in [lo, hi] where |d| ≤ delta, given |d(lo)| > delta ≥ |d(hi)| and that the set {|d| > delta} ∩ [lo, hi] is an interval starting at lo. */
function bisect(d: (t: number) => number, delta: number, lo: number, hi: number): number {
  for (let i = 0; i < 200; i++) {
    const mid = (lo + hi) / 2;
    if (mid <= lo || mid >= hi) break;
    if (Math.abs(d(mid)) > delta) lo = mid;
    else hi = mid;
  }
  return hi;
}

/** The settling time in seconds: the last t with |d(t)| = delta. */
function settle(w0: number, zeta: number, v0: number, delta: number, m: Motion): number {
  const d = m[0];
  if (zeta < 1) {
    // d = R·e^(−αt)·cos(ωt − θ); extrema at ωtₙ = θ − atan(α/ω) + nπ with |d(tₙ)| = R·e^(−αtₙ)·ω/ω₀,
    // decreasing in n. Find the last extremum above delta; the crossing follows it.
    const a = zeta * w0;
    const w = w0 * Math.sqrt(1 - zeta * zeta);
    const theta = Math.atan2((a - v0) / w, 1);
    const amp = Math.hypot(1, (a - v0) / w);
    const phase = theta - Math.atan(a / w);
    const at = (n: number) => (phase + n * Math.PI) / w;
    const first = Math.floor(-phase / Math.PI) + 1; // smallest n with tₙ > 0
    const limit = Math.log((amp * w) / (w0 * delta)) / a; // |d(tₙ)| > delta ⇔ tₙ < limit
    const last = Math.ceil((limit * w - phase) / Math.PI - 1); // largest n with tₙ < limit (±1)
    let n = Math.max(last + 1, first);
    while (n > first && Math.abs(d(at(n - 1))) <= delta) n--;
    while (Math.abs(d(at(n))) > delta) n++;
    return bisect(d, delta, n === first ? 0 : at(n - 1), at(n));
  }
  const extremum = m[2];
  if (extremum > 0 && Math.abs(d(extremum)) <= delta) return bisect(d, delta, 0, extremum);
  let lo = 0; // no extremum after t = 0 (NaN or ≤ 0): |d| decreases from the start
  if (extremum > 0) lo = extremum;
  const rate = zeta === 1 ? w0 : w0 / (zeta + Math.sqrt(zeta * zeta - 1));
  let hi = lo + 1 / rate;
  while (Math.abs(d(hi)) > delta) hi += hi - lo;
  return bisect(d, delta, lo, hi);
}

function build(w0: number, zeta: number, v0: number, delta: number): Spring {
  const m = motion(w0, zeta, v0);
  const [d, dd] = m;
  const time = settle(w0, zeta, v0, delta, m);
  const end = 1 - d(time);
  return {
    easing: withDerivative(
      (x: number) => (1 - d(x * time)) / end,
      (x: number) => (-dd(x * time) * time) / end,
    ),
    duration: time * 1000,
    dampingRatio: zeta,
    naturalFrequency: w0,
    regime: zeta < 1 ? 'under-damped' : zeta === 1 ? 'critically-damped' : 'over-damped',
  };
}

/**
 * A spring easing and its settling duration, from its physics (`{ mass, stiffness, damping,
 * velocity }`) or by feel (`{ duration, bounce }`, Apple's definition). See the module comment
 * for the formulas and units.
 * @example
 *   const { easing, duration } = spring({ stiffness: 170, damping: 26 });
 *   el.animate(keyframes, { duration, easing: toLinear(easing) });
 * @throws {RangeError} for a mass, stiffness or damping that is not a finite number > 0, a
 * duration not > 0, a bounce outside (−1, 1), a restDelta outside (0, 1) or a non-finite
 * velocity. {TypeError} when physics and perceptual options are mixed.
 */
export function spring(options: SpringPhysicsOptions | SpringPerceptualOptions = {}): Spring {
  const { velocity: v0 = 0, restDelta: delta = 0.001 } = options;
  assertFinite('spring', 'velocity', v0);
  assertFinite('spring', 'restDelta', delta);
  if (!(delta > 0 && delta < 1)) rangeError('spring', 'restDelta', 'in (0, 1)', delta);
  if ('duration' in options || 'bounce' in options) {
    if ('mass' in options || 'stiffness' in options || 'damping' in options) {
      typeError(
        'spring',
        'options',
        '{ duration, bounce } or { mass, stiffness, damping }, not both',
        options,
      );
    }
    const { duration, bounce = 0 } = options as SpringPerceptualOptions;
    assertPositive('spring', 'duration', duration);
    assertFinite('spring', 'bounce', bounce);
    if (!(bounce > -1 && bounce < 1)) rangeError('spring', 'bounce', 'in (-1, 1)', bounce);
    return build(
      (2 * Math.PI * 1000) / duration,
      bounce >= 0 ? 1 - bounce : 1 / (1 + bounce),
      v0,
      delta,
    );
  }
  const { mass = 1, stiffness = 100, damping = 10 } = options as SpringPhysicsOptions;
  assertPositive('spring', 'mass', mass);
  assertPositive('spring', 'stiffness', stiffness);
  assertPositive('spring', 'damping', damping);
  return build(Math.sqrt(stiffness / mass), damping / (2 * Math.sqrt(stiffness * mass)), v0, delta);
}
