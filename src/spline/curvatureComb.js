import { curvatureOnSegment, xAt, yAt } from './evaluate.js';
import { headingAt } from './heading.js';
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
 * vanishes, κ is the limit from inside the segment and the normal follows the car's heading.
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
      // The direction of travel, defined where P′ vanishes too (headingAt), turned a quarter.
      const heading = headingAt(spline.coeffs, spline.segments, spline.closed, k, u);
      comb.normal[2 * i] = -Math.sin(heading);
      comb.normal[2 * i + 1] = Math.cos(heading);
      comb.kappa[i] = curvatureOnSegment(spline.coeffs, k, u);
      comb.s[i] = path.distanceAt(k, u);
    }
  }
  return comb;
}
