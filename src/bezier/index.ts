export {
  type ArcLength,
  type ArcLengthOptions,
  arcLength,
  DEFAULT_ARC_ACCURACY,
} from './arc-length';
export { type CatmullRomOptions, catmullRom } from './catmull-rom';
export { type ContinuityLevel, continuity, type JoinContinuity } from './continuity';
export { CubicBezier } from './cubic-bezier-class';
export { bezierCurvature, bezierDerivative, bezierNormal, bezierTangent } from './derivative';
export { type Bounds, bezierBounds, bezierExtrema, type Extrema } from './extrema';
export { type Frame, type Frames, type FramesOptions, frames, type MutableFrame } from './frames';
export { type HermiteOptions, hermite } from './hermite';
export { bezierLength, DEFAULT_LENGTH_ACCURACY } from './length';
export { type NaturalSplineOptions, naturalSpline } from './natural-spline';
export {
  bezierNearest,
  type NearestOptions,
  type NearestResult,
  nearest,
  type PathNearestResult,
} from './nearest';
export { moveKnot, type PathOptions, path, setHandle, setMode } from './path';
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
