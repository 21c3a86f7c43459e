import { formatGridLabel, gridLevels, gridLines } from '../view/grid.js';
import { THEME } from './theme.js';

/**
 * The grid in world units, its spacing adapted to the zoom (1-2-5 steps, 16–40 px apart on
 * screen), every 5th or 10th line stronger, the axes x = 0 and y = 0 stronger still, and rulers
 * along the top and left edges labelling the strong lines. Lines sit on whole device pixels
 * (+0.5 at 1 CSS px wide) so a 1 px line stays sharp.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../view/camera.js').Camera} camera
 * @param {number} width CSS px @param {number} height CSS px
 */
export function drawGrid(ctx, camera, width, height) {
  const { minor, major, every } = gridLevels(camera.zoom);
  const size = { width, height };
  const { xs, ys, kx, ky } = gridLines(camera, size, minor);
  const sx = (/** @type {number} */ x) => Math.round((x - camera.x) * camera.zoom + width / 2) + 0.5;
  const sy = (/** @type {number} */ y) => Math.round((y - camera.y) * camera.zoom + height / 2) + 0.5;
  const G = THEME.grid;
  ctx.lineWidth = 1;
  for (const [colour, pick] of /** @type {const} */ ([
    [G.minor, (/** @type {number} */ k) => k % every !== 0],
    [G.major, (/** @type {number} */ k) => k % every === 0 && k !== 0],
    [G.axis, (/** @type {number} */ k) => k === 0],
  ])) {
    ctx.strokeStyle = colour;
    ctx.beginPath();
    xs.forEach((x, i) => {
      if (!pick(kx + i)) return;
      ctx.moveTo(sx(x), 0);
      ctx.lineTo(sx(x), height);
    });
    ys.forEach((y, i) => {
      if (!pick(ky + i)) return;
      ctx.moveTo(0, sy(y));
      ctx.lineTo(width, sy(y));
    });
    ctx.stroke();
  }
  drawRulers(ctx, { xs, ys, kx, ky, every, major }, sx, sy, width, height);
}

/**
 * The rulers: a strip along the top and the left edge with the strong lines' values.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ xs: Float64Array, ys: Float64Array, kx: number, ky: number, every: number, major: number }} lines
 * @param {(x: number) => number} sx @param {(y: number) => number} sy world → CSS px
 * @param {number} width CSS px @param {number} height CSS px
 */
function drawRulers(ctx, { xs, ys, kx, ky, every, major }, sx, sy, width, height) {
  const G = THEME.grid;
  ctx.fillStyle = G.ruler;
  ctx.fillRect(0, 0, width, G.rulerSize);
  ctx.fillRect(0, G.rulerSize, G.rulerSize, height - G.rulerSize);
  ctx.font = G.font;
  ctx.fillStyle = G.label;
  ctx.textBaseline = 'middle';
  ctx.textAlign = 'left';
  // A label that would run past the canvas's edge (or into the other ruler) is left out: cut
  // off, "2000" would read as "20".
  xs.forEach((x, i) => {
    if ((kx + i) % every !== 0 || sx(x) < G.rulerSize) return;
    const text = formatGridLabel(x, major);
    if (sx(x) + 3 + ctx.measureText(text).width > width) return;
    ctx.fillText(text, sx(x) + 3, G.rulerSize / 2);
  });
  ctx.save();
  ctx.rotate(-Math.PI / 2);
  ys.forEach((y, i) => {
    if ((ky + i) % every !== 0) return;
    const text = formatGridLabel(y, major);
    // Rotated a quarter turn: (x, y) on screen is (−y, x) here; the text reads bottom to top,
    // from 3 px above the line up.
    if (sy(y) - 3 - ctx.measureText(text).width < G.rulerSize || sy(y) > height) return;
    ctx.fillText(text, -sy(y) + 3, G.rulerSize / 2);
  });
  ctx.restore();
  ctx.textAlign = 'start';
  ctx.textBaseline = 'alphabetic';
}
