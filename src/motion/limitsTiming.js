import { STRIDE } from '../spline/stride.js';
import { curvatureNear, directionFloor } from '../spline/curvature.js';
import { headingAt } from '../spline/heading.js';
import { forwardVelocity, positive } from './constantTiming.js';
import { createCursor } from './cursor.js';

/** Samples over the whole path: dense for a short path, ≥ 2 a quarter segment for a long one. */
const SAMPLES_TOTAL = 65536;
/** The tightest radius counted (px), so that a cusp (κ → ∞) still has a finite, tiny speed bound. */
const MIN_RADIUS = 1e-9;
/** A turn of more than this at a knot (radians) is a corner, where the car must stop. */
const CORNER = 1e-6;
/** Which limit holds the speed at a sample. */
export const LIMITS = Object.freeze(['speed', 'lateral', 'accel', 'decel']);

/**
 * The fastest motion within physical limits — the standard time-optimal velocity profile: the
 * speed bound at every sample (maxSpeed, and √(maxLateral / |κ|) with κ the largest curvature
 * around it), then a forward pass that accelerates at most maxAccel and a backward pass that
 * brakes at most maxDecel. Between samples the acceleration is constant, so v² is linear in
 * distance and time, distance and speed have closed forms. An open path starts and ends at
 * rest; a closed one is periodic (both passes start at the slowest sample and go round once).
 * @param {import('../spline/createPath.js').Path} path
 * @param {{ maxSpeed: number, maxLateral: number, maxAccel: number, maxDecel: number }} profile
 *   px/s, px/s², px/s², px/s², all > 0
 * @returns {import('./createTiming.js').Timing & { limitAt: (distance: number) => string }}
 */
export function limitsTiming(path, profile) {
  const { maxSpeed, maxLateral, maxAccel, maxDecel } = profile;
  for (const key of /** @type {const} */ (['maxSpeed', 'maxLateral', 'maxAccel', 'maxDecel'])) positive(profile[key], key);
  // 1/√|κ| above this is a turn so gentle that maxSpeed holds there: no need to look closer.
  const { s, kappa } = sample(path, maxSpeed / Math.sqrt(maxLateral));
  const m = s.length - 1;
  if (!(path.length > 0) || m < 1)
    return { duration: 0, distanceAt: () => 0, timeAt: () => 0, speedAt: () => 0, velocityAt: () => 0, limitAt: () => 'speed' };
  const v = new Float64Array(m + 1);
  const bind = new Uint8Array(m + 1);
  for (let i = 0; i <= m; i++) {
    const lateral = Math.sqrt(maxLateral / Math.max(kappa[i], 0));
    v[i] = Math.min(maxSpeed, lateral);
    bind[i] = lateral < maxSpeed ? 1 : 0;
  }
  const closed = path.spline.closed;
  stopAtCorners(path, v, bind, m / path.spline.segments);
  if (!closed) {
    // At rest at both ends: what holds the speed there is starting and stopping.
    v[0] = v[m] = 0;
    bind[0] = 2;
    bind[m] = 3;
  }
  passes(s, v, bind, maxAccel, maxDecel, closed);
  return profileFrom(s, v, bind, path.length);
}

/**
 * Samples of the path on a grid of u (SAMPLES_TOTAL over the path, at least 2 a quarter
 * segment): distance s[i] and |κ| there. Distances are the path's own (distanceAt), so the
 * curvature of a sample is the curvature where pointAt puts its distance. Where |κ| has a
 * local maximum on the grid, the true peak is found (golden section) and a sample moved onto
 * it, so the tightest turn is a sample even where it is a cusp narrower than a step; then the
 * chords between samples are kept under the bound (chordsUnder).
 * @param {import('../spline/createPath.js').Path} path
 * @param {number} gentle 1/√|κ| above this: a turn so gentle that the speed limit holds there
 */
