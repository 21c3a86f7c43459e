import { CURVE_OPTIONS, DEFAULTS, KNOT_OPTIONS } from '../spline/index.js';
import { orList } from '../spline/resolveOptions.js';
import { LIMITS } from './limits.js';
import { show, UserError, valueOf } from './userError.js';
import { readCamera } from './cameraSetting.js';
import { VIEW_OPTIONS } from './viewOptions.js';
import { checkTiming, DEFAULT_TIMING, KNOT_SPEED, sameTiming } from './timingSettings.js';

/**
 * Format tag and version of saved and exported work; bump the version on any schema change,
 * and keep reading the older ones. 2: the view gained showNumbers (version 1 files open with
 * its default). 3: the curve family (`curve`) and points' own values (`{x, y, tension}`);
 * older files have neither, and open as the Cardinal curve with the global τ everywhere.
 * 4: points are in world units and the view has a camera (`view.camera`), a grid (`showGrid`)
 * and snapping (`snap`); older files have none, and open at 1× with the world where the canvas
 * was (fitted when it would not show whole), without grid or snapping.
 * 5: the timing (`timing`, see timingSettings.js) and the points' own speeds (`speed`); older
 * files have neither, and open at a constant speed (an autosave's car speed, else 200 px/s).
 * 6: the Kochanek–Bartels family's continuity and bias (`continuity`, `bias`, also a point's
 * own); older files have neither, and open with both 0 (a Kochanek–Bartels curve with c = b = 0
 * is the Cardinal one) The view gained compareFamilies, showComb, combScale and showParam
 * (older files open with them off, and the comb at ×2000).
 */
export const FORMAT = 'cardinal-path-studio';
export const VERSION = 6;
/** Versions this app reads. */
export const READS_VERSIONS = Object.freeze([1, 2, 3, 4, 5, 6]);

/**
 * What a point may carry of its own: the per-knot curve options (its τ) and its speed under
 * the 'keys' timing. In table order.
 */
export const POINT_OPTIONS = Object.freeze([...KNOT_OPTIONS, KNOT_SPEED]);

/**
 * @typedef {{x: number, y: number, tension?: number, continuity?: number, bias?: number, speed?: number}} DocPoint a control point in
 *   world units (CSS px at zoom 1), with its own τ ∈ [0, 1] and its own speed (px/s) when it has
 *   them (see POINT_OPTIONS)
 *
 * @typedef {object} Doc the undoable part of the state: the curve and its settings
 * @property {ReadonlyArray<Readonly<DocPoint>>} points
 * @property {'cardinal' | 'kochanek-bartels' | 'b-spline' | 'natural'} curve the family (since version 3; 'kochanek-bartels', 'b-spline' and 'natural' are values, not fields)
 * @property {number} tension τ ∈ [0, 1]
 * @property {number} continuity Kochanek–Bartels' c ∈ [−1, 1] (since version 6)
 * @property {number} bias Kochanek–Bartels' b ∈ [−1, 1] (since version 6)
 * @property {number} grain integer ∈ [1, 100]
 * @property {boolean} closed
 * @property {'duplicate' | 'reflect'} ends
 * @property {number} alpha 0, 0.5 or 1
 * @property {Readonly<import('./timingSettings.js').TimingSettings>} timing how the car moves (since version 5)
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
 * @property {boolean} compareFamilies ghost curves of the other families, and the segments a drag changed (since version 6)
 * @property {boolean} showComb the curvature comb, κ(s) and the joints that are not G¹ (since version 6)
 * @property {number} combScale a comb tooth's length per unit κ, px² (since version 6)
 * @property {boolean} showParam ticks at equal u and at equal arc length, and |P′(u)| (since version 6)
 * @property {boolean} showCar the car on the path
 * @property {boolean} showNumbers the control points' names p₀ … pₙ₋₁ (since version 2)
 * @property {boolean} showGrid the grid and its rulers (since version 4)
 * @property {boolean} snap snapping while adding and dragging (since version 4)
 * @property {boolean} showTimeTicks ticks where the car is every tickStep s (since version 5)
 * @property {number} tickStep Δt of the ticks, s (since version 5)
 * @property {boolean} showSpeed the path coloured by the timing's speed (since version 5)
 * @property {Readonly<import('../view/camera.js').Camera> | null} camera what part of the world the
 *   canvas shows (since version 4; null: not chosen, see cameraSetting.js)
 */

