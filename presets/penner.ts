/**
 * Robert Penner's easing equations (Penner 2002, "Robert Penner's Programming Macromedia Flash
 * MX", ch. 7), each as `…In`, `…Out`, `…InOut` and `…OutIn` built from its "in" curve f:
 * out(x) = 1 − f(1 − x), inOut(x) = f(2x)/2 then 1 − f(2 − 2x)/2, outIn the other way round.
 *
 * Every curve returns exactly 0 at 0 and exactly 1 at 1 (expo included: it is normalised, see
 * `expoIn`), and registers its exact derivative dy/dx. Outside [0, 1] the formulas continue.
 */
import type { EasingFunction } from '../src/easing/index';
import { assertPositive } from '../src/internal/assert';
import type { Variant } from './shape';
import { shape, shapeIn, shapeInOut, shapeOut, shapeOutIn } from './shape';

const HALF_PI = Math.PI / 2;
/** 2¹⁰ − 1: expo's normaliser, so that (2^(10x) − 1)/1023 is exactly 0 at 0 and 1 at 1. */
const EXPO_SPAN = 1023;
/** d/dx 2^(10x) = 10·ln 2·2^(10x). */
const EXPO_RATE = 10 * Math.LN2;

/**
 * The power curve x^exponent, or one of its other shapes.
 *
 * in(x) = x^e; derivative e·x^(e−1) (infinite at 0 when e < 1). `power(2)` is `quadIn`,
 * `power(3, 'out')` is `cubicOut`, and so on. Like d3's `easePolyIn.exponent(e)`.
 * @param exponent e > 0 (finite).
 * @param variant `'in'` (default), `'out'`, `'in-out'` or `'out-in'`.
 * @throws {RangeError} if `exponent` is not a finite number > 0. {TypeError} for a bad variant.
 */
export function power(exponent: number, variant: Variant = 'in'): EasingFunction {
  assertPositive('power', 'exponent', exponent);
  const e = exponent;
  return shape(
    'power',
    (x) => x ** e,
    (x) => e * x ** (e - 1),
    variant,
  );
}

const quad = (x: number) => x * x;
const dQuad = (x: number) => 2 * x;
const cubic = (x: number) => x * x * x;
const dCubic = (x: number) => 3 * x * x;
const quart = (x: number) => x * x * x * x;
const dQuart = (x: number) => 4 * x * x * x;
const quint = (x: number) => x * x * x * x * x;
const dQuint = (x: number) => 5 * x * x * x * x;
/** 1 − cos(πx/2); at x = 1 the computed cosine is 6e−17, not 0, so 1 is returned as such. */
const sine = (x: number) => (x === 1 ? 1 : 1 - Math.cos(x * HALF_PI));
const dSine = (x: number) => HALF_PI * Math.sin(x * HALF_PI);
const expo = (x: number) => (2 ** (10 * x) - 1) / EXPO_SPAN;
const dExpo = (x: number) => (EXPO_RATE * 2 ** (10 * x)) / EXPO_SPAN;
const circ = (x: number) => 1 - Math.sqrt(1 - x * x);
const dCirc = (x: number) => x / Math.sqrt(1 - x * x);

/** x². */
export const quadIn = /*#__PURE__*/ shapeIn(quad, dQuad);
/** 1 − (1 − x)². */
export const quadOut = /*#__PURE__*/ shapeOut(quad, dQuad);
/** 2x² below ½, 1 − 2(1 − x)² above. */
export const quadInOut = /*#__PURE__*/ shapeInOut(quad, dQuad);
/** quadOut on the first half, quadIn on the second. */
export const quadOutIn = /*#__PURE__*/ shapeOutIn(quad, dQuad);

/** x³. */
export const cubicIn = /*#__PURE__*/ shapeIn(cubic, dCubic);
/** 1 − (1 − x)³. */
export const cubicOut = /*#__PURE__*/ shapeOut(cubic, dCubic);
/** 4x³ below ½, 1 − 4(1 − x)³ above. */
export const cubicInOut = /*#__PURE__*/ shapeInOut(cubic, dCubic);
/** cubicOut on the first half, cubicIn on the second. */
export const cubicOutIn = /*#__PURE__*/ shapeOutIn(cubic, dCubic);

/** x⁴. */
export const quartIn = /*#__PURE__*/ shapeIn(quart, dQuart);
/** 1 − (1 − x)⁴. */
export const quartOut = /*#__PURE__*/ shapeOut(quart, dQuart);
/** 8x⁴ below ½, 1 − 8(1 − x)⁴ above. */
export const quartInOut = /*#__PURE__*/ shapeInOut(quart, dQuart);
/** quartOut on the first half, quartIn on the second. */
export const quartOutIn = /*#__PURE__*/ shapeOutIn(quart, dQuart);

/** x⁵. */
export const quintIn = /*#__PURE__*/ shapeIn(quint, dQuint);
/** 1 − (1 − x)⁵. */
export const quintOut = /*#__PURE__*/ shapeOut(quint, dQuint);
/** 16x⁵ below ½, 1 − 16(1 − x)⁵ above. */
export const quintInOut = /*#__PURE__*/ shapeInOut(quint, dQuint);
/** quintOut on the first half, quintIn on the second. */
export const quintOutIn = /*#__PURE__*/ shapeOutIn(quint, dQuint);

/** 1 − cos(πx/2). */
export const sineIn = /*#__PURE__*/ shapeIn(sine, dSine);
/** 1 − sineIn(1 − x) = sin(πx/2) up to rounding. */
export const sineOut = /*#__PURE__*/ shapeOut(sine, dSine);
/** (1 − cos πx)/2 up to rounding. */
export const sineInOut = /*#__PURE__*/ shapeInOut(sine, dSine);
/** sineOut on the first half, sineIn on the second. */
export const sineOutIn = /*#__PURE__*/ shapeOutIn(sine, dSine);

/**
 * (2^(10x) − 1)/1023: Penner's 2^(10(x−1)) rescaled so that it is exactly 0 at 0 and 1 at 1
 * without a special case (as d3-ease does); differs from Penner's by at most 2⁻¹⁰ ≈ 0.00098.
 */
export const expoIn = /*#__PURE__*/ shapeIn(expo, dExpo);
/** 1 − expoIn(1 − x). */
export const expoOut = /*#__PURE__*/ shapeOut(expo, dExpo);
/** expoIn on the first half, its reflection on the second. */
export const expoInOut = /*#__PURE__*/ shapeInOut(expo, dExpo);
/** expoOut on the first half, expoIn on the second. */
export const expoOutIn = /*#__PURE__*/ shapeOutIn(expo, dExpo);

/** 1 − √(1 − x²), a quarter circle; derivative x/√(1 − x²), infinite at x = 1. NaN outside [−1, 1]. */
export const circIn = /*#__PURE__*/ shapeIn(circ, dCirc);
/** √(1 − (1 − x)²) up to rounding. */
export const circOut = /*#__PURE__*/ shapeOut(circ, dCirc);
/** circIn on the first half, its reflection on the second. */
export const circInOut = /*#__PURE__*/ shapeInOut(circ, dCirc);
/** circOut on the first half, circIn on the second. */
export const circOutIn = /*#__PURE__*/ shapeOutIn(circ, dCirc);

/** Alias of `circIn` (d3-ease's name): the same function. */
export const circleIn = circIn;
/** Alias of `circOut`. */
export const circleOut = circOut;
/** Alias of `circInOut`. */
export const circleInOut = circInOut;
/** Alias of `circOutIn`. */
export const circleOutIn = circOutIn;
