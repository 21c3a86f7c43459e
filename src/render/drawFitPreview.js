import { splineToBezier } from '../spline/splineToBezier.js';
import { splineToSvgPath } from '../spline/splineToSvgPath.js';
import { THEME } from './theme.js';

/**
 * A fit as the import dialog shows it: the path that came in (grey, wide, every subpath) under
 * the curve through the fitted knots (the curve's colour) and the knots, all scaled to fit the
 * canvas with a margin. Draws with Path2D, so the input is the SVG path exactly as a browser
 * draws it.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ d: string, points: { x: number, y: number }[], closed: boolean, curve: 'cardinal' | 'kochanek-bartels' | 'b-spline',
 *   tension: number, continuity: number, bias: number, ends: 'duplicate' | 'reflect', alpha: number } | null} fit null: an empty preview
 * @param {{ width: number, height: number }} size CSS px
 */
export function drawFitPreview(ctx, fit, { width, height }) {
  ctx.save();
  ctx.fillStyle = THEME.background;
  ctx.fillRect(0, 0, width, height);
  if (fit && fit.points.length > 0) {
    const options = {
      curve: fit.curve,
      tension: fit.tension,
      continuity: fit.continuity,
      bias: fit.bias,
      ends: fit.ends,
      alpha: fit.alpha,
      closed: fit.closed,
    };
    const box = boundsOf(fit.points, splineToBezier(fit.points, options));
    const margin = 12;
    const scale = Math.min((width - 2 * margin) / Math.max(1, box.w), (height - 2 * margin) / Math.max(1, box.h));
    // The input and the curve in world units; line widths divided back to screen px.
    ctx.translate(width / 2 - scale * (box.x + box.w / 2), height / 2 - scale * (box.y + box.h / 2));
    ctx.scale(scale, scale);
    ctx.lineJoin = 'round';
    ctx.strokeStyle = THEME.polygon;
    ctx.lineWidth = 6 / scale;
    ctx.stroke(new Path2D(fit.d));
    ctx.strokeStyle = THEME.curve;
    ctx.lineWidth = 1.5 / scale;
    ctx.stroke(new Path2D(splineToSvgPath(fit.points, options)));
    ctx.fillStyle = THEME.point;
    for (const p of fit.points) {
      ctx.beginPath();
      ctx.arc(p.x, p.y, 3 / scale, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  ctx.restore();
}

/**
 * The box round the knots and the Bézier control points (which hold the curve).
 * @param {{ x: number, y: number }[]} points @param {ArrayLike<number>} bezier [x0, y0, …]
 */
function boundsOf(points, bezier) {
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  const add = (/** @type {number} */ x, /** @type {number} */ y) => {
    [x0, y0, x1, y1] = [Math.min(x0, x), Math.min(y0, y), Math.max(x1, x), Math.max(y1, y)];
  };
  for (const p of points) add(p.x, p.y);
  for (let i = 0; i + 1 < bezier.length; i += 2) add(bezier[i], bezier[i + 1]);
  return { x: x0, y: y0, w: x1 - x0, h: y1 - y0 };
}
