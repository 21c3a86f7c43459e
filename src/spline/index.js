// The public API of the spline core: pure functions, plain numbers in, typed arrays out, no DOM.
export { DEFAULTS, END_CONDITIONS, PARAMETRIZATIONS } from './defaults.js';
export { resolveOptions } from './resolveOptions.js';
export { readPoints, readKnots, NO_KNOTS } from './readPoints.js';
export { CURVE_OPTIONS, CURVE_OPTION, KNOT_OPTIONS } from './curveOptions.js';
export { CURVE_FAMILIES, curveFamily } from './curveFamilies.js';
export { cardinalCoefficients } from './cardinalCoefficients.js';
export { valueOf, formatValue, showValue } from './showValue.js';
export { cardinalMatrix } from './cardinalMatrix.js';
export { kochanekBartelsCoefficients } from './kochanekBartelsCoefficients.js';
export { kochanekBartelsMatrix } from './kochanekBartelsMatrix.js';
export { B_SPLINE_MATRIX, bSplineCoefficients } from './bSplineCoefficients.js';
export { naturalCoefficients, secondDerivatives } from './naturalCoefficients.js';
export { computeCoefficients, STRIDE } from './coefficients.js';
export { segmentGeometry } from './geometry.js';
export { segmentCount, isClosed } from './segmentCount.js';
export {
  pointOnSegment,
  tangentOnSegment,
  secondDerivativeOnSegment,
  curvatureOnSegment,
  tangentVanishes,
  xAt,
  yAt,
  dxAt,
  dyAt,
  ddxAt,
  ddyAt,
} from './evaluate.js';
export { sampleSpline, sampleCount, sampleBuilt } from './sampleSpline.js';
export { buildSpline } from './buildSpline.js';
export { splineToBezier, coefficientsToBezier } from './splineToBezier.js';
export { splineToSvgPath } from './splineToSvgPath.js';
export { createPath, createPathFromSpline, updatePath } from './createPath.js';
export { headingAt } from './heading.js';
export { curvatureComb } from './curvatureComb.js';
export { jointBreaks } from './jointBreaks.js';
export { parametricSpeed } from './parametricSpeed.js';
export { affectedSegments, moveSplinePoint, setKnotValue, updateSamples } from './localUpdate.js';
export { fitKnots, fitKnotsSteps } from './fitKnots.js';

/** @typedef {import('./createPath.js').Path} Path */
/** @typedef {import('./createPath.js').PathPoint} PathPoint */
/** @typedef {import('./readPoints.js').PointLike} PointLike */
/** @typedef {import('./resolveOptions.js').SplineOptions} SplineOptions */
