/**
 * Penner's elastic easing: an exponentially growing sinusoid that snaps to 1.
 *
 * in(x) = a·E(x)·sin((s + 1 − x)·2π/p), with the envelope E(x) = (2^(10(x−1)) − 2⁻¹⁰)/(1 − 2⁻¹⁰)
 * (Penner's 2^(10(x−1)) rescaled to be exactly 0 at x = 0, as d3-ease does) and the phase
 * s = p·asin(1/a)/(2π) that makes in(1) = a·sin(asin(1/a)) = 1. a = amplitude ≥ 1 (the peak
 * excursion, in units of the distance), p = period (in units of progress, default 0.3).
 */
import type { EasingFunction } from '../src/easing/index';
import { assertFinite, assertPositive, rangeError } from '../src/internal/assert';
import type { Variant } from './shape';
import { shape, shapeIn, shapeInOut, shapeOut, shapeOutIn } from './shape';

const TAU = 2 * Math.PI;
/** 2⁻¹⁰, the envelope's value at x = 0 before rescaling. */
const FLOOR = 1 / 1024;
const RATE = 10 * Math.LN2;

/** The elastic parameters. */
export interface ElasticOptions {
  /** Peak excursion a ≥ 1, in units of the distance; default 1. */
  readonly amplitude?: number;
  /** Oscillation period p > 0, in units of progress; default 0.3. */
  readonly period?: number;
}

/** The "in" curve for amplitude a and period p; s is the phase that makes it 1 at x = 1. */
function curve(a: number, p: number): EasingFunction {
  const w = TAU / p;
  const s = Math.asin(1 / a) / w;
  // x = 1 is pinned (a·sin(asin(1/a)) can be 1 ± 1 ulp); `+ 0` turns the −0 at x = 0 into 0.
  return (x) =>
    x === 1 ? 1 : (a * (2 ** (10 * (x - 1)) - FLOOR) * Math.sin((s + 1 - x) * w)) / (1 - FLOOR) + 0;
}

/** Its exact derivative: a·(ln 2¹⁰·g·sin φ − w·(g − 2⁻¹⁰)·cos φ)/(1 − 2⁻¹⁰), g = 2^(10(x−1)). */
function slope(a: number, p: number): EasingFunction {
  const w = TAU / p;
  const s = Math.asin(1 / a) / w;
  return (x) => {
    const g = 2 ** (10 * (x - 1));
    const phase = (s + 1 - x) * w;
    return (a * (RATE * g * Math.sin(phase) - w * (g - FLOOR) * Math.cos(phase))) / (1 - FLOOR);
  };
}

/**
 * The elastic easing with a chosen amplitude and period, as `'in'` (default), `'out'`,
 * `'in-out'` or `'out-in'`.
 * @throws {RangeError} if `amplitude` < 1 (the phase asin(1/a) does not exist; Penner and d3
 * silently use 1 instead, we refuse) or `period` is not a finite number > 0.
 * {TypeError} for a bad variant.
 */
export function elastic(
  { amplitude = 1, period = 0.3 }: ElasticOptions = {},
  variant: Variant = 'in',
): EasingFunction {
  assertFinite('elastic', 'amplitude', amplitude);
  if (!(amplitude >= 1)) rangeError('elastic', 'amplitude', 'a finite number ≥ 1', amplitude);
  assertPositive('elastic', 'period', period);
  return shape('elastic', curve(amplitude, period), slope(amplitude, period), variant);
}

// Built from literal arguments, so that a bundler drops whichever of the four is not imported.
const f = /*#__PURE__*/ curve(1, 0.3);
const df = /*#__PURE__*/ slope(1, 0.3);

/** Amplitude 1, period 0.3: oscillates with growing swing, then arrives at 1. */
export const elasticIn = /*#__PURE__*/ shapeIn(f, df);
/** 1 − elasticIn(1 − x): overshoots to 1.37 and rings down. */
export const elasticOut = /*#__PURE__*/ shapeOut(f, df);
/** elasticIn on the first half, its reflection on the second. */
export const elasticInOut = /*#__PURE__*/ shapeInOut(f, df);
/** elasticOut on the first half, elasticIn on the second. */
export const elasticOutIn = /*#__PURE__*/ shapeOutIn(f, df);
