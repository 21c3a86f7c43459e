import { sampleSpline } from '../spline/index.js';
import { THEME } from './theme.js';

/** Samples per segment of a thumbnail: a few are enough at 64 px, and keep 20 000 points cheap. */
const THUMB_GRAIN = 4;

/** At most this many segments are drawn; longer paths are drawn from every k-th control point. */
const THUMB_SEGMENTS = 400;

/**
 * A small picture of a document's curve, fitted into width × height with a margin, for the
 * Recent list. Only reads the document.
 * @param {CanvasRenderingContext2D} ctx with the device-pixel transform set
 * @param {import('../state/document.js').Doc} doc
 * @param {number} width CSS px @param {number} height CSS px
 */
export function drawThumbnail(ctx, doc, width, height) {
  ctx.fillStyle = THEME.background;
  ctx.fillRect(0, 0, width, height);
  const stride = Math.max(1, Math.ceil(doc.points.length / THUMB_SEGMENTS));
  const points = doc.points.filter((_, i) => i % stride === 0 || i === doc.points.length - 1);
  if (points.length === 0) return;
  const samples = sampleSpline(points, { ...doc, grain: THUMB_GRAIN });
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (let i = 0; i < samples.length; i += 2) {
    minX = Math.min(minX, samples[i]);
    maxX = Math.max(maxX, samples[i]);
    minY = Math.min(minY, samples[i + 1]);
    maxY = Math.max(maxY, samples[i + 1]);
  }
  const margin = 4;
  const scale = Math.min((width - 2 * margin) / (maxX - minX || 1), (height - 2 * margin) / (maxY - minY || 1));
  const ox = (width - (maxX - minX) * scale) / 2 - minX * scale;
  const oy = (height - (maxY - minY) * scale) / 2 - minY * scale;
  ctx.strokeStyle = THEME.curve;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (let i = 0; i < samples.length; i += 2) ctx.lineTo(samples[i] * scale + ox, samples[i + 1] * scale + oy);
  ctx.stroke();
  ctx.fillStyle = THEME.point;
  for (const p of points.length <= 50 ? points : []) ctx.fillRect(p.x * scale + ox - 1.5, p.y * scale + oy - 1.5, 3, 3);
}
