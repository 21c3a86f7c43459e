import { ZOOM } from '../view/camera.js';
import { LIMITS } from './limits.js';
import { show, UserError, valueOf } from './userError.js';

/**
 * The camera as a saved view setting (since document version 4): `{ x, y, zoom }`, the world
 * point at the canvas's centre and the zoom. `null` means "not chosen yet": the editor shows
 * the world as canvas CSS px (origin at the top-left), or fits the path when it would not be
 * whole on screen.
 */

/** The camera's fields: x and y within the coordinate limit, the zoom within ZOOM. */
const FIELDS = Object.freeze([
  { key: 'x', min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate, label: 'camera.x' },
  { key: 'y', min: -LIMITS.maxCoordinate, max: LIMITS.maxCoordinate, label: 'camera.y' },
  { key: 'zoom', min: ZOOM.min, max: ZOOM.max, label: 'camera.zoom' },
]);

/**
 * Checks a camera (from setState): each field a finite number in its range.
 * @param {unknown} value
 * @returns {Readonly<import('../view/camera.js').Camera>} a clean, frozen copy
 * @throws {UserError} saying which field is wrong and why (camera.zoom must be in [0.05, 50], got 90)
 */
export function checkCamera(value) {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new UserError('camera.notObject', { got: valueOf(value) }, `camera must be {x, y, zoom}, got ${show(value)}`);
  }
  const v = /** @type {Record<string, unknown>} */ (value);
  /** @type {Record<string, number>} */
  const out = {};
  for (const { key, min, max, label } of FIELDS) {
    const given = v[key];
    const name = `camera.${key}`;
    if (typeof given !== 'number' || !Number.isFinite(given)) {
      throw new UserError(
        'number.notNumber',
        { name, label, got: valueOf(given) },
        `${name} must be a number, got ${show(given)}`,
      );
    }
    if (given < min || given > max) {
      throw new UserError(
        'number.outOfRange',
        { name, label, min, max, value: given },
        `${name} must be in [${min}, ${max}], got ${given}`,
      );
    }
    out[key] = given;
  }
  return Object.freeze(/** @type {import('../view/camera.js').Camera} */ (/** @type {unknown} */ (out)));
}

/**
 * A saved camera, leniently: a damaged one is no camera (the editor fits the path), never an
 * error, as with every display setting.
 * @param {unknown} value
 * @returns {Readonly<import('../view/camera.js').Camera> | null}
 */
export function readCamera(value) {
  try {
    return value === null || value === undefined ? null : checkCamera(value);
  } catch {
    return null;
  }
}
