export {
  type ArcLength,
  type ArcLengthOptions,
  arcLength,
  DEFAULT_ARC_ACCURACY,
} from './arc-length';
export { bezierCurvature, bezierDerivative, bezierNormal, bezierTangent } from './derivative';
export { type Bounds, bezierBounds, bezierExtrema, type Extrema } from './extrema';
export { type Frame, type Frames, type FramesOptions, frames, type MutableFrame } from './frames';
export { bezierLength, DEFAULT_LENGTH_ACCURACY } from './length';
export { bernstein, bezierPoint, lerp, lerpPoint } from './point';
export { bezierElevate, bezierSplit, bezierSubsegment } from './split';
export type {
  AccuracyOptions,
  BezierPath,
  Cubic,
  Curve,
  HandleMode,
  Mutable,
  Point,
  Point2,
  Point3,
} from './types';
