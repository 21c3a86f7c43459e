import { computeCoefficients, STRIDE } from './coefficients.js';
import { curveFamily } from './curveFamilies.js';
import { xAt, yAt } from './evaluate.js';
import { readKnots, readPoints } from './readPoints.js';
import { resolveOptions } from './resolveOptions.js';
import { isClosed, segmentCount } from './segmentCount.js';

// Reused between calls so that sampling into a caller's `out` allocates nothing per frame.
/** @type {Float64Array<ArrayBufferLike>} */
let xyScratch = new Float64Array(0);
/** @type {Record<string, Float64Array>} */
const knotScratch = {};
// Segments are computed and sampled in blocks, so that their coefficients stay in the L1 cache.
const BLOCK = 128;
const block = new Float64Array(STRIDE * BLOCK);

/**
 * Number of samples sampleSpline returns for n control points.
 * @param {number} n control points, ≥ 0
 * @param {import('./resolveOptions.js').SplineOptions} [options]
 * @returns {number} 0, 1, (n − 1)·grain + 1 open, n·grain + 1 closed
 */
export function sampleCount(n, options) {
  const opts = resolveOptions(options);
  if (n <= 1) return n;
  return segmentCount(n, opts.closed) * opts.grain + 1;
}

/**
 * Samples the Cardinal spline through `points` at u = j/grain, j = 0 … grain − 1, in every
 * segment, then adds the final point: the last control point of an open curve (which the lab's
 * loop left out), or the first point again on a closed one.
 *
 * @param {ArrayLike<import('./readPoints.js').PointLike>} points control points, never mutated;
 *   `{x, y, tension}` gives that knot its own τ
 * @param {import('./resolveOptions.js').SplineOptions} [options] see DEFAULTS
 * @param {Float64Array} [out] filled and returned as a subarray view when large enough
 * @returns {Float64Array} [x0, y0, x1, y1, …], sampleCount(n, options) points
 * @throws {TypeError | RangeError} on bad points or options, naming the place and the value
 */
export function sampleSpline(points, options, out) {
  const opts = resolveOptions(options);
  // Keep the scratch at the size of the last input, so that sampling the same points again and
  // again reads them from one exact array.
  const size = points !== null && typeof points === 'object' ? 2 * points.length : -1;
  const xy = readPoints(points, xyScratch.length === size ? xyScratch : undefined);
  xyScratch = xy;
  const knots = readKnots(points, knotScratch);
  const n = xy.length >> 1;
  const count = n <= 1 ? n : segmentCount(n, opts.closed) * opts.grain + 1;
  const target = fit(out, 2 * count);
  if (n === 0) return target;
  if (n === 1) {
    target[0] = xy[0];
    target[1] = xy[1];
    return target;
  }
  sampleInBlocks(xy, opts, target, segmentCount(n, opts.closed), knots);
  finishSamples(xy, opts, target);
  return target;
}

/**
 * @param {Float64Array} xy @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} target @param {number} segments @param {import('./readPoints.js').Knots} knots
 */
function sampleInBlocks(xy, opts, target, segments, knots) {
  const grain = opts.grain;
  if (curveFamily(opts.curve).global) {
    // A global family solves for every segment at once; a block at a time would solve n/BLOCK times.
    writeSamples(computeCoefficients(xy, opts, undefined, 0, Infinity, 0, knots), grain, target, 0, segments - 1);
    return;
  }
  for (let first = 0; first < segments; first += BLOCK) {
    const last = Math.min(segments, first + BLOCK) - 1;
    computeCoefficients(xy, opts, block, first, last, first, knots);
    writeSamples(block, grain, target, first, last, first);
  }
}

/**
 * Evaluates segments first … last into their slots of a sample buffer (grain samples each,
 * segment k starting at sample k·grain). Horner's rule on precomputed coefficients.
 * @param {Float64Array} coeffs per-segment coefficients
 * @param {number} grain samples per segment, integer ≥ 1
 * @param {Float64Array} target sample buffer
 * @param {number} first first segment, inclusive
 * @param {number} last last segment, inclusive
 * @param {number} [base] segment whose coefficients are at offset 0 of coeffs (default 0)
 */
export function writeSamples(coeffs, grain, target, first, last, base = 0) {
  const inv = 1 / grain;
  let w = 2 * first * grain;
  // Horner on hoisted locals, written out: through xAt/yAt (evaluate.js) every sample reloads four
  // coefficients, and `npm run bench` measured sampleSpline (out), N = 100000, grain 20 / 100, at
  // 174 / 252 → 74 / 104 M samples/s (medians of 4 alternating runs). A scalar cubic(a, b, c, d, u)
  // on these locals was still 4–14 % slower (16 alternating runs). Same operation order as xAt.
  for (let k = first; k <= last; k++) {
    const o = STRIDE * (k - base);
    const ax = coeffs[o],
      bx = coeffs[o + 1],
      cx = coeffs[o + 2],
      dx = coeffs[o + 3];
    const ay = coeffs[o + 4],
      by = coeffs[o + 5],
      cy = coeffs[o + 6],
      dy = coeffs[o + 7];
    target[w++] = dx;
    target[w++] = dy;
    for (let j = 1; j < grain; j++) {
      const u = j * inv;
      target[w++] = ((ax * u + bx) * u + cx) * u + dx;
      target[w++] = ((ay * u + by) * u + cy) * u + dy;
    }
  }
}

/**
 * Writes the closing sample: the last control point (open) or the first sample again (closed),
 * exactly, not as P(1) with its rounding; for a family that only passes near its points (the
 * B-spline), the last segment's P(1) itself (from `coeffs`, or computed when not given).
 * @param {Float64Array} xy @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} target @param {Float64Array} [coeffs] every segment's, when known
 */
export function finishSamples(xy, opts, target, coeffs) {
  const end = target.length - 2;
  const n = xy.length >> 1;
  if (isClosed(n, opts.closed)) {
    target[end] = target[0];
    target[end + 1] = target[1];
  } else if (curveFamily(opts.curve).interpolates) {
    target[end] = xy[xy.length - 2];
    target[end + 1] = xy[xy.length - 1];
  } else {
    const k = segmentCount(n, opts.closed) - 1;
    const [c, o] = coeffs ? [coeffs, STRIDE * k] : [computeCoefficients(xy, opts, undefined, k, k, k), 0];
    target[end] = xAt(c, o, 1);
    target[end + 1] = yAt(c, o, 1);
  }
}

/**
 * Samples a built spline into `out` (reused when large enough), as sampleSpline does.
 * @param {import('./buildSpline.js').Spline} spline
 * @param {Float64Array} [out]
 * @returns {Float64Array} [x0, y0, …]
 */
export function sampleBuilt(spline, out) {
  const { n, segments, xy } = spline;
  const { grain } = spline.options;
  const count = n <= 1 ? n : segments * grain + 1;
  const target = fit(out, 2 * count);
  if (n === 1) {
    target[0] = xy[0];
    target[1] = xy[1];
  } else if (n >= 2) {
    writeSamples(spline.coeffs, grain, target, 0, segments - 1);
    finishSamples(xy, spline.options, target, spline.coeffs);
  }
  return target;
}

/**
 * `out` itself when it has exactly `size` numbers, a view of its start when it has more,
 * a new array when it is missing or too short.
 * @param {Float64Array | undefined} out @param {number} size
 */
function fit(out, size) {
  if (!out || out.length < size) return new Float64Array(size);
  return out.length === size ? out : out.subarray(0, size);
}
