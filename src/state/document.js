import { DEFAULTS, PARAMETRIZATIONS } from '../spline/index.js';
import { LIMITS } from './limits.js';
import { show, UserError, valueOf } from './userError.js';

/**
 * Format tag and version of saved and exported work; bump the version on any schema change,
 * and keep reading the older ones. 2: the view gained showNumbers (version 1 files open with
 * its default).
 */
export const FORMAT = 'cardinal-path-studio';
export const VERSION = 2;
/** Versions this app reads. */
export const READS_VERSIONS = Object.freeze([1, 2]);

/**
 * @typedef {object} Doc the undoable part of the state: the curve and its settings
 * @property {ReadonlyArray<Readonly<{x: number, y: number}>>} points CSS px of the canvas
 * @property {number} tension τ ∈ [0, 1]
 * @property {number} grain integer ∈ [1, 100]
 * @property {boolean} closed
 * @property {'duplicate' | 'reflect'} ends
 * @property {number} alpha 0, 0.5 or 1
 */

/**
 * @typedef {object} View display settings: saved with the work, not undoable
 * @property {boolean} showSamples the interpolated sample points (the lab's "show points")
 * @property {boolean} showPolygon the control polygon
 * @property {boolean} showTangents tangent vectors at the control points
 * @property {boolean} showHandles the Bézier handles
 * @property {boolean} showPhantoms the phantom end points
 * @property {'exact' | 'polyline'} drawMode exact Bézier curve, or the polyline through the samples
 * @property {boolean} compare ghost curves for τ = 0, 0.25, 0.5, 0.75, 1
 * @property {boolean} showCar the car on the path
 * @property {boolean} showNumbers the control points' names p₀ … pₙ₋₁ (since version 2)
 */

/** @type {Readonly<View>} */
export const DEFAULT_VIEW = Object.freeze({
  showSamples: false,
  showPolygon: true,
  showTangents: false,
  showHandles: false,
  showPhantoms: false,
  drawMode: 'exact',
  compare: false,
  showCar: true,
  showNumbers: false,
});

/** @param {ReadonlyArray<{x: number, y: number}>} points @returns {Doc} */
export function makeDoc(points, settings = {}) {
  return freezeDoc({
    points,
    tension: DEFAULTS.tension,
    grain: DEFAULTS.grain,
    closed: DEFAULTS.closed,
    ends: DEFAULTS.ends,
    alpha: DEFAULTS.alpha,
    ...settings,
  });
}

/** @param {Doc} doc @returns {Doc} */
function freezeDoc(doc) {
  return Object.freeze({ ...doc, points: Object.freeze(doc.points.map((p) => Object.freeze({ x: p.x, y: p.y }))) });
}

/**
 * Checks a candidate document (from a file, the URL, storage or setState) and returns a clean,
 * frozen copy. Nothing is coerced silently: anything wrong throws with its place and value.
 * @param {unknown} value
 * @returns {Doc}
 * @throws {Error} e.g. "points[3].y is not a finite number (got "abc")"
 */
export function validateDoc(value) {
  if (!isPlainObject(value)) {
    throw new UserError('doc.notObject', { got: valueOf(value) }, `the document must be an object, got ${show(value)}`);
  }
  const v = /** @type {Record<string, unknown>} */ (value);
  const { points } = v;
  if (!Array.isArray(points)) {
    throw new UserError('points.notArray', { got: valueOf(points) }, `points must be an array, got ${show(points)}`);
  }
  if (points.length > LIMITS.maxPoints) {
    throw new UserError(
      'points.tooMany',
      { count: points.length, limit: LIMITS.maxPoints },
      `too many points: ${points.length}, the limit is ${LIMITS.maxPoints}`,
    );
  }
  const clean = points.map((p, i) => {
    let x, y;
    if (Array.isArray(p) && p.length === 2) [x, y] = p;
    else if (isPlainObject(p)) ({ x, y } = /** @type {{x: unknown, y: unknown}} */ (p));
    else throw new UserError('point.notPoint', { index: i, got: valueOf(p) }, `points[${i}] must be {x, y}, got ${show(p)}`);
    return { x: coordinate(x, `points[${i}].x`), y: coordinate(y, `points[${i}].y`) };
  });
  const tension = number(v.tension ?? DEFAULTS.tension, 'tension', LIMITS.tension.min, LIMITS.tension.max);
  // Whole first: for 0.5 "a whole number" is the real problem, not the range.
  if (typeof v.grain === 'number' && Number.isFinite(v.grain) && !Number.isInteger(v.grain)) {
    throw new UserError('grain.notWhole', { got: valueOf(v.grain) }, `grain must be a whole number, got ${show(v.grain)}`);
  }
  const grain = number(v.grain ?? DEFAULTS.grain, 'grain', LIMITS.grain.min, LIMITS.grain.max);
  const closed = v.closed ?? DEFAULTS.closed;
  if (typeof closed !== 'boolean') {
    throw new UserError('closed.notBoolean', { got: valueOf(closed) }, `closed must be true or false, got ${show(closed)}`);
  }
  const ends = v.ends ?? DEFAULTS.ends;
  if (ends !== 'duplicate' && ends !== 'reflect') {
    throw new UserError('ends.invalid', { got: valueOf(ends) }, `ends must be "duplicate" or "reflect", got ${show(ends)}`);
  }
  const alpha = v.alpha ?? DEFAULTS.alpha;
  if (!(/** @type {number[]} */ (Object.values(PARAMETRIZATIONS)).includes(/** @type {number} */ (alpha)))) {
    throw new UserError(
      'alpha.invalid',
      { got: valueOf(alpha) },
      `alpha must be 0 (uniform), 0.5 (centripetal) or 1 (chordal), got ${show(alpha)}`,
    );
  }
  const segments = closed && clean.length >= 3 ? clean.length : Math.max(0, clean.length - 1);
  const samples = segments * grain + 1;
  if (samples > LIMITS.maxSamples) {
    throw new UserError(
      'samples.tooMany',
      { points: clean.length, grain, samples, limit: LIMITS.maxSamples },
      `${clean.length} points at grain ${grain} make ${samples} samples, the limit is ${LIMITS.maxSamples}`,
    );
  }
  return freezeDoc({ points: clean, tension, grain, closed, ends, alpha: /** @type {number} */ (alpha) });
}

