import { parseEasing } from './easing.js';
import { positive } from './constantTiming.js';

/** timeAt's bracket search: the pass is scanned in this many steps for the first crossing. */
const SCAN = 64;

/**
 * A set duration with a CSS easing of the distance: distance(t) = length · easing(t / duration).
 * An easing that overshoots (cubic-bezier y outside [0, 1]) takes the distance past the ends;
 * the car stays at the end of the path there. timeAt gives the first time a distance is reached.
 * @param {number} length px, ≥ 0
 * @param {{ duration: number, easing: string }} profile duration s, > 0; easing: a CSS easing function
 * @returns {import('./createTiming.js').Timing}
 */
export function easedTiming(length, { duration, easing }) {
  positive(duration, 'duration');
  const e = parseEasing(easing);
  // A path of no length takes no time, whatever the duration set.
  if (!(length > 0)) return { duration: 0, distanceAt: () => 0, timeAt: () => 0, speedAt: () => 0, velocityAt: () => 0 };
  const distanceAt = (/** @type {number} */ t) => length * e.at(Math.min(1, Math.max(0, t / duration)));
  /** @param {number} d */
  const timeAt = (d) => {
    if (!(length > 0)) return 0;
    const target = Math.min(length, Math.max(0, d));
    if (target <= distanceAt(0)) return 0;
    // The first step of the scan that reaches the target brackets it; bisection then closes in.
    let lo = 0;
    let hi = duration;
    for (let k = 1; k <= SCAN; k++) {
      const t = (duration * k) / SCAN;
      if (distanceAt(t) >= target) {
        hi = t;
        break;
      }
      lo = t;
    }
    for (let i = 0; i < 60 && hi - lo > duration * 1e-13; i++) {
      const mid = (lo + hi) / 2;
      if (distanceAt(mid) >= target) hi = mid;
      else lo = mid;
    }
    return hi;
  };
  return {
    duration,
    distanceAt,
    timeAt,
    speedAt: (d) => (length > 0 ? (length / duration) * e.slope(timeAt(d) / duration) : 0),
    // Signed: an overshoot comes back. Past an end the car waits there, so it does not move.
    velocityAt(t) {
      const d = distanceAt(t);
      if (t < 0 || t > duration || d < 0 || d > length) return 0;
      return (length / duration) * e.slope(t / duration);
    },
  };
}
