import { STRIDE } from './coefficients.js';

/**
 * Evaluators for one segment of a coefficient array (see computeCoefficients), by Horner's rule:
 * P(u) = ((a·u + b)·u + c)·u + d, P′(u) = (3a·u + 2b)·u + c, P″(u) = 6a·u + 2b.
 * u ∈ [0, 1] within the segment; results are in the points' units (per unit u for derivatives).
 *
 * This file is the one place those three formulas are written (sampleSpline's writeSamples keeps
 * a measured inline copy). xAt … ddyAt take the segment's offset o = STRIDE·k and return a plain
 * number, allocating nothing, for hot loops (heading, path points, arc length through speedAt).
 * The object-returning functions below are built on them and give bit-identical results.
 */

/** Where y's [a, b, c, d] start within a segment's STRIDE numbers [ax, bx, cx, dx, ay, by, cy, dy]. */
const Y = 4;

// One coordinate's polynomial, its [a, b, c, d] at c[i] … c[i + 3]. Keep the operation order:
// tests compare samples and path points bit for bit, and a reordered sum changes the last bit.
/** @param {ArrayLike<number>} c @param {number} i @param {number} u */
function value(c, i, u) {
  return ((c[i] * u + c[i + 1]) * u + c[i + 2]) * u + c[i + 3];
}

/** @param {ArrayLike<number>} c @param {number} i @param {number} u */
function slope(c, i, u) {
  return (3 * c[i] * u + 2 * c[i + 1]) * u + c[i + 2];
}

/** @param {ArrayLike<number>} c @param {number} i @param {number} u */
function bend(c, i, u) {
  return 6 * c[i] * u + 2 * c[i + 1];
}

/**
 * x(u) of the segment whose coefficients start at offset o.
 * @param {ArrayLike<number>} coeffs per-segment coefficients @param {number} o STRIDE·k
 * @param {number} u ∈ [0, 1] @returns {number} in the points' units
 */
export function xAt(coeffs, o, u) {
  return value(coeffs, o, u);
}

/**
 * y(u) of the segment whose coefficients start at offset o.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @returns {number} in the points' units
 */
export function yAt(coeffs, o, u) {
  return value(coeffs, o + Y, u);
}

/**
 * dx/du at u.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @returns {number} units per unit u
 */
export function dxAt(coeffs, o, u) {
  return slope(coeffs, o, u);
}

/**
 * dy/du at u.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @returns {number} units per unit u
 */
export function dyAt(coeffs, o, u) {
  return slope(coeffs, o + Y, u);
}

/**
 * d²x/du² at u.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @returns {number} units per unit u²
 */
export function ddxAt(coeffs, o, u) {
  return bend(coeffs, o, u);
}

/**
 * d²y/du² at u.
 * @param {ArrayLike<number>} coeffs @param {number} o STRIDE·k @param {number} u ∈ [0, 1]
 * @returns {number} units per unit u²
 */
export function ddyAt(coeffs, o, u) {
  return bend(coeffs, o + Y, u);
}

/**
 * @param {Float64Array} coeffs @param {number} k segment index @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function pointOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return { x: xAt(coeffs, o, u), y: yAt(coeffs, o, u) };
}

/**
 * The tangent dP/du (not normalized).
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function tangentOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return { x: dxAt(coeffs, o, u), y: dyAt(coeffs, o, u) };
}

/**
 * The second derivative d²P/du².
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 * @returns {{x: number, y: number}}
 */
export function secondDerivativeOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  return { x: ddxAt(coeffs, o, u), y: ddyAt(coeffs, o, u) };
}

/**
 * Signed curvature κ = (x′y″ − y′x″) / |P′|³, in 1/units; positive turns towards +y
 * (clockwise on a y-down screen). Finite everywhere: where the tangent vanishes (tangentVanishes:
 * a τ = 1 joint, coincident points) the ratio has no value, and what it gives is κ a step of
 * 10⁻³ in u away, on the side the curve arrives from (0 on a segment with no length at all).
 * Before, rounding left |P′| at 10⁻¹⁴ there and κ came out near −6·10²⁸.
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 */
export function curvatureOnSegment(coeffs, k, u) {
  const o = STRIDE * k;
  const floor = vanishingSpeed(coeffs, o);
  const side = u > 0 ? -1 : 1;
  // u itself first; then 10⁻³ away and nearer, never closer than rounding lets P′ be read
  // (a step of 10⁻⁶ leaves P′ at 10⁻¹⁰ relative error there, and κ divides by |P′|³).
  for (let h = 0; h > 1e-12 || h === 0; h = h === 0 ? 1e-3 : h / 2) {
    const at = Math.min(1, Math.max(0, u + side * h));
    const x1 = dxAt(coeffs, o, at);
    const y1 = dyAt(coeffs, o, at);
    const speed = Math.hypot(x1, y1);
    if (speed > floor) return (x1 * ddyAt(coeffs, o, at) - y1 * ddxAt(coeffs, o, at)) / (speed * speed * speed);
  }
  return 0;
}

/**
 * Whether the tangent vanishes at u: |P′| within rounding of zero (10⁻⁹ of the segment's own
 * scale). There the curve may turn a corner while staying C¹ (it is not G¹), and the car's
 * heading jumps: a place to mark, not a curvature to show.
 * @param {Float64Array} coeffs @param {number} k @param {number} u ∈ [0, 1]
 */
export function tangentVanishes(coeffs, k, u) {
  const o = STRIDE * k;
  return !(Math.hypot(dxAt(coeffs, o, u), dyAt(coeffs, o, u)) > vanishingSpeed(coeffs, o));
}

/** Speeds below this are rounding, not motion: 10⁻⁹ of the segment's a, b, c. @param {Float64Array} coeffs @param {number} o */
function vanishingSpeed(coeffs, o) {
  let scale = 0;
  for (const i of [0, 1, 2, 4, 5, 6]) scale += Math.abs(coeffs[o + i]);
  return 1e-9 * scale;
}

/**
 * |P′(u)|, the speed along the segment in units per unit u.
 * @param {Float64Array} coeffs @param {number} o offset of the segment (STRIDE·k) @param {number} u
 */
export function speedAt(coeffs, o, u) {
  // slope directly, one call level less than dxAt: this runs five times per Gauss–Legendre piece.
  const dx = slope(coeffs, o, u);
  const dy = slope(coeffs, o + Y, u);
  return Math.sqrt(dx * dx + dy * dy);
}
