import { THEME } from './theme.js';

/**
 * The selection box being drawn (Shift+drag): a light fill and a thin outline.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../view/camera.js').Bounds} box world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawSelectionBox(ctx, box, lens) {
  const { zoom: z, ox, oy } = lens;
  const x = box.minX * z + ox;
  const y = box.minY * z + oy;
  const w = (box.maxX - box.minX) * z;
  const h = (box.maxY - box.minY) * z;
  ctx.fillStyle = THEME.box.fill;
  ctx.fillRect(x, y, w, h);
  ctx.strokeStyle = THEME.box.line;
  ctx.lineWidth = 1;
  ctx.strokeRect(x + 0.5, y + 0.5, w, h);
}
