import { curveFamily } from '../spline/curveFamilies.js';
import { pointOnSegment } from '../spline/evaluate.js';
import { MAX_NUMBERED } from './drawPointNumbers.js';
import { THEME } from './theme.js';

/**
 * Under the 'keys' timing, each knot's speed beside it ("240 px/s", below and to the left: the
 * number sits above, an own τ below and to the right), bold where the point has its own.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number, speed?: number}>} points world units
 * @param {number} speed px/s of the points without their own
 * @param {import('./lens.js').Lens} lens
 * @param {(speed: number) => string} label a speed with its unit, in the page's language
 */
export function drawKnotSpeeds(ctx, points, speed, lens, label) {
  if (points.length > MAX_NUMBERED) return;
  const r = THEME.pointRadius + 4;
  const { zoom: z, ox, oy } = lens;
  ctx.save();
  ctx.textBaseline = 'top';
  ctx.textAlign = 'right';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  for (const p of points) {
    const own = p.speed !== undefined;
    const text = label(Math.round(p.speed ?? speed));
    const x = p.x * z + ox - r + 2;
    const y = p.y * z + oy + r - 2;
    ctx.font = own ? `bold ${THEME.font}` : THEME.font;
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(text, x, y);
    ctx.fillStyle = own ? THEME.ownValue.colour : THEME.label;
    ctx.fillText(text, x, y);
  }
  ctx.restore();
}

/**
 * Where each knot's speed applies on the curve: the point itself for a family through its
 * points; for the B-spline, the joint that begins its segment (the end of the last one for the
 * last point of an open curve), which is where the timing gives that speed.
 * @param {ReadonlyArray<{x: number, y: number, speed?: number}>} points world units
 * @param {import('../spline/buildSpline.js').Spline} spline
 * @returns {ReadonlyArray<{x: number, y: number, speed?: number}>}
 */
export function knotPlaces(points, spline) {
  if (curveFamily(spline.options.curve).interpolates || spline.segments === 0) return points;
  return points.map((p, k) => {
    const { x, y } = pointOnSegment(spline.coeffs, Math.min(k, spline.segments - 1), k < spline.segments ? 0 : 1);
    return { x, y, speed: p.speed };
  });
}
