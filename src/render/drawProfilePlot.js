import { drawAxes, plotScale } from './plotAxes.js';
import { THEME } from './theme.js';

/**
 * A quantity along the curve, segment by segment: κ(s) against arc length, or |P′(u)| against
 * u. Each segment is its own line (a joint is sampled at the end of one segment and the start
 * of the next), so a jump there shows as a gap; the joints are dashed verticals, and the joints
 * that are not G¹ red ones. Reads only.
 * @param {CanvasRenderingContext2D} ctx @param {{ width: number, height: number }} frame CSS px
 * @param {{ xs: ArrayLike<number>, ys: ArrayLike<number>, perSegment: number,
 *   breaks?: readonly number[], least?: number }} data `perSegment` samples to a segment; `breaks`:
 *   x of the joints that are not G¹; `least`: the y axis spans at least this much (round 0)
 * @param {{ title: string, x: string, y: string }} text
 */
export function drawProfilePlot(ctx, frame, data, text) {
  const look = THEME.plot;
  const { xs, ys, perSegment } = data;
  const n = xs.length;
  let lo = 0;
  let hi = 0;
  for (let i = 0; i < n; i++) {
    lo = Math.min(lo, ys[i]);
    hi = Math.max(hi, ys[i]);
  }
  // A flat line (κ of straight segments is rounding, ±1e-17) keeps an axis a reader can use.
  const floor = data.least ?? 0;
  if (hi - lo < floor) [lo, hi] = [Math.min(lo, -floor / 2), Math.max(hi, floor / 2)];
  const scale = plotScale(frame, look.margin, [n > 0 ? xs[0] : 0, n > 0 ? xs[n - 1] : 1], [lo, hi > lo ? hi : lo + 1]);
  drawAxes(ctx, frame, scale, text, look);
  const { box } = scale;
  ctx.save();
  ctx.setLineDash([3, 3]);
  ctx.strokeStyle = look.axis;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let i = perSegment; i < n; i += perSegment) vertical(ctx, scale.x(xs[i]), box);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = THEME.comb.joint;
  ctx.beginPath();
  for (const x of data.breaks ?? []) vertical(ctx, scale.x(x), box);
  ctx.stroke();
  ctx.restore();
  ctx.strokeStyle = look.profile;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    const x = scale.x(xs[i]);
    const y = scale.y(ys[i]);
    if (i % perSegment === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
}

/** @param {CanvasRenderingContext2D} ctx @param {number} x @param {{ top: number, bottom: number }} box */
function vertical(ctx, x, box) {
  ctx.moveTo(x, box.top);
  ctx.lineTo(x, box.bottom);
}
