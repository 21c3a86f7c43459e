import { TIMING_KINDS } from '../motion/createTiming.js';
import { parseEasing } from '../motion/easing.js';
import { show, UserError, valueOf } from './userError.js';

/**
 * Every timing setting, one row each: the one table that DEFAULT_TIMING, checkTiming, the file
 * and link formats and the car panel's Timing section read. The document keeps the settings of
 * every kind at once (`doc.timing`), so switching from "eased" back to "constant" finds the speed
 * that was set; `kind` says which of them drive the car (see timingProfile). Adding a setting
 * is a row here, its label in src/ui/i18n.js in both languages, and its use in src/motion/.
 *
 * @typedef {object} TimingRow
 * @property {string} key
 * @property {'enum' | 'number' | 'easing'} type
 * @property {string | number} default
 * @property {readonly string[]} [values] for 'enum'
 * @property {number} [min] @property {number} [max] accepted range, inclusive
 * @property {number} [step] the control's step
 * @property {string} [unit] i18n key of the unit shown beside the control
 * @property {readonly string[]} kinds the kinds that use it (the panel shows it for those)
 * @property {string} label i18n key
 */

/** @param {TimingRow} row */
const row = (row) => Object.freeze(row);
const KINDS = Object.freeze(Object.keys(TIMING_KINDS));

/** @type {readonly TimingRow[]} */
export const TIMING_SETTINGS = Object.freeze([
  row({ key: 'kind', type: 'enum', default: 'constant', values: KINDS, kinds: KINDS, label: 'timing.kind' }),
  // The constant speed, and the speed of every knot without its own under 'keys'.
  row({
    key: 'speed',
    type: 'number',
    default: 200,
    min: 10,
    max: 1000,
    step: 10,
    unit: 'unit.speed',
    kinds: ['constant', 'keys'],
    label: 'timing.speed',
  }),
  row({
    key: 'duration',
    type: 'number',
    default: 4,
    min: 0.1,
    max: 600,
    step: 0.1,
    unit: 'unit.s',
    kinds: ['eased'],
    label: 'timing.duration',
  }),
  row({ key: 'easing', type: 'easing', default: 'ease-in-out', kinds: ['eased'], label: 'timing.easing' }),
  row({
    key: 'maxSpeed',
    type: 'number',
    default: 400,
    min: 10,
    max: 5000,
    step: 10,
    unit: 'unit.speed',
    kinds: ['limits'],
    label: 'timing.maxSpeed',
  }),
  // Lateral acceleration v²·|κ|: what makes a tight turn slow.
  row({
    key: 'maxLateral',
    type: 'number',
    default: 800,
    min: 10,
    max: 100000,
    step: 10,
    unit: 'unit.accel',
    kinds: ['limits'],
    label: 'timing.maxLateral',
  }),
  row({
    key: 'maxAccel',
    type: 'number',
    default: 300,
    min: 10,
    max: 100000,
    step: 10,
    unit: 'unit.accel',
    kinds: ['limits'],
    label: 'timing.maxAccel',
  }),
  row({
    key: 'maxDecel',
    type: 'number',
    default: 600,
    min: 10,
    max: 100000,
    step: 10,
    unit: 'unit.accel',
    kinds: ['limits'],
    label: 'timing.maxDecel',
  }),
]);

/** The rows by key. @type {Readonly<Record<string, TimingRow>>} */
export const TIMING_SETTING = Object.freeze(Object.fromEntries(TIMING_SETTINGS.map((r) => [r.key, r])));

/**
 * @typedef {{ kind: 'constant' | 'eased' | 'keys' | 'limits', speed: number, duration: number,
 *   easing: string, maxSpeed: number, maxLateral: number, maxAccel: number, maxDecel: number }} TimingSettings
 *   px/s, s, a CSS easing function, px/s, px/s², px/s², px/s²
 */

/** @type {Readonly<TimingSettings>} */
export const DEFAULT_TIMING = Object.freeze(
  /** @type {TimingSettings} */ (Object.fromEntries(TIMING_SETTINGS.map((r) => [r.key, r.default]))),
);

/**
 * A point's own speed under 'keys', shaped as a per-knot option row (curveOptions.js) so that
 * the document, the link and the point actions treat it as they treat a point's own τ.
 * @type {import('../spline/curveOptions.js').CurveOptionRow}
 */
