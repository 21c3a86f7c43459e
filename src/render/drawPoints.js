import { CHUNK } from './chunk.js';
import { THEME } from './theme.js';

/**
 * The control points as handles; the selected one ringed.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points
 * @param {number} selected index, −1 for none
 */
export function drawControlPoints(ctx, points, selected) {
  const r = THEME.pointRadius;
  ctx.fillStyle = THEME.point;
  for (let first = 0; first < points.length; first += CHUNK) {
    ctx.beginPath();
    for (let i = first; i < Math.min(points.length, first + CHUNK); i++) {
      const p = points[i];
      ctx.moveTo(p.x + r, p.y);
      ctx.arc(p.x, p.y, r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
  if (selected >= 0 && selected < points.length) {
    const p = points[selected];
    ctx.strokeStyle = THEME.pointSelected;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(p.x, p.y, r + 4, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

/**
 * The interpolated samples, the points the lab's "show interpolation points" drew.
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} samples
 */
export function drawSamples(ctx, samples) {
  const r = THEME.sampleRadius;
  ctx.fillStyle = THEME.samples;
  for (let first = 0; first < samples.length; first += 2 * CHUNK) {
    ctx.beginPath();
    for (let i = first; i < Math.min(samples.length, first + 2 * CHUNK); i += 2) {
      ctx.moveTo(samples[i] + r, samples[i + 1]);
      ctx.arc(samples[i], samples[i + 1], r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
}