function sample(path, gentle) {
  const { coeffs, segments } = path.spline;
  const q = Math.max(2, Math.ceil(SAMPLES_TOTAL / Math.max(1, segments * 4)));
  const perSegment = 4 * q;
  const s = new Float64Array(segments * perSegment + 1);
  const kappa = new Float64Array(segments * perSegment + 1);
  const speed = new Float64Array(perSegment + 1);
  const scratch = new Float64Array(perSegment + 1);
  const us = new Float64Array(perSegment + 1);
  const floor = directionFloor(path);
  const h = 1 / perSegment;
  const tight = 1 / (gentle * gentle);
  for (let k = 0; k < segments; k++) {
    const o = STRIDE * k;
    const base = k * perSegment;
    gridBends(coeffs, o, h, floor, speed, kappa, base);
    for (let j = 0; j <= perSegment; j++) us[j] = j * h;
    // The path's own distances, so that a sample's curvature is where pointAt puts that distance.
    // (Kept from going back: a refined quarter's adaptive partial lengths wobble by ~1e-8 of it.)
    for (let j = 1; j < perSegment; j++) s[base + j] = Math.max(s[base + j - 1], path.distanceAt(k, j * h));
    s[base + perSegment] = Math.max(s[base + perSegment - 1], k + 1 < segments ? path.distanceAt(k + 1, 0) : path.length);
    for (let j = 0; j <= perSegment; j++) {
      if (us[j] !== j * h) continue; // already moved onto a peak found from its neighbour
      const a = kappa[base + j];
      const left = j > 0 ? kappa[base + j - 1] : 0;
      const right = j < perSegment ? kappa[base + j + 1] : 0;
      // A local maximum on the grid: the true peak is within a step either side. Searched even
      // where the grid's own value is gentle: a hairpin narrower than a step hides between samples.
      if (left > a || right > a) continue;
      const peak = peakBend(coeffs, o, Math.max(0, (j - 1) * h), Math.min(1, (j + 1) * h), floor);
      // At the sample itself (a knot, where |κ| jumps and one side is the tighter): it holds there.
      if (Math.abs(peak.u - j * h) < 1e-3 * h) {
        kappa[base + j] = Math.max(a, peak.k);
        continue;
      }
      // Between samples: a sample moves to the peak (this one, or beside a knot, which stays
      // where it is, the one next to it), and the others keep their own |κ|. (Giving a neighbour
      // the peak's |κ| instead held the speed flat over a whole step at every turn: first order
      // in the step, 5e-3 of the duration on a 200-point wiggle.)
      const m = j === 0 ? 1 : j === perSegment ? perSegment - 1 : j;
      if (peak.u > us[m - 1] && peak.u < us[m + 1]) {
        kappa[base + m] = Math.max(kappa[base + m], peak.k);
        s[base + m] = Math.min(s[base + m + 1], Math.max(s[base + m - 1], path.distanceAt(k, peak.u)));
        us[m] = peak.u;
        continue;
      }
      // (Never reached in practice: the peak is within a step of the sample.) Both sides hold it.
      const side = peak.u < j * h ? Math.max(0, j - 1) : Math.min(perSegment, j + 1);
      kappa[base + side] = Math.max(kappa[base + side], peak.k);
      kappa[base + j] = Math.max(a, peak.k);
    }
    chordsUnder(coeffs, o, kappa, base, perSegment, tight, floor, scratch, us);
  }
  return { s, kappa };
}

/**
 * |P′| and |κ| on a segment's grid, u = j·h, with the derivatives written out (this is the
 * hot loop of the limits profile). The first sample is shared with the previous segment's last:
 * the larger |κ| of the two holds there.
 * @param {Float64Array} coeffs @param {number} o @param {number} h @param {number} floor
 * @param {Float64Array} speed out, |P′| at the grid points @param {Float64Array} kappa out
 * @param {number} base the segment's first sample in kappa
 */
function gridBends(coeffs, o, h, floor, speed, kappa, base) {
  const ax = coeffs[o],
    bx = coeffs[o + 1],
    cx = coeffs[o + 2];
  const ay = coeffs[o + 4],
    by = coeffs[o + 5],
    cy = coeffs[o + 6];
  for (let j = 0; j < speed.length; j++) {
    const u = j * h;
    const dx = (3 * ax * u + 2 * bx) * u + cx;
    const dy = (3 * ay * u + 2 * by) * u + cy;
    const v = Math.sqrt(dx * dx + dy * dy);
    speed[j] = v;
    const k =
      v > floor
        ? Math.min(1 / MIN_RADIUS, Math.abs(dx * (6 * ay * u + 2 * by) - dy * (6 * ax * u + 2 * bx)) / (v * v * v))
        : bend(coeffs, o, u, floor);
    kappa[base + j] = j === 0 ? Math.max(kappa[base], k) : k;
  }
}

/** A chord of v² between samples above the bound by less than this, relative, is no matter. */
const SMOOTH = 1e-4;

/**
 * Between samples v² is linear in distance and the bound f = maxLateral/|κ| is not: where f is
 * convex (around every tight turn) the chord rises above it, most in the middle of the step.
 * Where the samples' f bends (a second difference past SMOOTH), f is measured in the middle, and
 * if the chord is above it the least lowering brings it under: the higher end down to
 * 2·f_mid − f_low, or both ends to f_mid where the middle is below both. Second order in the
 * step: taking the neighbours' largest |κ| instead (as this did) held each turn's slowest speed a
 * step too long, first order, 5e-3 of the duration on a 200-point wiggle.
 * @param {Float64Array} coeffs @param {number} o @param {Float64Array} kappa
 * @param {number} base @param {number} count samples in the segment @param {number} tight |κ| that matters
 * @param {number} floor @param {Float64Array} own scratch, count + 1 long: the samples' own |κ|
 * @param {Float64Array} us the samples' u (a sample moved onto a peak is off the grid)
 */
