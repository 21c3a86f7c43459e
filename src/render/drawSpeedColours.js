import { worldPath } from './lens.js';
import { THEME } from './theme.js';

/** Pieces the path is coloured in: fine enough for smooth colour, cheap at any length. */
const PIECES = 400;

/**
 * The colour of a speed: slow red through amber and green to fast blue.
 * @param {number} f the speed as a fraction of the fastest, ∈ [0, 1]
 */
export function speedColour(f) {
  const hue = Math.round(Math.min(1, Math.max(0, f)) * 210);
  return `hsl(${hue}, 80%, 42%)`;
}

/**
 * The path coloured by the timing's speed along it, over the curve, and a legend (a colour bar
 * from 0 to the fastest speed, px/s) in the top left corner, below the grid's ruler (the
 * bottom left is where the status messages are).
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../spline/createPath.js').Path} path
 * @param {import('../motion/createTiming.js').Timing} timing
 * @param {import('./lens.js').Lens} lens
 * @param {{ label: string }} frame the legend's words ("speed (px/s)")
 */
export function drawSpeedColours(ctx, path, timing, lens, frame) {
  const { length } = path;
  if (!(length > 0)) return;
  let top = 0;
  const speeds = new Float64Array(PIECES);
  for (let i = 0; i < PIECES; i++) {
    speeds[i] = Math.abs(timing.speedAt(((i + 0.5) / PIECES) * length));
    if (Number.isFinite(speeds[i])) top = Math.max(top, speeds[i]);
  }
  if (!(top > 0)) return;
  const p = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  ctx.lineWidth = THEME.curveWidth + 2;
  ctx.lineCap = 'round';
  for (let i = 0; i < PIECES; i++) {
    worldPath(ctx, lens, (rx, ry) => {
      ctx.beginPath();
      for (let j = 0; j <= 4; j++) {
        path.pointAt(((i + j / 4) / PIECES) * length, p);
        if (j === 0) ctx.moveTo(p.x - rx, p.y - ry);
        else ctx.lineTo(p.x - rx, p.y - ry);
      }
    });
    ctx.strokeStyle = speedColour(speeds[i] / top);
    ctx.stroke();
  }
  ctx.lineCap = 'butt';
  legend(ctx, top, frame);
}

/** @param {CanvasRenderingContext2D} ctx @param {number} top px/s @param {{ label: string }} frame */
function legend(ctx, top, frame) {
  const { margin, width, height } = THEME.speedLegend;
  const x = margin + THEME.grid.rulerSize;
  const y = margin + THEME.grid.rulerSize + 18;
  ctx.fillStyle = 'rgba(251, 250, 247, 0.9)';
  ctx.fillRect(x - 4, y - 18, width + 8, height + 38);
  for (let i = 0; i < width; i++) {
    ctx.fillStyle = speedColour(i / (width - 1));
    ctx.fillRect(x + i, y, 1, height);
  }
  ctx.fillStyle = THEME.label;
  ctx.font = THEME.font;
  ctx.textBaseline = 'bottom';
  ctx.fillText(frame.label, x, y - 3);
  ctx.textBaseline = 'top';
  ctx.fillText('0', x, y + height + 3);
  ctx.textAlign = 'right';
  ctx.fillText(String(Math.round(top)), x + width, y + height + 3);
  ctx.textAlign = 'start';
  ctx.textBaseline = 'alphabetic';
}
