import { buildSpline } from './buildSpline.js';
import { STRIDE } from './coefficients.js';

/**
 * The exact cubic Bézier form of every segment: b₀ = p_k, b₁ = p_k + m_k/3,
 * b₂ = p_{k+1} − m_{k+1}/3, b₃ = p_{k+1}, where m are the segment's end tangents dP/du.
 * Computed from the same polynomials the evaluator uses, so both draw one curve.
 * @param {ArrayLike<import('./readPoints.js').PointLike>} points
 * @param {import('./resolveOptions.js').SplineOptions} [options]
 * @returns {Float64Array} 8 numbers per segment: [b0x, b0y, b1x, b1y, b2x, b2y, b3x, b3y, …];
 *   empty for fewer than 2 points
 */
export function splineToBezier(points, options) {
  return coefficientsToBezier(buildSpline(points, options));
}

/**
 * The Bézier form of a built spline, into `out` when it is large enough.
 * @param {import('./buildSpline.js').Spline} spline
 * @param {Float64Array} [out] 8·segments numbers, reused when large enough
 * @param {Iterable<number>} [which] only these segments (after moveSplinePoint); default all
 * @returns {Float64Array}
 */
export function coefficientsToBezier(spline, out, which) {
  const { coeffs, segments, xy, n, closed } = spline;
  const target = out && out.length >= 8 * segments ? out : new Float64Array(8 * segments);
  for (const k of which ?? range(segments)) {
    const o = STRIDE * k;
    const next = closed ? (k + 1) % n : k + 1;
    for (let axis = 0; axis < 2; axis++) {
      const a = coeffs[o + 4 * axis],
        b = coeffs[o + 4 * axis + 1],
        c = coeffs[o + 4 * axis + 2];
      // End points are copied from the control points, not recomputed, so joints match exactly.
      const p0 = xy[2 * k + axis];
      const p1 = xy[2 * next + axis];
      const m0 = c; // P′(0)
      const m1 = 3 * a + 2 * b + c; // P′(1)
      target[8 * k + axis] = p0;
      target[8 * k + 2 + axis] = p0 + m0 / 3;
      target[8 * k + 4 + axis] = p1 - m1 / 3;
      target[8 * k + 6 + axis] = p1;
    }
  }
  return target;
}

/** @param {number} n */
function* range(n) {
  for (let k = 0; k < n; k++) yield k;
}
