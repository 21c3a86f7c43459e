import { ddxAt, ddyAt, dxAt, dyAt } from './evaluate.js';

/**
 * Signed curvature κ = (x′y″ − y′x″) / |P′|³ of a segment at u, in 1/px: positive where the
 * curve turns clockwise on screen (y points down). Where |P′| vanishes (a cusp, or a segment
 * squeezed to a point) the ratio has no value at u itself; the caller asks nearby instead.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @param {number} [floor] speeds below this count as zero, px per unit u
 * @returns {number | null} κ, or null where |P′| ≤ floor
 */
export function curvatureOf(coeffs, o, u, floor = 0) {
  const dx = dxAt(coeffs, o, u);
  const dy = dyAt(coeffs, o, u);
  const speed = Math.hypot(dx, dy);
  if (!(speed > floor)) return null;
  return (dx * ddyAt(coeffs, o, u) - dy * ddxAt(coeffs, o, u)) / (speed * speed * speed);
}

/**
 * Below this speed (px per unit u) a path has no direction to bend: 1e-9 of the drawing's extent.
 * @param {{ floor: number }} path a createPath result (its floor: rounding noise, 1e-15 of the extent)
 */
export const directionFloor = (path) => path.floor * 1e6;

/**
 * κ at u, finite everywhere: where |P′| vanishes, the limit from the side the car arrives on
 * (from below u; from above at the very start), approached in halving steps.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @param {number} floor speeds below this count as zero
 * @returns {number} 1/px; 0 on a segment with no length at all
 */
export function curvatureNear(coeffs, o, u, floor) {
  const here = curvatureOf(coeffs, o, u, floor);
  if (here !== null) return here;
  const side = u > 0 ? -1 : 1;
  for (let h = 1e-3; h > 1e-12; h /= 2) {
    const k = curvatureOf(coeffs, o, Math.min(1, Math.max(0, u + side * h)), floor);
    if (k !== null) return k;
  }
  return 0;
}
