import { STRIDE } from './coefficients.js';

/**
 * Evaluators for one segment of a coefficient array (see computeCoefficients), by Horner's rule:
 * P(u) = ((a·u + b)·u + c)·u + d, P′(u) = (3a·u + 2b)·u + c, P″(u) = 6a·u + 2b.
 * u ∈ [0, 1] within the segment; results are in the points' units (per unit u for derivatives).
 */

/**
 * @param {Float64Array} coeffs @param {number} k segment index @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function pointOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return {
    x: ((coeffs[o] * u + coeffs[o + 1]) * u + coeffs[o + 2]) * u + coeffs[o + 3],
    y: ((coeffs[o + 4] * u + coeffs[o + 5]) * u + coeffs[o + 6]) * u + coeffs[o + 7],
  };
}

/**
 * The tangent dP/du (not normalized).
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function tangentOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return {
    x: (3 * coeffs[o] * u + 2 * coeffs[o + 1]) * u + coeffs[o + 2],
    y: (3 * coeffs[o + 4] * u + 2 * coeffs[o + 5]) * u + coeffs[o + 6],
  };
}

/**
 * The second derivative d²P/du².
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function secondDerivativeOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return { x: 6 * coeffs[o] * u + 2 * coeffs[o + 1], y: 6 * coeffs[o + 4] * u + 2 * coeffs[o + 5] };
}

/**
 * Signed curvature κ = (x′y″ − y′x″) / |P′|³, in 1/units; positive turns towards +y
 * (clockwise on a y-down screen). 0 where the tangent vanishes, never NaN.
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 */
export function curvatureOnSegment(coeffs, k, u) {
  const d1 = tangentOnSegment(coeffs, k, u);
  const d2 = secondDerivativeOnSegment(coeffs, k, u);
  const speed = Math.hypot(d1.x, d1.y);
  if (!(speed > 0)) return 0;
  return (d1.x * d2.y - d1.y * d2.x) / (speed * speed * speed);
}

/**
 * |P′(u)|, the speed along the segment in units per unit u.
 * @param {Float64Array} coeffs @param {number} o offset of the segment (STRIDE·k) @param {number} u
 */
export function speedAt(coeffs, o, u) {
  const dx = (3 * coeffs[o] * u + 2 * coeffs[o + 1]) * u + coeffs[o + 2];
  const dy = (3 * coeffs[o + 4] * u + 2 * coeffs[o + 5]) * u + coeffs[o + 6];
  return Math.sqrt(dx * dx + dy * dy);
}
