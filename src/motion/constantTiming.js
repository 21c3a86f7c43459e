/**
 * One speed all the way: today's car. duration = length / speed.
 * @param {number} length px, ≥ 0 @param {{ speed: number }} profile speed px/s, > 0
 * @returns {import('./createTiming.js').Timing}
 */
export function constantTiming(length, { speed }) {
  positive(speed, 'speed');
  return {
    duration: length / speed,
    distanceAt: (t) => Math.min(length, Math.max(0, speed * t)),
    timeAt: (d) => Math.min(length, Math.max(0, d)) / speed,
    speedAt: () => (length > 0 ? speed : 0),
    velocityAt: (t) => (length > 0 && t >= 0 && t <= length / speed ? speed : 0),
  };
}

/** @param {unknown} v @param {string} name */
export function positive(v, name) {
  if (typeof v !== 'number' || !Number.isFinite(v)) throw new TypeError(`${name} must be a finite number, got ${String(v)}`);
  if (!(v > 0)) throw new RangeError(`${name} must be > 0, got ${v}`);
  return v;
}

/**
 * The velocity of a timing whose distance only grows (all but an overshooting easing): the
 * speed at the distance reached then, 0 outside the pass.
 * @param {Pick<import('./createTiming.js').Timing, 'duration' | 'distanceAt' | 'speedAt'>} timing
 * @returns {(t: number) => number} px/s at t s
 */
export const forwardVelocity = (timing) => (t) => (t < 0 || t > timing.duration ? 0 : timing.speedAt(timing.distanceAt(t)));
