import { THEME } from './theme.js';

/**
 * The guides of a snap under way: a thin dashed line from the point lined up with (or, for a
 * round direction, the previous point) to the snapped point, so the user sees why the point
 * stopped there.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<import('../view/snap.js').Guide>} guides world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawSnapGuides(ctx, guides, lens) {
  if (guides.length === 0) return;
  const { colour, width, dash } = THEME.guide;
  const { zoom: z, ox, oy } = lens;
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.setLineDash(/** @type {number[]} */ (dash));
  ctx.beginPath();
  for (const g of guides) {
    ctx.moveTo(g.from.x * z + ox, g.from.y * z + oy);
    ctx.lineTo(g.to.x * z + ox, g.to.y * z + oy);
  }
  ctx.stroke();
  ctx.setLineDash([]);
}
