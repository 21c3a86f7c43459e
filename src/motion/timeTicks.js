/** More ticks than this would be a solid band: Δt is widened to keep under it. */
export const MAX_TICKS = 2000;
/** The steps Δt may be widened through, s: each divides a second or is whole seconds. */
const STEPS = Object.freeze([0.05, 0.1, 0.2, 0.25, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300]);

/**
 * Where the car is at t = 0, Δt, 2Δt, … of a pass, and which of those are whole seconds: the
 * equal-time ticks, computed once per timing and Δt. Past MAX_TICKS, Δt is widened to the next
 * step that still divides a second (or is whole seconds), so the whole seconds stay ticks.
 * @param {import('../spline/createPath.js').Path} path
 * @param {import('./createTiming.js').Timing} timing
 * @param {number} step Δt, s, > 0
 * @returns {{ x: Float64Array, y: Float64Array, angle: Float64Array, second: Int32Array, dt: number }}
 *   world units, radians; second: the whole second a tick is at (> 0), else 0; dt the Δt used
 */
export function timeTicks(path, timing, step) {
  const { duration } = timing;
  const none = {
    x: new Float64Array(0),
    y: new Float64Array(0),
    angle: new Float64Array(0),
    second: new Int32Array(0),
    dt: step,
  };
  if (!(duration > 0) || !(path.length > 0) || !(step > 0)) return none;
  const dt =
    duration / step <= MAX_TICKS ? step : (STEPS.find((s) => s >= step && duration / s <= MAX_TICKS) ?? duration / MAX_TICKS);
  const count = Math.floor(duration / dt + 1e-9) + 1;
  const out = {
    x: new Float64Array(count),
    y: new Float64Array(count),
    angle: new Float64Array(count),
    second: new Int32Array(count),
    dt,
  };
  const p = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  for (let k = 0; k < count; k++) {
    const t = k * dt;
    path.pointAt(Math.min(path.length, Math.max(0, timing.distanceAt(t))), p);
    out.x[k] = p.x;
    out.y[k] = p.y;
    out.angle[k] = p.angle;
    const whole = Math.round(t);
    out.second[k] = whole > 0 && Math.abs(t - whole) < 1e-6 ? whole : 0;
  }
  return out;
}
