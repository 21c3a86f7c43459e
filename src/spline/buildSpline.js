import { computeCoefficients } from './coefficients.js';
import { readKnots, readPoints } from './readPoints.js';
import { resolveOptions } from './resolveOptions.js';
import { isClosed, segmentCount } from './segmentCount.js';

/**
 * @typedef {object} Spline
 * @property {Float64Array} xy control points [x0, y0, …], a private copy
 * @property {import('./readPoints.js').Knots} knots the points' own values (τ_k), private copies
 * @property {number} n number of control points
 * @property {number} segments number of cubic segments
 * @property {boolean} closed whether the curve really is closed (closed asked and n ≥ 3)
 * @property {Float64Array} coeffs STRIDE numbers per segment (see computeCoefficients)
 * @property {import('./resolveOptions.js').ResolvedOptions} options
 */

/**
 * Validates the input once and computes every segment's polynomial: the shared starting point
 * of the Bézier form, the arc-length path and local updates.
 * @param {ArrayLike<import('./readPoints.js').PointLike>} points never mutated; `{x, y, tension}` gives that knot its own τ
 * @param {import('./resolveOptions.js').SplineOptions} [options]
 * @returns {Spline}
 */
export function buildSpline(points, options) {
  const opts = resolveOptions(options);
  const xy = readPoints(points);
  const knots = readKnots(points);
  const n = xy.length >> 1;
  return {
    xy,
    knots,
    n,
    segments: segmentCount(n, opts.closed),
    closed: isClosed(n, opts.closed),
    coeffs: computeCoefficients(xy, opts, undefined, 0, Infinity, 0, knots),
    options: opts,
  };
}