/**
 * True when two documents are the same work: the same points and the same settings.
 * @param {Doc} a @param {Doc} b
 */
export function sameDoc(a, b) {
  if (a === b) return true;
  if (a.points.length !== b.points.length) return false;
  for (const key of /** @type {(keyof Doc)[]} */ (['tension', 'grain', 'closed', 'ends', 'alpha'])) {
    if (a[key] !== b[key]) return false;
  }
  return a.points.every((p, i) => p.x === b.points[i].x && p.y === b.points[i].y);
}

/**
 * @param {unknown} value
 * @returns {View} a clean copy; unknown or bad entries fall back to the defaults (display only)
 */
export function validateView(value) {
  const out = { ...DEFAULT_VIEW };
  if (!isPlainObject(value)) return out;
  const v = /** @type {Record<string, unknown>} */ (value);
  for (const key of /** @type {(keyof View)[]} */ (Object.keys(DEFAULT_VIEW))) {
    const given = v[key];
    if (key === 'drawMode') {
      if (given === 'exact' || given === 'polyline') out.drawMode = given;
    } else if (typeof given === 'boolean') {
      /** @type {Record<string, unknown>} */ (out)[key] = given;
    }
  }
  return Object.freeze(out);
}

/**
 * The saved and exported form: versioned, self-describing.
 * @param {Doc} doc @param {View} view
 */
export function serialize(doc, view) {
  return {
    format: FORMAT,
    version: VERSION,
    points: doc.points.map((p) => ({ x: p.x, y: p.y })),
    tension: doc.tension,
    grain: doc.grain,
    closed: doc.closed,
    ends: doc.ends,
    alpha: doc.alpha,
    view: { ...view },
  };
}

/**
 * Reads the saved form back.
 * @param {unknown} value parsed JSON
 * @returns {{ doc: Doc, view: View }}
 * @throws {Error} saying what is wrong: not ours, another version, or a bad field
 */
export function deserialize(value) {
  if (!isPlainObject(value)) {
    throw new UserError(
      'file.notObject',
      { got: valueOf(value) },
      `not a Cardinal Path Studio file: expected a JSON object, got ${show(value)}`,
    );
  }
  const v = /** @type {Record<string, unknown>} */ (value);
  if (v.format !== FORMAT) {
    throw new UserError(
      'file.wrongFormat',
      { got: valueOf(v.format), expected: FORMAT },
      `not a Cardinal Path Studio file: "format" is ${show(v.format)}, expected "${FORMAT}"`,
    );
  }
  if (!READS_VERSIONS.includes(/** @type {number} */ (v.version))) {
    const newer = typeof v.version === 'number' && v.version > VERSION;
    const reads = READS_VERSIONS.join(', ');
    throw new UserError(
      newer ? 'file.newerVersion' : 'file.badVersion',
      { version: valueOf(v.version), reads },
      `${newer ? 'made by a newer version of the app: ' : ''}unsupported version ${show(v.version)}: this app reads versions ${READS_VERSIONS.join(' and ')}`,
    );
  }
  return { doc: validateDoc(v), view: validateView(v.view) };
}

/** @param {unknown} v @param {string} where */
function coordinate(v, where) {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new UserError('coord.notFinite', { where, got: valueOf(v) }, `${where} is not a finite number (got ${show(v)})`);
  }
  if (Math.abs(v) > LIMITS.maxCoordinate) {
    throw new UserError(
      'coord.outOfRange',
      { where, value: v, limit: LIMITS.maxCoordinate },
      `${where} is ${v}, outside ±${LIMITS.maxCoordinate}`,
    );
  }
  return v;
}

/** @param {unknown} v @param {string} name @param {number} min @param {number} max */
function number(v, name, min, max) {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new UserError('number.notNumber', { name, got: valueOf(v) }, `${name} must be a number, got ${show(v)}`);
  }
  if (v < min || v > max) {
    throw new UserError('number.outOfRange', { name, min, max, value: v }, `${name} must be in [${min}, ${max}], got ${v}`);
  }
  return v;
}

/** @param {unknown} v */
function isPlainObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/** A value as English text for messages (one formatter, in userError.js). */
export { show };
