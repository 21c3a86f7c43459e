import { KNOT_OPTIONS } from './curveOptions.js';
import { showValue } from './showValue.js';

/**
 * @typedef {{x: number, y: number} | [number, number] | ArrayLike<number>} PointLike
 * A control point: `{x, y}` or an `[x, y]` pair, in any unit (the app uses CSS px). An object
 * may carry per-knot values too, such as `{x, y, tension}` (see KNOT_OPTIONS).
 */

/**
 * @typedef {{ tension: Float64Array | null, continuity: Float64Array | null, bias: Float64Array | null }} Knots per-knot values, one number per point, NaN
 *   where the point has none (it uses the option); null when no point has one
 */

/** No point carries a per-knot value: null for every row of KNOT_OPTIONS. @type {Readonly<Knots>} */
export const NO_KNOTS = Object.freeze(/** @type {Knots} */ (Object.fromEntries(KNOT_OPTIONS.map((r) => [r.key, null]))));

/**
 * Validates control points and copies their coordinates into a flat array [x0, y0, x1, y1, …].
 * The input is never mutated. Reusing `scratch` keeps per-frame sampling allocation-free.
 * @param {ArrayLike<PointLike>} points
 * @param {Float64Array} [scratch] reused when it holds at least 2·points.length numbers
 * @returns {Float64Array} exactly 2·points.length numbers (a view of scratch when reused)
 * @throws {TypeError} naming the point and coordinate, e.g. `points[3].y is NaN`
 */
export function readPoints(points, scratch) {
  if (points === null || typeof points !== 'object' || typeof points.length !== 'number') {
    throw new TypeError(`points must be an array of {x, y} or [x, y], got ${showValue(points)}`);
  }
  const n = points.length;
  // The scratch itself when it fits exactly (the per-frame case: the same points again), a view
  // of it when it is larger.
  const xy =
    scratch && scratch.length >= 2 * n
      ? scratch.length === 2 * n
        ? scratch
        : scratch.subarray(0, 2 * n)
      : new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const p = points[i];
    let x, y, xName, yName;
    if (p !== null && typeof p === 'object' && !('x' in p) && typeof (/** @type {ArrayLike<number>} */ (p).length) === 'number') {
      x = /** @type {ArrayLike<number>} */ (p)[0];
      y = /** @type {ArrayLike<number>} */ (p)[1];
      xName = '[0]';
      yName = '[1]';
    } else if (p !== null && typeof p === 'object') {
      x = /** @type {{x: number}} */ (p).x;
      y = /** @type {{y: number}} */ (p).y;
      xName = '.x';
      yName = '.y';
    } else {
      throw new TypeError(`points[${i}] must be {x, y} or [x, y], got ${showValue(p)}`);
    }
    if (typeof x !== 'number' || !Number.isFinite(x)) {
      throw new TypeError(`points[${i}]${xName} ${badNumber(x)}`);
    }
    if (typeof y !== 'number' || !Number.isFinite(y)) {
      throw new TypeError(`points[${i}]${yName} ${badNumber(y)}`);
    }
    xy[2 * i] = x;
    xy[2 * i + 1] = y;
  }
  return xy;
}

/** @param {unknown} v */
function badNumber(v) {
  return typeof v === 'number' ? `is ${v}` : `must be a finite number, got ${showValue(v)}`;
}

/**
 * Validates and copies the points' own per-knot values (KNOT_OPTIONS: tension, continuity, bias) into
 * typed arrays, NaN where a point has none. A key no point uses stays null, so the common case
 * allocates nothing and the coefficient code takes its fast path.
 * @param {ArrayLike<PointLike>} points already checked by readPoints
 * @param {Record<string, Float64Array>} [scratch] arrays reused per key when they have exactly
 *   points.length numbers (per-frame sampling then allocates nothing); filled in when absent
 * @returns {Knots} NO_KNOTS when no point has a value
 * @throws {TypeError | RangeError} naming the point and field, e.g. `points[3].tension must be a number in [0, 1], got 2`
 */
export function readKnots(points, scratch) {
  /** @type {Record<string, Float64Array | null> | null} */
  let out = null;
  for (const row of KNOT_OPTIONS) {
    const { key } = row;
    const { min, max } = /** @type {{min: number, max: number}} */ (row.limit);
    /** @type {Float64Array | null} */
    let values = null;
    for (let i = 0; i < points.length; i++) {
      const v = /** @type {Record<string, unknown>} */ (points[i])[key];
      if (v === undefined) continue;
      if (typeof v !== 'number' || !(v >= min && v <= max)) {
        const Err = typeof v === 'number' && Number.isFinite(v) ? RangeError : TypeError;
        throw new Err(`points[${i}].${key} must be a number in [${min}, ${max}], got ${showValue(v)}`);
      }
      if (values === null) values = knotArray(scratch, key, points.length);
      values[i] = v;
    }
    if (values !== null) (out ??= { ...NO_KNOTS })[key] = values;
  }
  return out === null ? NO_KNOTS : /** @type {Knots} */ (/** @type {unknown} */ (out));
}

/**
 * An array of n NaN for one key: the scratch's when it fits (and then kept in it).
 * @param {Record<string, Float64Array> | undefined} scratch @param {string} key @param {number} n
 */
function knotArray(scratch, key, n) {
  const kept = scratch?.[key];
  const values = kept && kept.length === n ? kept : new Float64Array(n);
  if (scratch) scratch[key] = values;
  return values.fill(NaN);
}
