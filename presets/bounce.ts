/**
 * Penner's bounce: four parabolic arcs of a ball dropped on the floor, each bounce a quarter
 * the height of the previous one.
 *
 * bounceOut(x) = k·(x − c)² + h on the arcs [0, 4/11), [4/11, 8/11), [8/11, 10/11), [10/11, 1]
 * with centres c = 0, 6/11, 9/11, 21/22, heights h = 0, 3/4, 15/16, 63/64 and k = (11/4)² =
 * 7.5625; derivative 2k·(x − c). bounceIn(x) = 1 − bounceOut(1 − x). Exact ends.
 */
import type { EasingFunction } from '../src/easing/index';
import { withDerivative } from '../src/easing/index';
import { shapeInOut, shapeOut, shapeOutIn } from './shape';

/** (11/4)²: the parabola's curvature, so that the first arc reaches 1 at x = 4/11. */
const K = 7.5625;

/** The centre of the arc containing x (no allocation: this runs every frame). */
const centre = (x: number): number =>
  x < 4 / 11 ? 0 : x < 8 / 11 ? 6 / 11 : x < 10 / 11 ? 9 / 11 : 21 / 22;
/** The height of the arc containing x. */
const height = (x: number): number =>
  x < 4 / 11 ? 0 : x < 8 / 11 ? 3 / 4 : x < 10 / 11 ? 15 / 16 : 63 / 64;

const out = (x: number): number => {
  const u = x - centre(x);
  return K * u * u + height(x);
};
const dOut = (x: number): number => 2 * K * (x - centre(x));
const bIn = (x: number) => 1 - out(1 - x);
const dIn = (x: number) => dOut(1 - x);

/** The ball dropped: bounceOut, the classic. */
export const bounceOut: EasingFunction = /*#__PURE__*/ withDerivative(out, dOut);
/** 1 − bounceOut(1 − x): bounces growing towards 1. */
export const bounceIn: EasingFunction = /*#__PURE__*/ shapeOut(out, dOut);
/** bounceIn on the first half, bounceOut on the second. */
export const bounceInOut: EasingFunction = /*#__PURE__*/ shapeInOut(bIn, dIn);
/** bounceOut on the first half, bounceIn on the second. */
export const bounceOutIn: EasingFunction = /*#__PURE__*/ shapeOutIn(bIn, dIn);
