import { DEFAULTS, PARAMETRIZATIONS } from '../spline/index.js';
import { LIMITS } from './limits.js';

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
  if (!isPlainObject(value)) throw new Error(`the document must be an object, got ${show(value)}`);
  const v = /** @type {Record<string, unknown>} */ (value);
  const { points } = v;
  if (!Array.isArray(points)) throw new Error(`points must be an array, got ${show(points)}`);
  if (points.length > LIMITS.maxPoints) {
    throw new Error(`too many points: ${points.length}, the limit is ${LIMITS.maxPoints}`);
  }
  const clean = points.map((p, i) => {
    let x, y;
    if (Array.isArray(p) && p.length === 2) [x, y] = p;
    else if (isPlainObject(p)) ({ x, y } = /** @type {{x: unknown, y: unknown}} */ (p));
    else throw new Error(`points[${i}] must be {x, y}, got ${show(p)}`);
    return { x: coordinate(x, `points[${i}].x`), y: coordinate(y, `points[${i}].y`) };
  });
  const tension = number(v.tension ?? DEFAULTS.tension, 'tension', LIMITS.tension.min, LIMITS.tension.max);
  const grain = number(v.grain ?? DEFAULTS.grain, 'grain', LIMITS.grain.min, LIMITS.grain.max);
  if (!Number.isInteger(grain)) throw new Error(`grain must be a whole number, got ${show(grain)}`);
  const closed = v.closed ?? DEFAULTS.closed;
  if (typeof closed !== 'boolean') throw new Error(`closed must be true or false, got ${show(closed)}`);
  const ends = v.ends ?? DEFAULTS.ends;
  if (ends !== 'duplicate' && ends !== 'reflect') throw new Error(`ends must be "duplicate" or "reflect", got ${show(ends)}`);
  const alpha = v.alpha ?? DEFAULTS.alpha;
  if (!(/** @type {number[]} */ (Object.values(PARAMETRIZATIONS)).includes(/** @type {number} */ (alpha)))) {
    throw new Error(`alpha must be 0 (uniform), 0.5 (centripetal) or 1 (chordal), got ${show(alpha)}`);
  }
  const segments = closed && clean.length >= 3 ? clean.length : Math.max(0, clean.length - 1);
  if (segments * grain + 1 > LIMITS.maxSamples) {
    throw new Error(
      `${clean.length} points at grain ${grain} make ${segments * grain + 1} samples, the limit is ${LIMITS.maxSamples}`,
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
  if (!isPlainObject(value)) throw new Error(`not a Cardinal Path Studio file: expected a JSON object, got ${show(value)}`);
  const v = /** @type {Record<string, unknown>} */ (value);
  if (v.format !== FORMAT)
    throw new Error(`not a Cardinal Path Studio file: "format" is ${show(v.format)}, expected "${FORMAT}"`);
  if (!READS_VERSIONS.includes(/** @type {number} */ (v.version))) {
    const newer = typeof v.version === 'number' && v.version > VERSION;
    throw new Error(
      `${newer ? 'made by a newer version of the app: ' : ''}unsupported version ${show(v.version)}: this app reads versions ${READS_VERSIONS.join(' and ')}`,
    );
  }
  return { doc: validateDoc(v), view: validateView(v.view) };
}

/** @param {unknown} v @param {string} where */
function coordinate(v, where) {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`${where} is not a finite number (got ${show(v)})`);
  if (Math.abs(v) > LIMITS.maxCoordinate) throw new Error(`${where} is ${v}, outside ±${LIMITS.maxCoordinate}`);
  return v;
}

/** @param {unknown} v @param {string} name @param {number} min @param {number} max */
function number(v, name, min, max) {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new Error(`${name} must be a number, got ${show(v)}`);
  if (v < min || v > max) throw new Error(`${name} must be in [${min}, ${max}], got ${v}`);
  return v;
}

/** @param {unknown} v */
function isPlainObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/**
 * A value as text for messages, short and never markup (messages go to textContent).
 * @param {unknown} v
 */
export function show(v) {
  if (v === undefined) return 'nothing';
  if (typeof v === 'number') return String(v);
  if (Array.isArray(v)) return `a list of ${v.length}`;
  if (v !== null && typeof v === 'object') return 'an object';
  const s = JSON.stringify(v) ?? String(v);
  return s.length > 40 ? s.slice(0, 40) + '…' : s;
}
