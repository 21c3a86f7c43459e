import { carTime } from '../car/advance.js';
import { carPose } from '../car/carPose.js';
import { CAR_SETTINGS } from '../car/carState.js';
import { timingProfile } from '../state/timingSettings.js';

/**
 * The car as `window.cardinal.getState().car` reports it: its settings, where it is on the
 * path (px, radians), where it is in time (s) and the speed measured on screen (px/s).
 * @param {import('../car/carState.js').Car} car
 * @param {import('../state/derive.js').Derived} derived
 * @param {number} actualSpeed px/s
 */
export function carReport(car, derived, actualSpeed) {
  const { path, doc } = derived;
  const pose = carPose(car, path);
  const timing = derived.timing();
  const { playing, fraction, direction } = car;
  const settings = Object.fromEntries(CAR_SETTINGS.map((r) => [r.key, /** @type {Record<string, unknown>} */ (car)[r.key]]));
  const tau = carTime(car, path, timing);
  return {
    distance: pose.distance,
    length: pose.length,
    x: pose.x,
    y: pose.y,
    angle: pose.angle,
    playing,
    ...settings,
    // The constant speed (also what the lab's N comes from), kept here for scripts written before the timing.
    speed: doc.timing.speed,
    fraction,
    direction,
    // Seconds into the current pass: on ping-pong's way back the timing runs backwards from its end.
    time: direction > 0 ? tau : timing.duration - tau,
    duration: timing.duration,
    timing: timingProfile(doc.timing, doc.points),
    settings: { ...doc.timing },
    limit: timing.limitAt ? timing.limitAt(pose.distance) : null,
    actualSpeed,
  };
}