function chordsUnder(coeffs, o, kappa, base, count, tight, floor, own, us) {
  for (let j = 0; j <= count; j++) own[j] = kappa[base + j];
  const g = (/** @type {number} */ i) => 1 / Math.max(own[i], 1e-300);
  const bent = (/** @type {number} */ i) => (i > 0 && i < count ? Math.abs(g(i - 1) - 2 * g(i) + g(i + 1)) / 8 : Infinity);
  for (let j = 0; j < count; j++) {
    if (own[j] < tight && own[j + 1] < tight) continue;
    // Where v² ∝ 1/|κ| is nearly straight across the samples, the chord cannot rise above it.
    if (Math.max(bent(j), bent(j + 1)) <= SMOOTH * Math.min(g(j), g(j + 1))) continue;
    const fm = 1 / Math.max(bend(coeffs, o, (us[j] + us[j + 1]) / 2, floor), 1e-300);
    const [fj, fk] = [g(j), g(j + 1)];
    // v² ∝ f = 1/|κ|: the chord between the samples, at the middle, against the bound there.
    if ((fj + fk) / 2 <= fm * (1 + SMOOTH)) continue;
    // The least change that brings the chord under it: the higher end down to 2·f_mid − f_low;
    // where the middle is below both ends, both down to it.
    const low = Math.min(fj, fk);
    const high = 2 * fm - low;
    if (high >= low) {
      const at = fj > fk ? base + j : base + j + 1;
      kappa[at] = Math.max(kappa[at], 1 / high);
    } else {
      kappa[base + j] = Math.max(kappa[base + j], 1 / fm);
      kappa[base + j + 1] = Math.max(kappa[base + j + 1], 1 / fm);
    }
  }
}

/**
 * |κ| at u, bounded by the tightest radius counted. The derivatives are written out (this runs
 * some thirty times a grid maximum); where |P′| vanishes, curvatureNear finds the limit.
 * @param {Float64Array} coeffs @param {number} o @param {number} u @param {number} floor
 */
function bend(coeffs, o, u, floor) {
  const ax = coeffs[o],
    bx = coeffs[o + 1],
    ay = coeffs[o + 4],
    by = coeffs[o + 5];
  const dx = (3 * ax * u + 2 * bx) * u + coeffs[o + 2];
  const dy = (3 * ay * u + 2 * by) * u + coeffs[o + 6];
  const v2 = dx * dx + dy * dy;
  if (!(v2 > floor * floor)) return Math.min(1 / MIN_RADIUS, Math.abs(curvatureNear(coeffs, o, u, floor)));
  const cross = dx * (6 * ay * u + 2 * by) - dy * (6 * ax * u + 2 * bx);
  return Math.min(1 / MIN_RADIUS, Math.abs(cross) / (v2 * Math.sqrt(v2)));
}

/**
 * The largest |κ| on [a, b], by golden-section search (|κ| is unimodal near a grid maximum).
 * @param {Float64Array} coeffs @param {number} o @param {number} a @param {number} b u
 * @param {number} floor @returns {{ u: number, k: number }}
 */
function peakBend(coeffs, o, a, b, floor) {
  const phi = (Math.sqrt(5) - 1) / 2;
  let lo = a;
  let hi = b;
  let x1 = hi - phi * (hi - lo);
  let x2 = lo + phi * (hi - lo);
  let f1 = bend(coeffs, o, x1, floor);
  let f2 = bend(coeffs, o, x2, floor);
  // 24 steps close the bracket to 0.618²⁴ ≈ 1e-5 of two grid steps.
  for (let i = 0; i < 24; i++) {
    if (f1 > f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = bend(coeffs, o, x1, floor);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = bend(coeffs, o, x2, floor);
    }
  }
  return f1 > f2 ? { u: x1, k: f1 } : { u: x2, k: f2 };
}

/**
 * A knot where the path changes direction at once (a zero tangent there: τ = 1, or coincident
 * points) has no curvature on either side, yet turning there at any speed takes an infinite
 * lateral acceleration: the car stops at it. The directions are the path's own one-sided
 * headings (headingAt), which borrow from the nearest segment with extent.
 * @param {import('../spline/createPath.js').Path} path @param {Float64Array} v px/s, lowered in place
 * @param {Uint8Array} bind @param {number} perSegment samples a segment
 */
