import { MAX_DT } from './carState.js';
import { fractionOfSample, labSamplesPerFrame, sampleIndexAt } from './labStepping.js';
import { carPose } from './carPose.js';

/**
 * One step of the car: pure, the new state from the old one, the time since the last frame
 * and the path. By arc length the car covers speed·dt of the curve whatever the grain, the
 * sample spacing or the frame rate; in lab mode it jumps N samples per frame, as the lab did.
 * @param {import('./carState.js').Car} car
 * @param {number} dt seconds since the last frame; clamped to [0, MAX_DT]
 * @param {import('../spline/createPath.js').Path} path
 * @param {{ grain: number }} options the grain the samples were made with (lab mode)
 * @returns {import('./carState.js').Car} a new car (or `car` itself when nothing moves)
 */
export function advance(car, dt, path, options) {
  if (!car.playing) return car;
  const length = path.length;
  if (!(length > 0)) return car;
  const step = Math.min(Math.max(Number.isFinite(dt) ? dt : 0, 0), MAX_DT);
  let fraction;
  let direction = car.direction;
  let playing;
  if (car.mode === 'lab') {
    const { grain } = options;
    const last = path.spline.segments * grain;
    const index = sampleIndexAt(path, grain, car.fraction) + direction * labSamplesPerFrame(car.speed);
    const end = atLoopEnd(index, last, direction, car.loop);
    fraction = fractionOfSample(path, grain, end.s);
    ({ direction, playing } = end);
  } else {
    const end = atLoopEnd(car.fraction * length + direction * car.speed * step, length, direction, car.loop);
    fraction = end.s / length;
    ({ direction, playing } = end);
  }
  const next = { ...car, fraction, direction, playing };
  return Object.freeze({ ...next, heading: carPose(next, path).angle });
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
