import { DEFAULTS } from './defaults.js';

/**
 * @typedef {object} SplineOptions
 * @property {number} [tension] τ, any finite number; [0, 1] is the meaningful range.
 * @property {number} [grain] samples per segment, an integer ≥ 1.
 * @property {boolean} [closed]
 * @property {'duplicate' | 'reflect'} [ends]
 * @property {number} [alpha] α ∈ [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal.
 */

/**
 * @typedef {object} ResolvedOptions
 * @property {number} tension
 * @property {number} grain
 * @property {boolean} closed
 * @property {'duplicate' | 'reflect'} ends
 * @property {number} alpha
 */

/**
 * Merges `options` over DEFAULTS and validates every value once, so the numeric code below
 * never has to. Unknown keys are ignored: the UI passes its whole state.
 * @param {SplineOptions | undefined} options
 * @returns {ResolvedOptions} a new frozen object
 * @throws {TypeError | RangeError} naming the option and the value
 */
export function resolveOptions(options) {
  if (options === undefined || options === null) return DEFAULTS;
  // Sampling every frame passes equal options again and again: reuse the last result.
  if (
    last !== null &&
    typeof options === 'object' &&
    options.tension === last.input.tension &&
    options.grain === last.input.grain &&
    options.closed === last.input.closed &&
    options.ends === last.input.ends &&
    options.alpha === last.input.alpha
  ) {
    return last.resolved;
  }
  const resolved = validate(options);
  last = {
    input: { tension: options.tension, grain: options.grain, closed: options.closed, ends: options.ends, alpha: options.alpha },
    resolved,
  };
  return resolved;
}

/** @type {{ input: SplineOptions, resolved: ResolvedOptions } | null} */
let last = null;

/** @param {SplineOptions} options @returns {ResolvedOptions} */
function validate(options) {
  if (typeof options !== 'object') {
    throw new TypeError(`options must be an object, got ${describe(options)}`);
  }
  const tension = pick(options, 'tension');
  const grain = pick(options, 'grain');
  const closed = pick(options, 'closed');
  const ends = pick(options, 'ends');
  const alpha = pick(options, 'alpha');

  if (typeof tension !== 'number' || !Number.isFinite(tension)) {
    throw new TypeError(`tension must be a finite number, got ${describe(tension)}`);
  }
  if (typeof grain !== 'number' || !Number.isInteger(grain) || grain < 1) {
    throw new RangeError(`grain must be an integer >= 1, got ${describe(grain)}`);
  }
  if (typeof closed !== 'boolean') {
    throw new TypeError(`closed must be a boolean, got ${describe(closed)}`);
  }
  if (ends !== 'duplicate' && ends !== 'reflect') {
    throw new RangeError(`ends must be 'duplicate' or 'reflect', got ${describe(ends)}`);
  }
  if (typeof alpha !== 'number' || !(alpha >= 0 && alpha <= 1)) {
    throw new RangeError(`alpha must be a number in [0, 1] (0 uniform, 0.5 centripetal, 1 chordal), got ${describe(alpha)}`);
  }
  if (
    tension === DEFAULTS.tension &&
    grain === DEFAULTS.grain &&
    closed === DEFAULTS.closed &&
    ends === DEFAULTS.ends &&
    alpha === DEFAULTS.alpha
  ) {
    return DEFAULTS;
  }
  return Object.freeze({ tension, grain, closed, ends, alpha });
}

/**
 * @param {object} options
 * @param {keyof typeof DEFAULTS} key
 */
function pick(options, key) {
  const value = /** @type {Record<string, unknown>} */ (options)[key];
  return value === undefined ? DEFAULTS[key] : value;
}

/**
 * A short, readable rendering of a bad value for error messages.
 * @param {unknown} value
 * @returns {string}
 */
export function describe(value) {
  if (typeof value === 'string') return `'${value.length > 40 ? value.slice(0, 40) + '…' : value}'`;
  if (typeof value === 'number' || typeof value === 'boolean' || value == null) return String(value);
  if (Array.isArray(value)) return `an array of length ${value.length}`;
  return `a ${typeof value}`;
}
