import { CURVE_OPTIONS } from './curveOptions.js';
import { DEFAULTS } from './defaults.js';
import { showValue } from './showValue.js';

/**
 * @typedef {object} SplineOptions
 * @property {'cardinal' | 'kochanek-bartels' | 'b-spline' | 'natural'} [curve] the family (see curveFamilies.js)
 * @property {number} [tension] τ, any finite number; [0, 1] is the meaningful range.
 * @property {number} [continuity] Kochanek–Bartels' c ∈ [−1, 1] (only that family reads it)
 * @property {number} [bias] Kochanek–Bartels' b ∈ [−1, 1]
 * @property {number} [grain] samples per segment, an integer ≥ 1.
 * @property {boolean} [closed]
 * @property {'duplicate' | 'reflect'} [ends]
 * @property {number} [alpha] α ∈ [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal.
 */

/**
 * @typedef {object} ResolvedOptions
 * @property {'cardinal' | 'kochanek-bartels' | 'b-spline' | 'natural'} curve
 * @property {number} tension
 * @property {number} continuity
 * @property {number} bias
 * @property {number} grain
 * @property {boolean} closed
 * @property {'duplicate' | 'reflect'} ends
 * @property {number} alpha
 */

const KEYS = CURVE_OPTIONS.map((r) => r.key);

/**
 * Merges `options` over DEFAULTS and validates every value once, so the numeric code below
 * never has to. Unknown keys are ignored: the UI passes its whole state.
 * @param {SplineOptions | undefined} options
 * @returns {ResolvedOptions} frozen: DEFAULTS itself when nothing differs, the last result again
 *   for equal options
 * @throws {TypeError | RangeError} naming the option and the value
 */
export function resolveOptions(options) {
  if (options === undefined || options === null) return DEFAULTS;
  // Sampling every frame passes equal options again and again: reuse the last result.
  if (last !== null && typeof options === 'object' && sameInput(options, last.input)) return last.resolved;
  const resolved = validate(options);
  /** @type {Record<string, unknown>} */
  const input = {};
  for (const key of KEYS) input[key] = /** @type {Record<string, unknown>} */ (options)[key];
  last = { input, resolved };
  return resolved;
}

/** @type {{ input: Record<string, unknown>, resolved: ResolvedOptions } | null} */
let last = null;

/** @param {object} options @param {Record<string, unknown>} input */
function sameInput(options, input) {
  const o = /** @type {Record<string, unknown>} */ (options);
  for (let i = 0; i < KEYS.length; i++) if (o[KEYS[i]] !== input[KEYS[i]]) return false;
  return true;
}

/** @param {SplineOptions} options @returns {ResolvedOptions} */
function validate(options) {
  if (typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${showValue(options)}`);
  }
  /** @type {Record<string, unknown>} */
  const out = {};
  let allDefault = true;
  for (const row of CURVE_OPTIONS) {
    const given = /** @type {Record<string, unknown>} */ (options)[row.key];
    const value = given === undefined ? row.default : given;
    checkCore(row, value);
    out[row.key] = value;
    if (value !== row.default) allDefault = false;
  }
  return allDefault ? DEFAULTS : /** @type {ResolvedOptions} */ (Object.freeze(out));
}

/**
 * Throws the core's English message when `value` is not what `row` accepts.
 * @param {import('./curveOptions.js').CurveOptionRow} row @param {unknown} value
 * @throws {TypeError | RangeError}
 */
export function checkCore(row, value) {
  const { key, core } = row;
  const got = `got ${showValue(value)}`;
  if (row.type === 'boolean') {
    if (typeof value !== 'boolean') throw new TypeError(`${key} must be a boolean, ${got}`);
  } else if (row.type === 'enum') {
    if (!(/** @type {readonly unknown[]} */ (row.values).includes(value))) {
      throw new RangeError(`${key} must be ${orList((row.values ?? []).map((v) => showValue(v)))}, ${got}`);
    }
  } else if (row.type === 'integer') {
    const min = core?.min ?? -Infinity;
    if (typeof value !== 'number' || !Number.isInteger(value) || value < min) {
      throw new RangeError(`${key} must be an integer >= ${min}, ${got}`);
    }
  } else if (core && Number.isFinite(core.min)) {
    if (typeof value !== 'number' || !(value >= core.min && value <= core.max)) {
      const note = row.coreNote ? ` (${row.coreNote})` : '';
      throw new RangeError(`${key} must be a number in [${core.min}, ${core.max}]${note}, ${got}`);
    }
  } else if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new TypeError(`${key} must be a finite number, ${got}`);
  }
}

/**
 * 'a', 'a or b', 'a, b or c'.
 * @param {string[]} items
 */
export function orList(items) {
  return items.length <= 1 ? items.join('') : `${items.slice(0, -1).join(', ')} or ${items[items.length - 1]}`;
}
