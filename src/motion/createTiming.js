import { constantTiming } from './constantTiming.js';
import { easedTiming } from './easedTiming.js';
import { keysTiming } from './keysTiming.js';
import { limitsTiming } from './limitsTiming.js';

/**
 * @typedef {object} Timing one pass along a path, start to end (one lap when closed)
 * @property {number} duration s, ≥ 0
 * @property {(t: number) => number} distanceAt px from the start at t s into the pass (t clamped to [0, duration])
 * @property {(distance: number) => number} timeAt s at which the pass first reaches a distance (px, clamped)
 * @property {(distance: number) => number} speedAt px/s at a distance
 * @property {(t: number) => number} velocityAt px/s at t s into the pass, signed (< 0 while an
 *   overshooting easing comes back; 0 outside [0, duration]): what a frame's speed is, which
 *   speedAt cannot say where a distance is passed twice
 * @property {(distance: number) => string} [limitAt] which limit holds the speed there ('limits' only)
 */

/**
 * @typedef {{ kind: 'constant', speed: number }
 *   | { kind: 'eased', duration: number, easing: string }
 *   | { kind: 'keys', speeds: ArrayLike<number> }
 *   | { kind: 'limits', maxSpeed: number, maxLateral: number, maxAccel: number, maxDecel: number }} TimingProfile
 *   px/s, s, a CSS easing, px/s per control point, px/s and px/s² (all > 0)
 */

/**
 * The timing profiles, one row each: the kind, what it needs, and what makes it.
 * @type {Readonly<Record<string, { fields: readonly string[], make: (path: import('../spline/createPath.js').Path, profile: any) => Timing }>>}
 */
export const TIMING_KINDS = Object.freeze({
  constant: { fields: ['speed'], make: (path, p) => constantTiming(path.length, p) },
  eased: { fields: ['duration', 'easing'], make: (path, p) => easedTiming(path.length, p) },
  keys: { fields: ['speeds'], make: keysTiming },
  limits: { fields: ['maxSpeed', 'maxLateral', 'maxAccel', 'maxDecel'], make: limitsTiming },
});

/**
 * How the car moves along a path in time: exact by arc length, for one of the profiles.
 * @param {import('../spline/createPath.js').Path} path as createPath returns it
 * @param {TimingProfile} profile
 *   { kind: 'constant', speed } · { kind: 'eased', duration, easing } · { kind: 'keys', speeds }
 *   · { kind: 'limits', maxSpeed, maxLateral, maxAccel, maxDecel }: s, px, px/s, px/s²
 * @returns {Timing}
 * @throws {TypeError | RangeError} naming the field and its value
 */
export function createTiming(path, profile) {
  if (!profile || typeof profile !== 'object') throw new TypeError(`timing must be an object, got ${String(profile)}`);
  const row = Object.hasOwn(TIMING_KINDS, profile.kind) ? TIMING_KINDS[profile.kind] : null;
  if (!row)
    throw new TypeError(`timing kind must be one of ${Object.keys(TIMING_KINDS).join(', ')}, got ${String(profile.kind)}`);
  return row.make(path, profile);
}
