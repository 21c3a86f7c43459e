import { show, UserError, valueOf } from '../state/userError.js';
/**
 * The car's settings and their defaults, in one place (the UI reads its sliders from here).
 * Speed in CSS px per second of screen time; size is the car's length in CSS px.
 */
export const CAR_DEFAULTS = Object.freeze({
  speed: 200,
  loop: /** @type {'once' | 'loop' | 'pingpong'} */ ('loop'),
  mode: /** @type {'arc' | 'lab'} */ ('arc'),
  size: 48,
});

export const CAR_LIMITS = Object.freeze({
  speed: Object.freeze({ min: 10, max: 1000 }),
  size: Object.freeze({ min: 16, max: 160 }),
});

/** Longest step the car takes, in s: a hidden tab or a debugger pause must not make it jump. */
export const MAX_DT = 0.1;

/**
 * @typedef {object} Car
 * @property {number} fraction position as a fraction of the path's length, ∈ [0, 1]; edits of
 *   the path keep it, so the car stays at the same fraction of the new curve
 * @property {1 | -1} direction +1 towards the end, −1 back (ping-pong)
 * @property {number} heading the last heading, radians, unwrapped (continuous across ±π)
 * @property {boolean} playing
 * @property {number} speed px/s, ∈ [10, 1000]
 * @property {'once' | 'loop' | 'pingpong'} loop what happens at the end
 * @property {'arc' | 'lab'} mode by arc length, or the lab's N samples per frame
 * @property {number} size length in px, ∈ [16, 160]
 */

/** @param {Partial<Car>} [settings] @returns {Car} */
export function createCar(settings = {}) {
  return Object.freeze({
    fraction: 0,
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
  /** @type {Partial<Car>} */
  const out = {};
  if (value.speed !== undefined) out.speed = inRange(value.speed, 'speed', CAR_LIMITS.speed);
  if (value.size !== undefined) out.size = inRange(value.size, 'size', CAR_LIMITS.size);
  if (value.loop !== undefined) {
    if (value.loop !== 'once' && value.loop !== 'loop' && value.loop !== 'pingpong') {
      throw new UserError(
        'car.loop',
        { got: valueOf(value.loop) },
        `loop must be "once", "loop" or "pingpong", got ${show(value.loop)}`,
      );
    }
    out.loop = value.loop;
  }
  if (value.mode !== undefined) {
    if (value.mode !== 'arc' && value.mode !== 'lab')
      throw new UserError('car.mode', { got: valueOf(value.mode) }, `mode must be "arc" or "lab", got ${show(value.mode)}`);
    out.mode = value.mode;
  }
  return out;
}

/** @param {unknown} v @param {string} name @param {{min: number, max: number}} range */
function inRange(v, name, range) {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < range.min || v > range.max) {
    throw new UserError(
      'number.outOfRange',
      { name, min: range.min, max: range.max, value: valueOf(v) },
      `${name} must be a number in [${range.min}, ${range.max}], got ${show(v)}`,
    );
  }
  return v;
}