export const KNOT_SPEED = Object.freeze({
  key: 'speed',
  type: 'number',
  default: DEFAULT_TIMING.speed,
  limit: Object.freeze({ min: TIMING_SETTING.speed.min ?? 0, max: TIMING_SETTING.speed.max ?? 0 }),
  perKnot: true,
  label: 'timing.knotSpeed',
  share: 'v',
  control: Object.freeze({ kind: 'slider', section: 'timing', order: 0, step: 10, digits: 0 }),
});

/**
 * Checks timing settings over a base (the current ones, or the defaults): every given field
 * against its row, unknown fields refused. Nothing is coerced.
 * @param {unknown} value a partial TimingSettings
 * @param {Readonly<TimingSettings>} [base]
 * @param {string} [where] the name in messages: 'timing'
 * @returns {Readonly<TimingSettings>} frozen
 * @throws {UserError} naming the field and its value: "timing.speed must be in [10, 1000], got 0"
 */
export function checkTiming(value, base = DEFAULT_TIMING, where = 'timing') {
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    throw new UserError('timing.notObject', { got: valueOf(value) }, `${where} must be an object, got ${show(value)}`);
  }
  /** @type {Record<string, unknown>} */
  const out = { ...base };
  for (const [key, v] of Object.entries(value)) {
    const r = Object.hasOwn(TIMING_SETTING, key) ? TIMING_SETTING[key] : null;
    if (!r) throw new UserError('option.unknown', { key: valueOf(`${where}.${key}`) }, `unknown setting ${where}.${key}`);
    out[key] = checkField(r, v, `${where}.${key}`);
  }
  return Object.freeze(/** @type {TimingSettings} */ (out));
}

/** @param {TimingRow} r @param {unknown} v @param {string} name */
function checkField(r, v, name) {
  if (r.type === 'enum') {
    if (!(r.values ?? []).includes(/** @type {string} */ (v))) {
      throw new UserError(
        'option.notOneOf',
        { name, label: r.label, values: (r.values ?? []).join('|'), got: valueOf(v) },
        `${name} must be one of ${(r.values ?? []).join(', ')}, got ${show(v)}`,
      );
    }
    return v;
  }
  if (r.type === 'easing') {
    try {
      return parseEasing(v).text;
    } catch (e) {
      throw new UserError(
        'timing.easing',
        { name, label: r.label, detail: String(/** @type {Error} */ (e).message) },
        String(/** @type {Error} */ (e).message),
      );
    }
  }
  const min = r.min ?? -Infinity;
  const max = r.max ?? Infinity;
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new UserError(
      'number.notNumber',
      { name, label: r.label, got: valueOf(v) },
      `${name} must be a number, got ${show(v)}`,
    );
  }
  if (v < min || v > max) {
    throw new UserError(
      'number.outOfRange',
      { name, label: r.label, min, max, value: v },
      `${name} must be in [${min}, ${max}], got ${v}`,
    );
  }
  return v;
}

/**
 * What drives the car: the profile createTiming takes, from the settings and the points (a
 * point's own speed under 'keys', else the settings' speed).
 * @param {Readonly<TimingSettings>} timing
 * @param {ReadonlyArray<{ speed?: number }>} points
 * @returns {import('../motion/createTiming.js').TimingProfile}
 */
export function timingProfile(timing, points) {
  switch (timing.kind) {
    case 'eased':
      return { kind: 'eased', duration: timing.duration, easing: timing.easing };
    case 'keys':
      return { kind: 'keys', speeds: points.map((p) => p.speed ?? timing.speed) };
    case 'limits': {
      const { maxSpeed, maxLateral, maxAccel, maxDecel } = timing;
      return { kind: 'limits', maxSpeed, maxLateral, maxAccel, maxDecel };
    }
    default:
      return { kind: 'constant', speed: timing.speed };
  }
}

/** @param {Readonly<TimingSettings>} a @param {Readonly<TimingSettings>} b */
export function sameTiming(a, b) {
  return a === b || TIMING_SETTINGS.every((r) => /** @type {any} */ (a)[r.key] === /** @type {any} */ (b)[r.key]);
}
