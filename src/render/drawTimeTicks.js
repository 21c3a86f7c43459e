import { THEME } from './theme.js';

/**
 * Equal-time ticks: a short line across the path wherever the car is at t = 0, Δt, 2Δt, … of a
 * pass, and a longer one each whole second, labelled. Where they bunch up the car is slow;
 * where they spread it is fast. Draws at constant size on screen; the places are computed once
 * per timing (src/motion/timeTicks.js, through derived.timeTicks).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReturnType<typeof import('../motion/timeTicks.js').timeTicks>} ticks world units, radians
 * @param {import('./lens.js').Lens} lens
 * @param {(seconds: number) => string} label a whole second's label, in the page's language ("3 s", "3 秒")
 */
export function drawTimeTicks(ctx, ticks, lens, label) {
  const look = THEME.timeTicks;
  const { zoom: z, ox, oy } = lens;
  const { x, y, angle, second } = ticks;
  ctx.strokeStyle = look.colour;
  ctx.lineWidth = look.width;
  ctx.beginPath();
  for (let k = 0; k < x.length; k++) {
    const half = second[k] > 0 ? look.long : look.short;
    const nx = -Math.sin(angle[k]) * half;
    const ny = Math.cos(angle[k]) * half;
    const sx = x[k] * z + ox;
    const sy = y[k] * z + oy;
    ctx.moveTo(sx - nx, sy - ny);
    ctx.lineTo(sx + nx, sy + ny);
  }
  ctx.stroke();
  ctx.save();
  ctx.font = THEME.font;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  for (let k = 0; k < x.length; k++) {
    if (second[k] === 0) continue;
    const text = label(second[k]);
    const sx = x[k] * z + ox - Math.sin(angle[k]) * look.long * 1.4;
    const sy = y[k] * z + oy + Math.cos(angle[k]) * look.long * 1.4;
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(text, sx, sy);
    ctx.fillStyle = look.colour;
    ctx.fillText(text, sx, sy);
  }
  ctx.restore();
}
