// The public API of the spline core: pure functions, plain numbers in, typed arrays out, no DOM.
export { DEFAULTS, END_CONDITIONS, PARAMETRIZATIONS } from './defaults.js';
export { resolveOptions } from './resolveOptions.js';
export { readPoints } from './readPoints.js';
export { cardinalMatrix } from './cardinalMatrix.js';
export { computeCoefficients, STRIDE } from './coefficients.js';
export { segmentGeometry } from './geometry.js';
export { segmentCount, isClosed } from './segmentCount.js';
export { pointOnSegment, tangentOnSegment, secondDerivativeOnSegment, curvatureOnSegment } from './evaluate.js';
export { sampleSpline, sampleCount, sampleBuilt } from './sampleSpline.js';
export { buildSpline } from './buildSpline.js';
export { splineToBezier, coefficientsToBezier } from './splineToBezier.js';
export { splineToSvgPath } from './splineToSvgPath.js';
export { createPath, createPathFromSpline, updatePath } from './createPath.js';
export { headingAt } from './heading.js';
export { affectedSegments, moveSplinePoint, updateSamples } from './localUpdate.js';
