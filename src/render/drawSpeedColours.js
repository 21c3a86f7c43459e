import { worldPath } from './lens.js';
import { THEME } from './theme.js';

/**
 * The colour of a speed on the legend's ramp (THEME.speedLegend.stops, slow to fast: a
 * colour-blind-safe sequence, dark enough at both ends to read on the canvas).
 * @param {number} f the speed as a fraction of the fastest, ∈ [0, 1]
 * @returns {string} 'rgb(r, g, b)'
 */
export function speedColour(f) {
  const stops = THEME.speedLegend.stops;
  const x = Math.min(1, Math.max(0, Number.isFinite(f) ? f : 0)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const a = hex(stops[i]);
  const b = hex(stops[i + 1]);
  const mix = (/** @type {number} */ k) => Math.round(a[k] + (b[k] - a[k]) * (x - i));
  return `rgb(${mix(0)}, ${mix(1)}, ${mix(2)})`;
}

/** @param {string} colour '#rrggbb' @returns {number[]} */
const hex = (colour) => [1, 3, 5].map((k) => parseInt(colour.slice(k, k + 2), 16));

/**
 * The path coloured by the timing's speed along it, over the curve, and a legend (a colour bar
 * from 0 to the fastest speed, px/s) in the top left corner, below the grid's ruler (the
 * bottom left is where the status messages are). The pieces are the derived data's; each of
 * the legend's colour bands is one stroke.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof import('../motion/speedPieces.js').speedPieces>} pieces world units
 * @param {import('./lens.js').Lens} lens
 * @param {{ label: string }} frame the legend's words ("speed (px/s)")
 */
export function drawSpeedColours(ctx, pieces, lens, frame) {
  const { xy, fraction, top, perPiece } = pieces;
  if (!(top > 0)) return;
  const { bands } = THEME.speedLegend;
  const band = (/** @type {number} */ f) => Math.min(bands - 1, Math.floor(f * bands));
  ctx.save();
  ctx.lineWidth = THEME.curveWidth + 2;
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (let b = 0; b < bands; b++) {
    let any = false;
    worldPath(ctx, lens, (rx, ry) => {
      ctx.beginPath();
      for (let i = 0; i < fraction.length; i++) {
        if (band(fraction[i]) !== b) continue;
        any = true;
        const o = 2 * i * perPiece;
        ctx.moveTo(xy[o] - rx, xy[o + 1] - ry);
        for (let j = 1; j < perPiece; j++) ctx.lineTo(xy[o + 2 * j] - rx, xy[o + 2 * j + 1] - ry);
      }
    });
    if (!any) continue;
    ctx.strokeStyle = speedColour((b + 0.5) / bands);
    ctx.stroke();
  }
  ctx.restore();
  legend(ctx, top, frame);
}

/** @param {CanvasRenderingContext2D} ctx @param {number} top px/s @param {{ label: string }} frame */
function legend(ctx, top, frame) {
  const { margin, width, height, bands, plate } = THEME.speedLegend;
  const x = margin + THEME.grid.rulerSize;
  const y = margin + THEME.grid.rulerSize + 18;
  ctx.save();
  ctx.fillStyle = plate;
  ctx.fillRect(x - 4, y - 18, width + 8, height + 38);
  const w = width / bands;
  for (let b = 0; b < bands; b++) {
    ctx.fillStyle = speedColour((b + 0.5) / bands);
    ctx.fillRect(x + b * w, y, w + 0.5, height);
  }
  ctx.fillStyle = THEME.label;
  ctx.font = THEME.font;
  ctx.textBaseline = 'bottom';
  ctx.fillText(frame.label, x, y - 3);
  ctx.textBaseline = 'top';
  ctx.fillText('0', x, y + height + 3);
  ctx.textAlign = 'right';
  ctx.fillText(String(Math.round(top)), x + width, y + height + 3);
  ctx.restore();
}
