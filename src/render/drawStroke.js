import { THEME } from './theme.js';

/**
 * A sketch being drawn: the pointer's path as a pencil line, a constant width on screen.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Float64Array} stroke [x0, y0, x1, y1, …] world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawStroke(ctx, stroke, lens) {
  const { zoom: z, ox, oy } = lens;
  ctx.strokeStyle = THEME.stroke.colour;
  ctx.lineWidth = THEME.stroke.width;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(stroke[0] * z + ox, stroke[1] * z + oy);
  for (let i = 2; i + 1 < stroke.length; i += 2) ctx.lineTo(stroke[i] * z + ox, stroke[i + 1] * z + oy);
  if (stroke.length === 2) ctx.lineTo(stroke[0] * z + ox + 0.01, stroke[1] * z + oy);
  ctx.stroke();
}
