/**
 * A timing sampled for plotting: distance at evenly spaced times (s(t)) and speed at evenly
 * spaced distances (v(s)). Plain numbers in, typed arrays out.
 * @param {import('./createTiming.js').Timing} timing
 * @param {number} length px, ≥ 0, the path's length
 * @param {number} [n] intervals, integer ≥ 1
 * @returns {{ times: Float64Array, distances: Float64Array, at: Float64Array, speeds: Float64Array,
 *   topSpeed: number, lowDistance: number, highDistance: number }}
 *   times (s) with distances (px) there; at (px) with speeds (px/s) there; the fastest speed and
 *   the range of distances (an overshooting easing goes below 0 or past the length)
 */
export function sampleTiming(timing, length, n = 240) {
  const times = new Float64Array(n + 1);
  const distances = new Float64Array(n + 1);
  const at = new Float64Array(n + 1);
  const speeds = new Float64Array(n + 1);
  let lowDistance = 0;
  let highDistance = length;
  let topSpeed = 0;
  for (let i = 0; i <= n; i++) {
    times[i] = (timing.duration * i) / n;
    distances[i] = timing.distanceAt(times[i]);
    lowDistance = Math.min(lowDistance, distances[i]);
    highDistance = Math.max(highDistance, distances[i]);
    at[i] = (length * i) / n;
    speeds[i] = timing.speedAt(at[i]);
    if (Number.isFinite(speeds[i])) topSpeed = Math.max(topSpeed, Math.abs(speeds[i]));
  }
  return { times, distances, at, speeds, topSpeed, lowDistance, highDistance };
}
