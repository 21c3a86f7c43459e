import { MAX_NUMBERED } from './drawPointNumbers.js';
import { THEME } from './theme.js';

/**
 * Marks the points that have their own τ: a dashed ring and the value ("τ 0.80") below and to
 * the right (the point numbers sit above), on a halo of the background colour. Drawn with the
 * words, after the car, so that nothing hides which points differ from the global τ.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number, tension?: number}>} points world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawOwnTension(ctx, points, lens) {
  const { colour, ringGap, ringWidth, dash } = THEME.ownValue;
  const r = THEME.pointRadius + ringGap;
  const { zoom: z, ox, oy } = lens;
  ctx.strokeStyle = colour;
  ctx.lineWidth = ringWidth;
  ctx.setLineDash(/** @type {number[]} */ (dash));
  ctx.beginPath();
  for (const p of points) {
    if (p.tension === undefined) continue;
    const x = p.x * z + ox;
    const y = p.y * z + oy;
    ctx.moveTo(x + r, y);
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  }
  ctx.stroke();
  ctx.setLineDash([]);
  // Like the numbers, the values would merge into a band on a very dense path.
  if (points.length > MAX_NUMBERED) return;
  ctx.font = THEME.font;
  ctx.textBaseline = 'top';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  for (const p of points) {
    if (p.tension === undefined) continue;
    const text = `τ ${p.tension.toFixed(2)}`;
    const x = p.x * z + ox + r - 2;
    const y = p.y * z + oy + r - 2;
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(text, x, y);
    ctx.fillStyle = colour;
    ctx.fillText(text, x, y);
  }
  ctx.textBaseline = 'alphabetic';
}
