import { buildSpline } from './buildSpline.js';
import { STRIDE } from './coefficients.js';
import { curveFamily } from './curveFamilies.js';
import { xAt, yAt } from './evaluate.js';

/**
 * The exact cubic Bézier form of every segment: b₀ = P(0), b₁ = b₀ + P′(0)/3,
 * b₂ = b₃ − P′(1)/3, b₃ = P(1); for a family through its points P(0) = p_k and P(1) = p_{k+1}.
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
  // A B-spline only passes near its points: its joints are the segments' own P(0).
  const through = curveFamily(spline.options.curve).interpolates;
  for (const k of which ?? range(segments)) {
    const o = STRIDE * k;
    const next = closed ? (k + 1) % n : k + 1;
    for (let axis = 0; axis < 2; axis++) {
      const a = coeffs[o + 4 * axis],
        b = coeffs[o + 4 * axis + 1],
        c = coeffs[o + 4 * axis + 2];
      // End points are copied (from the control points, or the next segment's start), not
      // recomputed, so joints match exactly.
      const p0 = through ? xy[2 * k + axis] : coeffs[o + 4 * axis + 3];
      const p1 = through ? xy[2 * next + axis] : endOf(coeffs, k, segments, closed, axis);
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

/**
 * Where segment k of a curve that does not pass through its points ends: the next segment's
 * start (a closed curve's last one: the first's), the open curve's last one at P(1).
 * @param {Float64Array} coeffs @param {number} k @param {number} segments @param {boolean} closed @param {number} axis 0 x, 1 y
 */
function endOf(coeffs, k, segments, closed, axis) {
  if (k + 1 < segments || closed) return coeffs[STRIDE * ((k + 1) % segments) + 4 * axis + 3];
  return (axis === 0 ? xAt : yAt)(coeffs, STRIDE * k, 1);
}

/** @param {number} n */
function* range(n) {
  for (let k = 0; k < n; k++) yield k;
}
