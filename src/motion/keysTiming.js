import { forwardVelocity, positive } from './constantTiming.js';
import { createCursor } from './cursor.js';

/**
 * A speed at every control point, linear in arc length between them: v(s) = a + k·s on the
 * stretch from one knot to the next, k = (b − a) / Δ. Its time is ∫ ds / v = ln(b / a) / k,
 * exactly (a closed form, not steps), and the distance after a time τ inverts it:
 * s = a·(e^{kτ} − 1) / k. A closed path's last stretch runs back to the first knot's speed.
 * @param {import('../spline/createPath.js').Path} path
 * @param {{ speeds: ArrayLike<number> }} profile px/s, > 0, one per control point
 * @returns {import('./createTiming.js').Timing}
 */
export function keysTiming(path, { speeds }) {
  const { n, segments, closed } = path.spline;
  if (!speeds || typeof speeds.length !== 'number')
    throw new TypeError(`speeds must be a list of numbers, got ${String(speeds)}`);
  if (speeds.length !== n) throw new RangeError(`speeds must have one speed per control point (${n}), got ${speeds.length}`);
  for (let i = 0; i < speeds.length; i++) positive(speeds[i], `speeds[${i}]`);
  if (!(path.length > 0)) return stopped(n > 0 ? speeds[0] : 0);
  // Knots: the start of every segment, and the path's end (back at p₀ when closed).
  const m = segments;
  const d = new Float64Array(m + 1);
  const v = new Float64Array(m + 1);
  for (let i = 0; i < m; i++) {
    d[i] = path.distanceAt(i, 0);
    v[i] = speeds[i];
  }
  d[m] = path.length;
  v[m] = closed ? speeds[0] : speeds[m];
  const t = new Float64Array(m + 1);
  for (let i = 0; i < m; i++) t[i + 1] = t[i] + stretchTime(d[i + 1] - d[i], v[i], v[i + 1]);
  const byTime = createCursor(t);
  const byDistance = createCursor(d);
  const slope = (/** @type {number} */ i) => (d[i + 1] > d[i] ? (v[i + 1] - v[i]) / (d[i + 1] - d[i]) : 0);
  const clampD = (/** @type {number} */ x) => Math.min(path.length, Math.max(0, x));
  /** @type {Omit<import('./createTiming.js').Timing, 'velocityAt'>} */
  const timing = {
    duration: t[m],
    distanceAt(time) {
      const tt = Math.min(t[m], Math.max(0, time));
      const i = byTime(tt);
      return clampD(d[i] + distanceIn(tt - t[i], v[i], slope(i)));
    },
    timeAt(distance) {
      const s = clampD(distance);
      const i = byDistance(s);
      return t[i] + timeIn(s - d[i], v[i], v[i + 1], d[i + 1] - d[i]);
    },
    speedAt(distance) {
      const s = clampD(distance);
      const i = byDistance(s);
      return v[i] + slope(i) * (s - d[i]);
    },
  };
  return { ...timing, velocityAt: forwardVelocity(timing) };
}

/**
 * The time over a stretch of length Δ whose speed goes linearly from a to b:
 * Δ·ln(b/a)/(b − a) = Δ/((a + b)/2) · atanh(r)/r with r = (b − a)/(b + a), which stays exact
 * as b → a (the series 1 + r²/3 + r⁴/5 where r is tiny).
 * @param {number} delta px, ≥ 0 @param {number} a px/s, > 0 @param {number} b px/s, > 0
 * @returns {number} s
 */
export function stretchTime(delta, a, b) {
  if (!(delta > 0)) return 0;
  const r = (b - a) / (b + a);
  // atanh(r)/r = ln(b/a)/(2r): the logarithm of the ratio itself stays exact as r → ±1 (a speed
  // near 0), where atanh of a rounded r would not; the series where r is tiny.
  const ratio = Math.abs(r) < 1e-4 ? 1 + (r * r) / 3 + (r * r * r * r) / 5 : Math.log(b / a) / (2 * r);
  return (delta / ((a + b) / 2)) * ratio;
}

/** Distance after τ s from a speed a rising by k px/s per px: a·expm1(kτ)/k. @param {number} tau @param {number} a @param {number} k */
function distanceIn(tau, a, k) {
  const x = k * tau;
  return Math.abs(x) < 1e-9 ? a * tau * (1 + x / 2) : (a * Math.expm1(x)) / k;
}

/**
 * Time to cover s px of a stretch Δ long whose speed goes linearly from a to b: ln(v/a)/k with
 * k = (b − a)/Δ and v the speed reached, taken from the nearer end (near b, v = b − k(Δ − s):
 * a + ks would cancel when b is near 0, and so would log1p(ks/a)).
 * @param {number} s px into the stretch @param {number} a @param {number} b px/s @param {number} delta px
 */
function timeIn(s, a, b, delta) {
  if (!(delta > 0)) return 0;
  const k = (b - a) / delta;
  const x = (k * s) / a;
  if (Math.abs(x) < 1e-9) return (s / a) * (1 - x / 2);
  const reached = 2 * s > delta ? b - k * (delta - s) : a + k * s;
  return Math.log(reached / a) / k;
}

/** A path of no length: no time, no distance, the car stays. @param {number} speed */
function stopped(speed) {
  return { duration: 0, distanceAt: () => 0, timeAt: () => 0, speedAt: () => speed, velocityAt: () => 0 };
}