/** @type {Readonly<View>} */
export const DEFAULT_VIEW = Object.freeze(
  /** @type {View} */ ({ ...Object.fromEntries(VIEW_OPTIONS.map((r) => [r.key, r.default])), camera: null }),
);

/** @param {ReadonlyArray<DocPoint>} points @param {Partial<Doc>} [settings] @returns {Doc} */
export function makeDoc(points, settings = {}) {
  return freezeDoc(/** @type {Doc} */ ({ points, ...DEFAULTS, timing: DEFAULT_TIMING, ...settings }));
}

/** @param {Doc} doc @returns {Doc} */
function freezeDoc(doc) {
  return Object.freeze({ ...doc, points: Object.freeze(doc.points.map(docPoint)) });
}

/**
 * A frozen copy of a point: x, y and its own values, nothing else.
 * @param {Readonly<DocPoint>} p
 * @returns {Readonly<DocPoint>}
 */
export function docPoint(p) {
  /** @type {DocPoint} */
  const out = { x: p.x, y: p.y };
  for (const { key } of POINT_OPTIONS) {
    const v = /** @type {Record<string, unknown>} */ (p)[key];
    if (v !== undefined) /** @type {Record<string, unknown>} */ (out)[key] = v;
  }
  return Object.freeze(out);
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
    /** @type {DocPoint} */
    const point = { x: coordinate(x, `points[${i}].x`), y: coordinate(y, `points[${i}].y`) };
    for (const row of POINT_OPTIONS) {
      const own = Array.isArray(p) ? undefined : /** @type {Record<string, unknown>} */ (p)[row.key];
      if (own !== undefined)
        /** @type {Record<string, unknown>} */ (point)[row.key] = checkOption(row, own, `points[${i}].${row.key}`);
    }
    return point;
  });
  /** @type {Record<string, unknown>} */
  const settings = {};
  for (const row of CURVE_OPTIONS) settings[row.key] = checkOption(row, v[row.key] ?? row.default, row.key);
  const grain = /** @type {number} */ (settings.grain);
  const segments = settings.closed && clean.length >= 3 ? clean.length : Math.max(0, clean.length - 1);
  const samples = segments * grain + 1;
  if (samples > LIMITS.maxSamples) {
    throw new UserError(
      'samples.tooMany',
      { points: clean.length, grain, samples, limit: LIMITS.maxSamples },
      `${clean.length} points at grain ${grain} make ${samples} samples, the limit is ${LIMITS.maxSamples}`,
    );
  }
  // Absent (a file before version 5): the defaults, the very object, so a reader can tell.
  const timing = v.timing === undefined ? DEFAULT_TIMING : checkTiming(v.timing);
  return freezeDoc(/** @type {Doc} */ (/** @type {unknown} */ ({ points: clean, ...settings, timing })));
}

/**
 * Checks one option's value against its row (the editor's limits, not the core's wider ones).
 * @param {import('../spline/curveOptions.js').CurveOptionRow} row
 * @param {unknown} v @param {string} name where it is, for the message: 'grain', 'points[3].tension'
 * @returns {unknown} the value, when it is accepted
 * @throws {UserError} saying what is wrong, with the row's label for the translated message
 */
