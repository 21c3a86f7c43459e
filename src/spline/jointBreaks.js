import { tangentVanishes, xAt, yAt } from './evaluate.js';
import { headingAt } from './heading.js';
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
 * The joints where a spline is not G¹: where the heading arriving and the heading leaving
 * differ (headingAt, the car's own: defined where P′ vanishes too). There the car's heading jumps. The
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
    // The heading arriving and the heading leaving (headingAt: where P′ vanishes, the way the
    // curve really travels), and the turn between them.
    const arriving = headingAt(coeffs, segments, closed, before, 1);
    const leaving = headingAt(coeffs, segments, closed, k, 0);
    const turn = (Math.abs(Math.atan2(Math.sin(leaving - arriving), Math.cos(leaving - arriving))) * 180) / Math.PI;
    if (!(turn > STRAIGHT)) continue;
    const zeros = Number(tangentVanishes(coeffs, before, 1)) + Number(tangentVanishes(coeffs, k, 0));
    const kind = zeros === 2 ? 'vanishes' : zeros === 1 ? 'oneSided' : 'corner';
    const o = STRIDE * k;
    out.push({ joint: k, x: xAt(coeffs, o, 0), y: yAt(coeffs, o, 0), angle: turn, kind });
  }
  return out;
}