function stopAtCorners(path, v, bind, perSegment) {
  const { coeffs, segments, closed } = path.spline;
  for (let k = closed ? 0 : 1; k < segments; k++) {
    const before = headingAt(coeffs, segments, closed, (k - 1 + segments) % segments, 1);
    const after = headingAt(coeffs, segments, closed, k, 0);
    const turn = Math.abs(Math.atan2(Math.sin(after - before), Math.cos(after - before)));
    if (!(turn > CORNER)) continue;
    const i = k * perSegment;
    v[i] = 0;
    bind[i] = 1;
    // On a closed path the first knot is also the lap's last sample.
    if (k === 0) {
      v[v.length - 1] = 0;
      bind[v.length - 1] = 1;
    }
  }
}

/**
 * The forward (accelerating) and backward (braking) passes, in place: v[i+1] ≤ √(v[i]² + 2aΔ),
 * v[i] ≤ √(v[i+1]² + 2dΔ). On a closed path both start at the slowest sample and go round.
 * @param {Float64Array} s @param {Float64Array} v @param {Uint8Array} bind
 * @param {number} accel @param {number} decel @param {boolean} closed
 */
function passes(s, v, bind, accel, decel, closed) {
  const m = s.length - 1;
  if (closed) v[m] = v[0] = Math.min(v[0], v[m]);
  let start = 0;
  if (closed) for (let i = 1; i < m; i++) if (v[i] < v[start]) start = i;
  const step = (/** @type {number} */ i) => s[i + 1] - s[i];
  for (let n = 0; n < m; n++) {
    const i = (start + n) % m;
    const reach = Math.sqrt(v[i] * v[i] + 2 * accel * step(i));
    if (reach < v[i + 1]) {
      v[i + 1] = reach;
      bind[i + 1] = 2;
    }
    if (closed && i + 1 === m) v[0] = v[m];
  }
  for (let n = 0; n < m; n++) {
    const i = (start - 1 - n + 2 * m) % m;
    const reach = Math.sqrt(v[i + 1] * v[i + 1] + 2 * decel * step(i));
    if (reach < v[i]) {
      v[i] = reach;
      bind[i] = 3;
    }
    if (closed && i === 0) v[m] = v[0];
  }
}

/**
 * Time, distance and speed over the samples, with constant acceleration between them.
 * @param {Float64Array} s @param {Float64Array} v @param {Uint8Array} bind @param {number} length
 * @returns {import('./createTiming.js').Timing & { limitAt: (distance: number) => string }}
 */
function profileFrom(s, v, bind, length) {
  const m = s.length - 1;
  const t = new Float64Array(m + 1);
  for (let i = 0; i < m; i++) {
    const delta = s[i + 1] - s[i];
    t[i + 1] = t[i] + (delta > 0 ? (2 * delta) / (v[i] + v[i + 1]) : 0);
  }
  const byTime = createCursor(t);
  const byDistance = createCursor(s);
  /** Constant acceleration on interval i, px/s². @param {number} i */
  const accelOf = (i) => {
    const delta = s[i + 1] - s[i];
    return delta > 0 ? (v[i + 1] * v[i + 1] - v[i] * v[i]) / (2 * delta) : 0;
  };
  const clampD = (/** @type {number} */ d) => Math.min(length, Math.max(0, d));
  /** @type {Omit<import('./createTiming.js').Timing, 'velocityAt'> & { limitAt: (distance: number) => string }} */
  const timing = {
    duration: t[m],
    distanceAt(time) {
      const tt = Math.min(t[m], Math.max(0, time));
      const i = byTime(tt);
      const tau = tt - t[i];
      return clampD(Math.min(s[i + 1], s[i] + v[i] * tau + (accelOf(i) * tau * tau) / 2));
    },
    timeAt(distance) {
      const d = clampD(distance);
      const i = byDistance(d);
      const x = d - s[i];
      const a = accelOf(i);
      const root = Math.sqrt(Math.max(0, v[i] * v[i] + 2 * a * x));
      return t[i] + (x > 0 ? (2 * x) / (v[i] + root) : 0);
    },
    speedAt(distance) {
      const d = clampD(distance);
      const i = byDistance(d);
      return Math.sqrt(Math.max(0, v[i] * v[i] + 2 * accelOf(i) * (d - s[i])));
    },
    limitAt(distance) {
      const d = clampD(distance);
      const i = byDistance(d);
      return LIMITS[bind[d - s[i] < s[i + 1] - d ? i : i + 1]];
    },
  };
  return { ...timing, velocityAt: forwardVelocity(timing) };
}
