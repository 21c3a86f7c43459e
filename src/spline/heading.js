import { STRIDE } from './coefficients.js';
import { ddxAt, ddyAt, dxAt, dyAt } from './evaluate.js';

const DEGENERATE = 1e-9;

/**
 * The direction of travel at (segment k, u) as atan2 of the analytic tangent, in radians
 * (−π, π], y-down screen angles when the points are screen pixels.
 *
 * Where dP/du vanishes (coincident points; every end tangent at τ = 1; a cusp) the direction is
 * taken from the first non-vanishing higher derivative, with the sign the curve actually travels
 * in, and failing that from the nearest segment that has any extent. All points on one spot: 0.
 *
 * @param {Float64Array} coeffs per-segment coefficients
 * @param {number} segments number of segments
 * @param {boolean} closed whether segment indices wrap
 * @param {number} k segment index @param {number} u ∈ [0, 1]
 * @returns {number} angle in radians, never NaN
 */
export function headingAt(coeffs, segments, closed, k, u) {
  const own = localHeading(coeffs, k, u);
  if (own !== null) return own;
  for (let step = 1; step < segments; step++) {
    for (const dir of [1, -1]) {
      let j = k + dir * step;
      if (closed) j = ((j % segments) + segments) % segments;
      else if (j < 0 || j >= segments) continue;
      const h = localHeading(coeffs, j, dir > 0 ? 0 : 1);
      if (h !== null) return h;
    }
  }
  return 0;
}

/**
 * @param {Float64Array} c @param {number} k @param {number} u
 * @returns {number | null} null when the segment is a single point
 */
function localHeading(c, k, u) {
  const o = STRIDE * k;
  const ax = c[o],
    bx = c[o + 1],
    cx = c[o + 2];
  const ay = c[o + 4],
    by = c[o + 5],
    cy = c[o + 6];
  const scale = Math.abs(ax) + Math.abs(bx) + Math.abs(cx) + Math.abs(ay) + Math.abs(by) + Math.abs(cy);
  if (!(scale > 0)) return null;
  const eps = DEGENERATE * scale;
  const tx = dxAt(c, o, u);
  const ty = dyAt(c, o, u);
  if (Math.abs(tx) + Math.abs(ty) > eps) return Math.atan2(ty, tx);
  // P′(u + δ) ≈ P″(u)·δ: just after a zero of P′ the curve moves along +P″, just before it
  // along −P″. Where P′ is this small the zero is at u or within rounding of it, and almost
  // always at an end (a knot with a zero tangent): near u = 0 the car has just left it, near
  // u = 1 it is arriving. Deciding by u < 1 turned the car round for the last rounding
  // step before such a knot (u = 1 − 3e-16 read as "just after").
  const sign = u < 0.5 ? 1 : -1;
  const sx = sign * ddxAt(c, o, u);
  const sy = sign * ddyAt(c, o, u);
  if (Math.abs(sx) + Math.abs(sy) > eps) return Math.atan2(sy, sx);
  // P′(u + δ) ≈ 3a·δ², the same sign on both sides.
  if (Math.abs(ax) + Math.abs(ay) > eps) return Math.atan2(ay, ax);
  return null;
}
