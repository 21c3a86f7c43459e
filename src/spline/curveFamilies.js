import { cardinalCoefficients } from './cardinalCoefficients.js';
import { showValue } from './showValue.js';

/**
 * The curve families: how each forms the per-segment coefficients from the points, the options
 * and the per-knot values, and which segments a change at one knot reaches. Everything that
 * reads coefficients (sampling, the Bézier form, SVG, arc length, heading, local updates) goes
 * through computeCoefficients and never asks which family made them. Adding a family is a
 * file with its coefficient function, a row here and a value in the `curve` option's row.
 *
 * @typedef {object} CurveFamily
 * @property {(xy: Float64Array, opts: import('./resolveOptions.js').ResolvedOptions, out?: Float64Array,
 *   first?: number, last?: number, base?: number, knots?: import('./readPoints.js').Knots) => Float64Array} coefficients
 *   see cardinalCoefficients for the contract
 * @property {number} reachBefore a moved point k changes segments k − reachBefore … k + reachAfter
 * @property {number} reachAfter
 * @property {number} knotReachBefore a per-knot value at k changes segments k − knotReachBefore … k + knotReachAfter
 * @property {number} knotReachAfter
 */

/** @type {Readonly<Record<string, CurveFamily>>} */
export const CURVE_FAMILIES = Object.freeze({
  // A point enters the tangents of its neighbours, so segments k − 2 … k + 1; its own τ only
  // its own tangent, so the two segments that meet at it.
  cardinal: Object.freeze({
    coefficients: cardinalCoefficients,
    reachBefore: 2,
    reachAfter: 1,
    knotReachBefore: 1,
    knotReachAfter: 0,
  }),
});

/**
 * @param {string} curve a value of the `curve` option
 * @returns {CurveFamily}
 */
export function curveFamily(curve) {
  const family = CURVE_FAMILIES[curve];
  if (!family) throw new RangeError(`there is no curve family ${showValue(curve)}`);
  return family;
}
