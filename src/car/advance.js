import { MAX_DT } from './carState.js';
import { fractionOfSample, labSamplesPerFrame, sampleIndexAt } from './labStepping.js';
import { carPose } from './carPose.js';

/**
 * One step of the car: pure, the new state from the old one, the time since the last frame,
 * the path and its timing. By arc length the car advances time — t += dt, distance =
 * timing.distanceAt(t) — so it is where the timing says whatever the grain, the sample spacing
 * or the frame rate; ping-pong's return leg runs the same timing backwards (as CSS `alternate`
 * does). In lab mode it jumps N samples per frame, as the lab did.
 * @param {import('./carState.js').Car} car
 * @param {number} dt seconds since the last frame; clamped to [0, MAX_DT]
 * @param {import('../spline/createPath.js').Path} path
 * @param {{ grain: number, timing: import('../motion/createTiming.js').Timing, speed: number }} options
 *   the grain the samples were made with and the speed (px/s) the lab's N comes from (lab mode),
 *   the timing (by arc length)
 * @returns {import('./carState.js').Car} a new car (or `car` itself when nothing moves)
 */
export function advance(car, dt, path, options) {
  if (!car.playing) return car;
  const length = path.length;
  if (!(length > 0)) return car;
  const step = Math.min(Math.max(Number.isFinite(dt) ? dt : 0, 0), MAX_DT);
  const next = car.mode === 'lab' ? labStep(car, path, options) : timedStep(car, step, path, options.timing);
  return Object.freeze({ ...next, heading: carPose(next, path).angle });
}

/**
 * @param {import('./carState.js').Car} car @param {number} step s
 * @param {import('../spline/createPath.js').Path} path @param {import('../motion/createTiming.js').Timing} timing
 */
function timedStep(car, step, path, timing) {
  const { duration } = timing;
  if (!(duration > 0)) return car;
  const from = carTime(car, path, timing);
  const end = atLoopEnd(from + car.direction * step, duration, car.direction, car.loop);
  const fraction = fractionAt(timing, end.s, path.length);
  return { ...car, fraction, time: end.s, resync: false, ended: !end.playing, direction: end.direction, playing: end.playing };
}

/**
 * @param {import('./carState.js').Car} car @param {import('../spline/createPath.js').Path} path
 * @param {{ grain: number, speed: number }} options
 */
function labStep(car, path, { grain, speed }) {
  const last = path.spline.segments * grain;
  const index = sampleIndexAt(path, grain, car.fraction) + car.direction * labSamplesPerFrame(speed);
  const end = atLoopEnd(index, last, car.direction, car.loop);
  return {
    ...car,
    fraction: fractionOfSample(path, grain, end.s),
    time: null,
    resync: false,
    ended: !end.playing,
    direction: end.direction,
    playing: end.playing,
  };
}

/**
 * Where the timing puts the car at time t of its pass, as a fraction of the length: an
 * overshooting easing (y past 1) would take it off the path's end, so it waits there; within
 * rounding of an end it is at the end, exactly.
 * @param {import('../motion/createTiming.js').Timing} timing @param {number} t s @param {number} length px, > 0
 * @returns {number} ∈ [0, 1]
 */
export function fractionAt(timing, t, length) {
  const f = Math.min(1, Math.max(0, timing.distanceAt(t) / length));
  return f > 1 - 1e-12 ? 1 : f < 1e-12 ? 0 : f;
}

/**
 * Where in the timing's pass the car is (s): its own time; when it was placed by distance, the
 * time the pass reaches its distance; after an edit, its time where the new timing still puts
 * it at its place, else found again from its place.
 * @param {import('./carState.js').Car} car @param {import('../spline/createPath.js').Path} path
 * @param {import('../motion/createTiming.js').Timing} timing
 * @returns {number} s ∈ [0, duration]
 */
export function carTime(car, path, timing) {
  const { time } = car;
  if (time === null || !(path.length > 0)) return timing.timeAt(car.fraction * path.length);
  if (!car.resync) return time;
  if (time <= timing.duration && Math.abs(fractionAt(timing, time, path.length) - car.fraction) <= 1e-9) return time;
  return timing.timeAt(car.fraction * path.length);
}

/**
 * The car at a position on [0, max] after the loop setting has acted at the path's ends: inside,
 * nothing changes; past an end it stops (once), starts over (loop; seamless on a closed curve),
 * or turns around (ping-pong, reflecting the overshoot so no distance is lost).
 * @param {number} s position @param {number} max @param {1 | -1} direction
 * @param {'once' | 'loop' | 'pingpong'} loop
 * @returns {{ s: number, direction: 1 | -1, playing: boolean }}
 */
export function atLoopEnd(s, max, direction, loop) {
  if (s >= 0 && s <= max) return { s, direction, playing: true };
  if (loop === 'once') return { s: s > max ? max : 0, direction, playing: false };
  if (loop === 'loop') {
    // A closed curve simply continues round; an open one starts over at the beginning.
    return { s: ((s % max) + max) % max, direction, playing: true };
  }
  let x = s;
  let d = direction;
  for (let i = 0; i < 64 && (x < 0 || x > max); i++) {
    x = x > max ? 2 * max - x : -x;
    d = /** @type {1 | -1} */ (-d);
  }
  return { s: Math.min(max, Math.max(0, x)), direction: d, playing: true };
}
