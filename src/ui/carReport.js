import { carPose } from '../car/carPose.js';
import { CAR_SETTINGS } from '../car/carState.js';

/**
 * The car as `window.cardinal.getState().car` reports it: its settings, where it is on the
 * path (px, radians) and the speed measured on screen (px/s).
 * @param {import('../car/carState.js').Car} car
 * @param {import('../spline/createPath.js').Path} path
 * @param {number} actualSpeed px/s
 */
export function carReport(car, path, actualSpeed) {
  const pose = carPose(car, path);
  const { playing, fraction, direction } = car;
  const settings = Object.fromEntries(CAR_SETTINGS.map((r) => [r.key, /** @type {Record<string, unknown>} */ (car)[r.key]]));
  return {
    distance: pose.distance,
    length: pose.length,
    x: pose.x,
    y: pose.y,
    angle: pose.angle,
    playing,
    ...settings,
    fraction,
    direction,
    actualSpeed,
  };
}
