import { speedAt } from './evaluate.js';

// 5-point Gauss–Legendre on [−1, 1]: exact for polynomials of degree ≤ 9.
const NODES = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const WEIGHTS = [0.5688888888888889, 0.47862867049936647, 0.47862867049936647, 0.23692688505618908, 0.23692688505618908];

// Deep enough to resolve a cusp's kink to ~1e-9 of the piece; bounded so that no input,
// however degenerate, can make the recursion explode (2^depth pieces at worst).
const MAX_DEPTH = 16;
// Two sums closer than this are equal as far as doubles can tell; asking for more never ends.
const ROUNDING = 1e-14;

/**
 * ∫ₐᵇ |P′(u)| du on one segment by 5-point Gauss–Legendre: the arc length of that piece.
 * @param {Float64Array} coeffs @param {number} o segment offset (STRIDE·k)
 * @param {number} a @param {number} b 0 ≤ a ≤ b ≤ 1
 */
export function gaussLength(coeffs, o, a, b) {
  const h = (b - a) / 2;
  const mid = (a + b) / 2;
  let sum = 0;
  for (let i = 0; i < 5; i++) sum += WEIGHTS[i] * speedAt(coeffs, o, mid + h * NODES[i]);
  return sum * h;
}

/**
 * Adaptive Gauss–Legendre arc length: splits [a, b] until the two halves agree with the whole
 * to `tol` (absolute). The speed √(x′² + y′²) is smooth except near cusps, where it has a kink;
 * only there does the recursion go deep.
 * @param {Float64Array} coeffs @param {number} o segment offset
 * @param {number} a @param {number} b 0 ≤ a ≤ b ≤ 1
 * @param {number} tol absolute tolerance, in the points' units
 * @param {number} [whole] gaussLength(coeffs, o, a, b) when the caller has it already
 * @returns {number} arc length
 */
export function adaptiveLength(coeffs, o, a, b, tol, whole = gaussLength(coeffs, o, a, b)) {
  return refine(coeffs, o, a, b, whole, tol, 0);
}

/**
 * @param {Float64Array} coeffs @param {number} o @param {number} a @param {number} b
 * @param {number} whole @param {number} tol @param {number} depth
 * @returns {number}
 */
function refine(coeffs, o, a, b, whole, tol, depth) {
  const m = (a + b) / 2;
  const left = gaussLength(coeffs, o, a, m);
  const right = gaussLength(coeffs, o, m, b);
  const both = left + right;
  if (depth >= MAX_DEPTH || Math.abs(both - whole) <= Math.max(tol, ROUNDING * both)) return both;
  return refine(coeffs, o, a, m, left, tol / 2, depth + 1) + refine(coeffs, o, m, b, right, tol / 2, depth + 1);
}
