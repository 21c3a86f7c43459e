import { dxAt, dyAt } from './evaluate.js';
import { STRIDE } from './stride.js';

/**
 * The parametric speed |P′(u)| at perSegment + 1 equal steps of u on every segment (both ends
 * included, so a joint appears twice): how many px the curve moves per unit of u, which is how
 * fast a car that steps in u (the lab's) runs there.
 * @param {import('./buildSpline.js').Spline} spline
 * @param {number} perSegment ≥ 1, an integer
 * @returns {Float64Array} px per unit u, segments·(perSegment + 1) numbers
 */
export function parametricSpeed(spline, perSegment) {
  const out = new Float64Array(spline.segments * (perSegment + 1));
  for (let k = 0, i = 0; k < spline.segments; k++) {
    const o = STRIDE * k;
    for (let j = 0; j <= perSegment; j++, i++) {
      const u = j / perSegment;
      out[i] = Math.hypot(dxAt(spline.coeffs, o, u), dyAt(spline.coeffs, o, u));
    }
  }
  return out;
}
