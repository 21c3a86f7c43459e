import { pointOnSegment } from '../spline/index.js';

/** Hit radius in CSS px on screen: the visible handle (plus a little) for a mouse or pen, a fingertip for touch. The pointer tool divides it by the zoom. */
export const HIT_RADIUS = Object.freeze({ mouse: 9, pen: 9, touch: 22 });

/**
 * The control point under (x, y): the nearest within `radius`, except that the selected point
 * wins whenever it is within reach (so a selected point can always be grabbed again).
 * @param {ReadonlyArray<{x: number, y: number}>} points
 * @param {number} x @param {number} y @param {number} radius world units (any one unit for all three)
 * @param {number} selected index, −1 for none
 * @returns {number} index, −1 when none is in reach
 */
export function hitPoint(points, x, y, radius, selected = -1) {
  const r2 = radius * radius;
  if (selected >= 0 && selected < points.length) {
    const s = points[selected];
    if ((s.x - x) ** 2 + (s.y - y) ** 2 <= r2) return selected;
  }
  let best = -1;
  let bestD = r2;
  for (let i = 0; i < points.length; i++) {
    const d = (points[i].x - x) ** 2 + (points[i].y - y) ** 2;
    if (d <= bestD) {
      best = i;
      bestD = d;
    }
  }
  return best;
}

/**
 * The nearest place on the curve to (x, y): first the nearest chord of the sample polyline,
 * then a golden-section search on the exact segment around it.
 * @param {import('../state/derive.js').Derived} derived
 * @param {number} x @param {number} y world units
 * @returns {{ segment: number, u: number, x: number, y: number, distance: number } | null}
 *   null when the curve has no segment
 */
export function nearestOnCurve(derived, x, y) {
  const { samples, spline } = derived;
  const { grain } = spline.options;
  const count = samples.length / 2;
  if (spline.segments === 0 || count < 2) return null;
  let best = 0;
  let bestD = Infinity;
  for (let i = 0; i + 1 < count; i++) {
    const d = distanceToChord(samples, i, x, y);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  const segment = Math.min(Math.floor(best / grain), spline.segments - 1);
  const j = best - segment * grain;
  let lo = Math.max(0, (j - 1) / grain);
  let hi = Math.min(1, (j + 2) / grain);
  const dist = (/** @type {number} */ u) => {
    const p = pointOnSegment(spline.coeffs, segment, u);
    return (p.x - x) ** 2 + (p.y - y) ** 2;
  };
  const phi = (Math.sqrt(5) - 1) / 2;
  let a = hi - phi * (hi - lo);
  let b = lo + phi * (hi - lo);
  let fa = dist(a);
  let fb = dist(b);
  for (let iter = 0; iter < 40; iter++) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - phi * (hi - lo);
      fa = dist(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + phi * (hi - lo);
      fb = dist(b);
    }
  }
  const u = (lo + hi) / 2;
  const p = pointOnSegment(spline.coeffs, segment, u);
  return { segment, u, x: p.x, y: p.y, distance: Math.hypot(p.x - x, p.y - y) };
}

/** @param {Float64Array} s @param {number} i @param {number} x @param {number} y */
function distanceToChord(s, i, x, y) {
  const ax = s[2 * i],
    ay = s[2 * i + 1],
    bx = s[2 * i + 2],
    by = s[2 * i + 3];
  const dx = bx - ax,
    dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
  return Math.hypot(ax + t * dx - x, ay + t * dy - y);
}
