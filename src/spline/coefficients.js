import { curveFamily } from './curveFamilies.js';
import { NO_KNOTS } from './readPoints.js';

export { STRIDE } from './stride.js';

/**
 * Per-segment polynomial coefficients of P(u) = a·u³ + b·u² + c·u + d, u ∈ [0, 1], for x and y,
 * stored as [ax, bx, cx, dx, ay, by, cy, dy] per segment, by the family `opts.curve` names
 * (see curveFamilies.js; the Cardinal one is cardinalCoefficients).
 *
 * @param {Float64Array} xy control points [x0, y0, …]
 * @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} [out] receives STRIDE·segmentCount numbers; allocated when absent or short
 * @param {number} [first] first segment to compute (default 0)
 * @param {number} [last] last segment to compute, inclusive (default the last one)
 * @param {number} [base] segment stored at offset 0 of out (default 0): lets a caller compute
 *   a block of segments into a small buffer that stays in cache
 * @param {import('./readPoints.js').Knots} [knots] per-knot values (see readKnots)
 * @returns {Float64Array} out (or the new array)
 */
export function computeCoefficients(xy, opts, out, first = 0, last = Infinity, base = 0, knots = NO_KNOTS) {
  return curveFamily(opts.curve).coefficients(xy, opts, out, first, last, base, knots);
}
