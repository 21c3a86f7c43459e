import { computeCoefficients } from './coefficients.js';
import { finishSamples, writeSamples } from './sampleSpline.js';

/**
 * The segments whose shape depends on control point `index`: k − 2 … k + 1 (its tangent
 * enters the two segments that end or start at it, and the neighbours' tangents enter the next
 * ones). Wraps on a closed curve, clipped on an open one; phantom end points are covered
 * because they depend only on p₀, p₁ and pₙ₋₂, pₙ₋₁.
 * @param {number} index control point index, 0 ≤ index < n
 * @param {number} segments number of segments
 * @param {boolean} closed
 * @returns {number[]} distinct segment indices, ascending, at most 4
 */
export function affectedSegments(index, segments, closed) {
  /** @type {number[]} */
  const out = [];
  for (let k = index - 2; k <= index + 1; k++) {
    const j = closed ? ((k % segments) + segments) % segments : k;
    if (j >= 0 && j < segments && !out.includes(j)) out.push(j);
  }
  return out.sort((a, b) => a - b);
}

/**
 * Moves one control point of a built spline and recomputes only the segments it influences.
 * The spline is updated in place (its arrays are reused, so a drag allocates nothing).
 * @param {import('./buildSpline.js').Spline} spline
 * @param {number} index 0 ≤ index < spline.n
 * @param {number} x finite, in the points' units
 * @param {number} y finite
 * @returns {number[]} the segments that changed (see affectedSegments)
 * @throws {RangeError | TypeError} on a bad index or coordinate
 */
export function moveSplinePoint(spline, index, x, y) {
  if (!Number.isInteger(index) || index < 0 || index >= spline.n) {
    throw new RangeError(`index must be an integer in [0, ${spline.n - 1}], got ${index}`);
  }
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new TypeError(`x is ${x}`);
  if (typeof y !== 'number' || !Number.isFinite(y)) throw new TypeError(`y is ${y}`);
  spline.xy[2 * index] = x;
  spline.xy[2 * index + 1] = y;
  const changed = affectedSegments(index, spline.segments, spline.closed);
  for (const k of changed) computeCoefficients(spline.xy, spline.options, spline.coeffs, k, k);
  return changed;
}

/**
 * Rewrites the samples of the given segments in a buffer made by sampleSpline (or sampleBuilt)
 * for the same spline and grain, and the closing sample.
 * @param {Float64Array} samples the buffer, 2·(segments·grain + 1) numbers
 * @param {import('./buildSpline.js').Spline} spline
 * @param {number[]} changed segment indices
 * @returns {Float64Array} samples
 */
export function updateSamples(samples, spline, changed) {
  const { grain } = spline.options;
  for (const k of changed) writeSamples(spline.coeffs, grain, samples, k, k);
  if (spline.n >= 2) finishSamples(spline.xy, spline.closed, samples);
  return samples;
}
