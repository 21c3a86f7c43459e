import { orList } from '../spline/resolveOptions.js';
import { show, UserError, valueOf } from '../state/userError.js';
/**
 * Every car setting, one row each: the one table that CAR_DEFAULTS, validateCarSettings and the
 * car panel read. Size is the car's length in world units. How fast the car goes is not here:
 * it is the timing, part of the work (doc.timing, see src/state/timingSettings.js).
 * `label` is the i18n key of the control's label, `step` the slider's step.
 * @typedef {{ key: string, type: 'number' | 'enum', default: number | string, min?: number, max?: number,
 *   step?: number, values?: readonly string[], label: string }} CarSettingRow
 * @type {readonly CarSettingRow[]}
 */
export const CAR_SETTINGS = Object.freeze([
  // What happens at the end of the path.
  Object.freeze({ key: 'loop', type: 'enum', default: 'loop', values: ['once', 'loop', 'pingpong'], label: 'car.loop' }),
  // By arc length, or the lab's N samples per frame.
  Object.freeze({ key: 'mode', type: 'enum', default: 'arc', values: ['arc', 'lab'], label: 'car.mode' }),
  Object.freeze({ key: 'size', type: 'number', default: 48, min: 16, max: 160, step: 2, label: 'car.size' }),
]);

/** The rows by key. @type {Readonly<Record<string, CarSettingRow>>} */
export const CAR_SETTING = Object.freeze(Object.fromEntries(CAR_SETTINGS.map((r) => [r.key, r])));

export const CAR_DEFAULTS = Object.freeze(
  /** @type {{ loop: 'once' | 'loop' | 'pingpong', mode: 'arc' | 'lab', size: number }} */ (
    Object.fromEntries(CAR_SETTINGS.map((r) => [r.key, r.default]))
  ),
);

/** Longest step the car takes, in s: a hidden tab or a debugger pause must not make it jump. */
export const MAX_DT = 0.1;

/**
 * @typedef {object} Car
 * @property {number} fraction position as a fraction of the path's length, ∈ [0, 1]; edits of
 *   the path keep it, so the car stays at the same fraction of the new curve
 * @property {number | null} time s into the timing's pass where the car is (it runs back on
 *   ping-pong's return leg); null when the car was placed by distance (a scrub, the lab's
 *   stepping) and its time is to be found from `fraction`
 * @property {boolean} resync the path or the timing changed under the car (an edit, an undo):
 *   `time` is only a hint, kept where the new timing still puts the car at `fraction` (a step
 *   easing's flat, an overshoot), else found again from `fraction`
 * @property {boolean} ended a 'once' drive has reached its end: Play starts it over
 * @property {1 | -1} direction +1 towards the end, −1 back (ping-pong)
 * @property {number} heading the last heading, radians, unwrapped (continuous across ±π)
 * @property {boolean} playing
 * @property {'once' | 'loop' | 'pingpong'} loop what happens at the end
 * @property {'arc' | 'lab'} mode by arc length, or the lab's N samples per frame
 * @property {number} size length in px, ∈ [16, 160]
 */

/** @param {Partial<Car>} [settings] @returns {Car} */
export function createCar(settings = {}) {
  return Object.freeze({
    fraction: 0,
    time: null,
    resync: false,
    ended: false,
    direction: 1,
    heading: 0,
    playing: false,
    ...CAR_DEFAULTS,
    ...validateCarSettings(settings),
  });
}

/**
 * Checks car settings from storage, the UI or setState.
 * @param {Record<string, unknown>} value
 * @returns {Partial<Car>} only the settings given, checked
 * @throws {Error} naming the setting and the value
 */
export function validateCarSettings(value) {
  /** @type {Record<string, unknown>} */
  const out = {};
  for (const row of CAR_SETTINGS) {
    const v = value[row.key];
    if (v === undefined) continue;
    if (row.type === 'number') out[row.key] = inRange(v, row);
    else if (!(row.values ?? []).includes(/** @type {string} */ (v))) {
      const list = (row.values ?? []).map((x) => show(x));
      throw new UserError(
        'option.notOneOf',
        { name: row.key, label: row.label, values: (row.values ?? []).join('|'), got: valueOf(v) },
        `${row.key} must be ${orList(list)}, got ${show(v)}`,
      );
    } else out[row.key] = v;
  }
  return /** @type {Partial<Car>} */ (out);
}

/** @param {unknown} v @param {CarSettingRow} row */
function inRange(v, row) {
  const { key: name, min = -Infinity, max = Infinity } = row;
  if (typeof v !== 'number' || !Number.isFinite(v) || v < min || v > max) {
    throw new UserError(
      'number.outOfRange',
      { name, label: row.label, min, max, value: valueOf(v) },
      `${name} must be a number in [${min}, ${max}], got ${show(v)}`,
    );
  }
  return v;
}
