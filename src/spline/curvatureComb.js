import { curvatureOnSegment, dxAt, dyAt, vanishingSpeed, xAt, yAt } from './evaluate.js';
import { STRIDE } from './stride.js';

/**
 * @typedef {object} Comb the curvature along a path, segment by segment
 * @property {number} perSegment samples per segment, less one: u = 0, 1/perSegment, …, 1
 * @property {Float64Array} xy the samples [x, y, …], world units; each segment's own, so a joint
 *   appears twice (the end of one segment, the start of the next) and a jump of κ shows there
 * @property {Float64Array} normal the unit normal (−y′, x′)/|P′| at each sample
 * @property {Float64Array} kappa signed curvature κ, 1/px (positive turning clockwise on screen);
 *   the centre of curvature lies at xy + normal/κ
 * @property {Float64Array} s arc length from the start of the path at each sample, px
 */

/**
 * Samples the curvature of a path for its comb and its κ(s) plot: perSegment + 1 samples on
 * every segment, at equal steps of u, both ends included. Finite everywhere: where the tangent
 * vanishes, κ and the normal are the limits from inside the segment.
 * @param {import('./createPath.js').Path} path
 * @param {number} perSegment ≥ 1, an integer
 * @returns {Comb}
 */
export function curvatureComb(path, perSegment) {
  const { spline } = path;
  const count = spline.segments * (perSegment + 1);
  const comb = {
    perSegment,
    xy: new Float64Array(2 * count),
    normal: new Float64Array(2 * count),
    kappa: new Float64Array(count),
    s: new Float64Array(count),
  };
  for (let k = 0, i = 0; k < spline.segments; k++) {
    for (let j = 0; j <= perSegment; j++, i++) {
      const u = j / perSegment;
      comb.xy[2 * i] = xAt(spline.coeffs, STRIDE * k, u);
      comb.xy[2 * i + 1] = yAt(spline.coeffs, STRIDE * k, u);
      normalAt(spline.coeffs, k, u, comb.normal, 2 * i);
      comb.kappa[i] = curvatureOnSegment(spline.coeffs, k, u);
      comb.s[i] = path.distanceAt(k, u);
    }
  }
  return comb;
}

/**
 * The unit normal (−y′, x′)/|P′| at u, written at out[o], out[o + 1]; where P′ vanishes, the
 * direction from a little way inside the segment (halving steps), and (0, 0) on a segment
 * with no length at all.
 * @param {Float64Array} coeffs @param {number} k @param {number} u
 * @param {Float64Array} out @param {number} o
 */
function normalAt(coeffs, k, u, out, o) {
  const c = STRIDE * k;
  // The side curvatureOnSegment takes its limit from: before u, except at the very start.
  const side = u > 0 ? -1 : 1;
  for (let h = 0; h < 1; h = h === 0 ? 1e-6 : h * 2) {
    const at = Math.min(1, Math.max(0, u + side * h));
    const dx = dxAt(coeffs, c, at);
    const dy = dyAt(coeffs, c, at);
    const speed = Math.hypot(dx, dy);
    if (speed > vanishingSpeed(coeffs, c)) {
      out[o] = -dy / speed;
      out[o + 1] = dx / speed;
      return;
    }
  }
  out[o] = 0;
  out[o + 1] = 0;
}
