import { bSplineCoefficients } from './bSplineCoefficients.js';
import { cardinalCoefficients } from './cardinalCoefficients.js';
import { kochanekBartelsCoefficients } from './kochanekBartelsCoefficients.js';
import { naturalCoefficients } from './naturalCoefficients.js';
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
 * @property {boolean} interpolates the curve passes through the control points (its ends are
 *   the first and last point exactly); a B-spline only passes near them
 * @property {boolean} global every segment depends on every point: computed all at once, never
 *   a few segments at a time (a natural spline's solve is O(n) per call)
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
    interpolates: true,
    global: false,
  }),
  // The Cardinal's reach: a knot's t, c and b enter its own two tangents only.
  'kochanek-bartels': Object.freeze({
    coefficients: kochanekBartelsCoefficients,
    reachBefore: 2,
    reachAfter: 1,
    knotReachBefore: 1,
    knotReachAfter: 0,
    interpolates: true,
    global: false,
  }),
  // The same four points per segment as the Cardinal, another matrix; no per-knot value enters it.
  'b-spline': Object.freeze({
    coefficients: bSplineCoefficients,
    reachBefore: 2,
    reachAfter: 1,
    knotReachBefore: 0,
    knotReachAfter: -1,
    interpolates: false,
    global: false,
  }),
  // One tridiagonal solve over all the points: a move reaches every segment.
  natural: Object.freeze({
    coefficients: naturalCoefficients,
    reachBefore: Infinity,
    reachAfter: Infinity,
    knotReachBefore: 0,
    knotReachAfter: -1,
    interpolates: true,
    global: true,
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
