import { dxAt, dyAt, tangentVanishes, vanishingSpeed, xAt, yAt } from './evaluate.js';
import { STRIDE } from './stride.js';

/** A turn below this many degrees at a joint is rounding, not a corner. */
const STRAIGHT = 0.5;

/**
 * @typedef {object} JointBreak a joint where the curve is not G¹: its direction jumps
 * @property {number} joint the point the joint belongs to: the start of segment `joint`
 *   (for a B-spline the joint near that point)
 * @property {number} x @property {number} y where it is, world units
 * @property {number} angle how far the direction turns there, degrees in (0, 180]
 * @property {'vanishes' | 'oneSided' | 'corner'} kind 'vanishes': both tangents are zero there
 *   (τ = 1; the curve is still C¹); 'oneSided': one of them is (Kochanek–Bartels with |b| = |c| = 1);
 *   'corner': both exist and point different ways (Kochanek–Bartels' c ≠ 0)
 */

/**
 * The joints where a spline is not G¹: where the direction arriving and the direction leaving
 * differ (where P′ vanishes, the direction just beside it). There the car's heading jumps. The
 * ends of an open curve are no joints.
 * @param {import('./buildSpline.js').Spline} spline
 * @returns {JointBreak[]}
 */
export function jointBreaks(spline) {
  const { coeffs, segments, closed } = spline;
  /** @type {JointBreak[]} */
  const out = [];
  const first = closed ? 0 : 1;
  for (let k = first; k < segments; k++) {
    const before = (k - 1 + segments) % segments;
    const a = direction(coeffs, before, 1);
    const b = direction(coeffs, k, 0);
    if (a === null || b === null) continue;
    const turn = (Math.abs(Math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1])) * 180) / Math.PI;
    if (!(turn > STRAIGHT)) continue;
    const zeros = Number(tangentVanishes(coeffs, before, 1)) + Number(tangentVanishes(coeffs, k, 0));
    const kind = zeros === 2 ? 'vanishes' : zeros === 1 ? 'oneSided' : 'corner';
    const o = STRIDE * k;
    out.push({ joint: k, x: xAt(coeffs, o, 0), y: yAt(coeffs, o, 0), angle: turn, kind });
  }
  return out;
}

/**
 * The unit direction of travel at an end of segment k (end 1: arriving, end 0: leaving): the
 * tangent itself, or where it vanishes its direction just inside the segment (halving steps in
 * from 1e-3 of u), which is where the car is headed; null on a segment with no length at all.
 * @param {Float64Array} coeffs @param {number} k @param {0 | 1} end
 * @returns {[number, number] | null}
 */
function direction(coeffs, k, end) {
  const o = STRIDE * k;
  const floor = vanishingSpeed(coeffs, o);
  for (let h = 0; h <= 1e-3; h = h === 0 ? 1e-12 : h * 2) {
    const u = end === 1 ? 1 - h : h;
    const dx = dxAt(coeffs, o, u);
    const dy = dyAt(coeffs, o, u);
    const d = Math.hypot(dx, dy);
    if (d > floor) return [dx / d, dy / d];
  }
  return null;
}
