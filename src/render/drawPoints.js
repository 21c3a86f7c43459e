import { CHUNK } from './chunk.js';
import { THEME } from './theme.js';

/**
 * Above this many markers they are drawn as squares: thousands of antialiased circles cost
 * headless Chromium's software rasterizer a frame of their own (10 000 took 50 ms a frame with
 * the curve, 17 ms as squares), and at that density they overlap into one band anyway.
 */
export const DENSE_MARKERS = 2000;

/**
 * The control points as handles; the selected ones ringed.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points
 * @param {ReadonlyArray<number>} selection the selected points' indices
 * @param {import('./lens.js').Lens} lens markers keep their size on screen at every zoom
 */
export function drawControlPoints(ctx, points, selection, lens) {
  const r = THEME.pointRadius;
  const { zoom, ox, oy } = lens;
  ctx.fillStyle = THEME.point;
  const x = (/** @type {number} */ i) => points[i].x * zoom + ox;
  const y = (/** @type {number} */ i) => points[i].y * zoom + oy;
  (points.length > DENSE_MARKERS ? fillSquares : fillCircles)(ctx, points.length, x, y, r);
  if (selection.length === 0) return;
  ctx.strokeStyle = THEME.pointSelected;
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (const i of selection) {
    if (i >= points.length) continue;
    ctx.moveTo(x(i) + r + 4, y(i));
    ctx.arc(x(i), y(i), r + 4, 0, 2 * Math.PI);
  }
  ctx.stroke();
}

/**
 * The interpolated samples, the points the lab's "show interpolation points" drew.
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} samples world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawSamples(ctx, samples, lens) {
  const r = THEME.sampleRadius;
  const { zoom, ox, oy } = lens;
  ctx.fillStyle = THEME.samples;
  const count = samples.length / 2;
  const x = (/** @type {number} */ i) => samples[2 * i] * zoom + ox;
  const y = (/** @type {number} */ i) => samples[2 * i + 1] * zoom + oy;
  (count > DENSE_MARKERS ? fillSquares : fillCircles)(ctx, count, x, y, r);
}

/**
 * Markers i = 0 … count − 1 at (x(i), y(i)): the coordinates are read through functions so that
 * points and flat sample arrays share this code without building an object per marker.
 * @param {CanvasRenderingContext2D} ctx @param {number} count
 * @param {(i: number) => number} x @param {(i: number) => number} y @param {number} r radius, CSS px
 */
function fillCircles(ctx, count, x, y, r) {
  for (let first = 0; first < count; first += CHUNK) {
    ctx.beginPath();
    for (let i = first; i < Math.min(count, first + CHUNK); i++) {
      ctx.moveTo(x(i) + r, y(i));
      ctx.arc(x(i), y(i), r, 0, 2 * Math.PI);
    }
    ctx.fill();
  }
}

/**
 * As fillCircles, as squares of side 2r.
 * @param {CanvasRenderingContext2D} ctx @param {number} count
 * @param {(i: number) => number} x @param {(i: number) => number} y @param {number} r CSS px
 */
function fillSquares(ctx, count, x, y, r) {
  // At this density consecutive markers fall within a pixel of each other (400 000 samples of a
  // 20 000-point path lie 0.03 px apart): one square a pixel is the same band on screen at a
  // fraction of the calls (each about a microsecond of the canvas's bindings).
  let cx = NaN;
  let cy = NaN;
  for (let i = 0; i < count; i++) {
    const px = x(i);
    const py = y(i);
    const qx = Math.round(px);
    const qy = Math.round(py);
    if (qx === cx && qy === cy) continue;
    cx = qx;
    cy = qy;
    ctx.fillRect(px - r, py - r, 2 * r, 2 * r);
  }
}
