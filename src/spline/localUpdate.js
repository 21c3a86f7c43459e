import { computeCoefficients } from './coefficients.js';
import { curveFamily } from './curveFamilies.js';
import { CURVE_OPTION } from './curveOptions.js';
import { finishSamples, writeSamples } from './sampleSpline.js';

/**
 * The segments whose shape depends on control point `index`: k − 2 … k + 1 (its tangent
 * enters the two segments that end or start at it, and the neighbours' tangents enter the next
 * ones). Wraps on a closed curve, clipped on an open one; phantom end points are covered
 * because they depend only on p₀, p₁ and pₙ₋₂, pₙ₋₁.
 * The reach is the Cardinal family's; other families pass their own (see curveFamilies.js).
 * @param {number} index control point index, 0 ≤ index < n
 * @param {number} segments number of segments
 * @param {boolean} closed
 * @param {number} [before] segments before the point's index that it reaches (2)
 * @param {number} [after] segments after (1)
 * @returns {number[]} distinct segment indices, ascending, at most before + after + 1
 */
export function affectedSegments(index, segments, closed, before = 2, after = 1) {
  // A reach without bound (a global family): every segment, without the search below, which is
  // quadratic in the count (0.3 s a drag frame at 20 000 points).
  if (before === Infinity || after === Infinity) return Array.from({ length: Math.max(0, segments) }, (_, k) => k);
  /** @type {number[]} */
  const out = [];
  // Clamped, so that a family whose reach is every segment (Infinity) visits each once.
  const lo = Math.max(index - before, closed ? index - segments + 1 : 0);
  const hi = Math.min(index + after, closed ? lo + segments - 1 : segments - 1);
  for (let k = lo; k <= hi; k++) {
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
  const family = curveFamily(spline.options.curve);
  const changed = affectedSegments(index, spline.segments, spline.closed, family.reachBefore, family.reachAfter);
  recompute(spline, changed);
  return changed;
}

/**
 * Gives one knot of a built spline its own value of a per-knot option (today τ), or takes it
 * away, and recomputes only the segments that value enters. Updated in place.
 * @param {import('./buildSpline.js').Spline} spline
 * @param {number} index 0 ≤ index < spline.n
 * @param {'tension' | 'continuity' | 'bias'} key a per-knot option (see KNOT_OPTIONS)
 * @param {number | undefined} value in the option's range; undefined: the knot uses the option again
 * @returns {number[]} the segments that changed
 * @throws {RangeError | TypeError} on a bad index, key or value
 */
export function setKnotValue(spline, index, key, value) {
  if (!Number.isInteger(index) || index < 0 || index >= spline.n) {
    throw new RangeError(`index must be an integer in [0, ${spline.n - 1}], got ${index}`);
  }
  const row = CURVE_OPTION[key];
  if (!row?.perKnot) throw new RangeError(`${key} is not a per-knot option`);
  const { min, max } = /** @type {{min: number, max: number}} */ (row.limit);
  if (value !== undefined && (typeof value !== 'number' || !(value >= min && value <= max))) {
    throw new RangeError(`${key} must be a number in [${min}, ${max}], got ${value}`);
  }
  const knots = { ...spline.knots };
  let values = knots[key];
  if (values == null) {
    if (value === undefined) return [];
    values = new Float64Array(spline.n).fill(NaN);
  }
  values[index] = value === undefined ? NaN : value;
  // A spline whose last own value went away is the plain case again, with its fast path.
  knots[key] = values.some((v) => v === v) ? values : null;
  spline.knots = knots;
  const family = curveFamily(spline.options.curve);
  const changed = affectedSegments(index, spline.segments, spline.closed, family.knotReachBefore, family.knotReachAfter);
  recompute(spline, changed);
  return changed;
}

/** @param {import('./buildSpline.js').Spline} spline @param {number[]} changed */
function recompute(spline, changed) {
  if (curveFamily(spline.options.curve).global) {
    computeCoefficients(spline.xy, spline.options, spline.coeffs, 0, Infinity, 0, spline.knots);
  } else for (const k of changed) computeCoefficients(spline.xy, spline.options, spline.coeffs, k, k, 0, spline.knots);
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
  if (spline.n >= 2) finishSamples(spline.xy, spline.options, samples, spline.coeffs);
  return samples;
}