export function checkOption(row, v, name) {
  if (row.type === 'boolean') {
    if (typeof v !== 'boolean') {
      throw new UserError(
        'option.notBoolean',
        { name, label: row.label, got: valueOf(v) },
        `${name} must be true or false, got ${show(v)}`,
      );
    }
    return v;
  }
  if (row.type === 'integer' && typeof v === 'number' && Number.isFinite(v) && !Number.isInteger(v)) {
    // Whole first: for 0.5 "a whole number" is the real problem, not the range.
    throw new UserError(
      'option.notWhole',
      { name, label: row.label, got: valueOf(v) },
      `${name} must be a whole number, got ${show(v)}`,
    );
  }
  if (row.values) {
    if (!row.values.includes(/** @type {string | number} */ (v))) {
      const list = row.values.map((x) => (row.valueNotes ? `${x} (${row.valueNotes[x]})` : show(x)));
      throw new UserError(
        'option.notOneOf',
        { name, label: row.label, values: row.values.join('|'), got: valueOf(v) },
        `${name} must be ${orList(list)}, got ${show(v)}`,
      );
    }
    return v;
  }
  const { min, max } = /** @type {{min: number, max: number}} */ (row.limit);
  return number(v, name, min, max, row.label);
}

/**
 * True when two documents are the same work: the same points and the same settings.
 * @param {Doc} a @param {Doc} b
 */
export function sameDoc(a, b) {
  if (a === b) return true;
  if (a.points.length !== b.points.length || !sameTiming(a.timing, b.timing)) return false;
  for (const { key } of CURVE_OPTIONS) {
    if (/** @type {Record<string, unknown>} */ (a)[key] !== /** @type {Record<string, unknown>} */ (b)[key]) return false;
  }
  return a.points.every((p, i) => samePoint(p, b.points[i]));
}

/**
 * The same position and the same own values.
 * @param {Readonly<DocPoint>} p @param {Readonly<DocPoint>} q
 */
export function samePoint(p, q) {
  if (p === q) return true;
  if (p.x !== q.x || p.y !== q.y) return false;
  for (const { key } of POINT_OPTIONS) {
    if (/** @type {Record<string, unknown>} */ (p)[key] !== /** @type {Record<string, unknown>} */ (q)[key]) return false;
  }
  return true;
}

/**
 * @param {unknown} value
 * @returns {View} a clean copy; unknown or bad entries fall back to the defaults (display only)
 */
export function validateView(value) {
  const out = { ...DEFAULT_VIEW };
  if (!isPlainObject(value)) return out;
  const v = /** @type {Record<string, unknown>} */ (value);
  for (const row of VIEW_OPTIONS) {
    const given = v[row.key];
    const ok = row.type === 'boolean' ? typeof given === 'boolean' : (row.values ?? []).includes(/** @type {string} */ (given));
    if (ok) /** @type {Record<string, unknown>} */ (out)[row.key] = given;
  }
  out.camera = readCamera(v.camera);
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
    points: doc.points.map((p) => ({ ...docPoint(p) })),
    ...Object.fromEntries(CURVE_OPTIONS.map((r) => [r.key, /** @type {Record<string, unknown>} */ (doc)[r.key]])),
    timing: { ...doc.timing },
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
  if (v.format === undefined) {
    throw new UserError('file.noFormat', { expected: FORMAT }, `not a Cardinal Path Studio file: it has no "format"`);
  }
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
      `${newer ? 'made by a newer version of the app: ' : ''}unsupported version ${show(v.version)}: this app reads versions ${READS_VERSIONS.slice(0, -1).join(', ')} and ${READS_VERSIONS.at(-1)}`,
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

/**
 * @param {unknown} v @param {string} name @param {number} min @param {number} max
 * @param {string} label i18n key of the option's label, for the translated message
 */
function number(v, name, min, max, label) {
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new UserError('number.notNumber', { name, label, got: valueOf(v) }, `${name} must be a number, got ${show(v)}`);
  }
  if (v < min || v > max) {
    throw new UserError(
      'number.outOfRange',
      { name, label, min, max, value: v },
      `${name} must be in [${min}, ${max}], got ${v}`,
    );
  }
  return v;
}

/** @param {unknown} v */
function isPlainObject(v) {
  return v !== null && typeof v === 'object' && !Array.isArray(v);
}

/** A value as English text for messages (one formatter, in userError.js). */
export { show };
