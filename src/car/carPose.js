/**
 * Where the car is and where it faces, read from the path: the position at its fraction of
 * the length, and the heading atan2 of the analytic tangent (+π when driving back), unwrapped
 * against the last heading so that crossing ±π never spins it the long way round. Where the
 * tangent vanishes the path already falls back to the nearest real direction.
 * @param {import('./carState.js').Car} car
 * @param {import('../spline/createPath.js').Path} path
 * @returns {{ x: number, y: number, angle: number, distance: number, length: number }}
 *   px, radians (unwrapped), px, px
 */
export function carPose(car, path) {
  const distance = car.fraction * path.length;
  const p = path.pointAt(distance);
  const raw = p.angle + (car.direction < 0 ? Math.PI : 0);
  return { x: p.x, y: p.y, angle: unwrap(car.heading, raw), distance, length: path.length };
}

/**
 * The angle equal to `raw` modulo 2π that is nearest to `previous`.
 * @param {number} previous radians @param {number} raw radians
 */
export function unwrap(previous, raw) {
  const d = raw - previous;
  return previous + (d - 2 * Math.PI * Math.round(d / (2 * Math.PI)));
}
