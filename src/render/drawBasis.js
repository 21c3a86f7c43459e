import { drawAxes, plotScale } from './plotAxes.js';
import { THEME } from './theme.js';

/**
 * The four blending functions of a segment's matrix: b_j(u) = [u³ u² u 1] · (column j of M), the
 * weights P(u) gives p_{k−1}, p_k, p_{k+1}, p_{k+2}. For the Cardinal they dip below 0 (the
 * negative lobes that let the curve overshoot); the B-spline's never do (its convex hull).
 * @param {ArrayLike<number>} m the 4 × 4 matrix, row-major
 * @param {number} u ∈ [0, 1]
 * @returns {[number, number, number, number]}
 */
export function blendingWeights(m, u) {
  const powers = [u * u * u, u * u, u, 1];
  /** @type {[number, number, number, number]} */
  const out = [0, 0, 0, 0];
  for (let j = 0; j < 4; j++) for (let r = 0; r < 4; r++) out[j] += powers[r] * m[4 * r + j];
  return out;
}

/**
 * The blending functions plotted over u ∈ [0, 1], one colour each, with u marked (NaN: none).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ArrayLike<number>} m row-major
 * @param {number} u ∈ [0, 1], or NaN
 * @param {{ width: number, height: number }} frame CSS px
 * @param {{ title: string, x: string, y: string, names: string[] }} text the names of the four points
 */
export function drawBasis(ctx, m, u, frame, text) {
  let [lo, hi] = [0, 1];
  for (let i = 0; i <= 40; i++) {
    for (const w of blendingWeights(m, i / 40)) [lo, hi] = [Math.min(lo, w), Math.max(hi, w)];
  }
  const scale = plotScale(frame, { left: 34, right: 8, top: 18, bottom: 16 }, [0, 1], [lo, hi]);
  drawAxes(ctx, frame, scale, text, THEME.plot);
  const colours = THEME.basis;
  ctx.lineWidth = 2;
  for (let j = 0; j < 4; j++) {
    ctx.strokeStyle = colours[j];
    ctx.beginPath();
    for (let i = 0; i <= 60; i++) {
      const w = blendingWeights(m, i / 60)[j];
      if (i === 0) ctx.moveTo(scale.x(i / 60), scale.y(w));
      else ctx.lineTo(scale.x(i / 60), scale.y(w));
    }
    ctx.stroke();
  }
  // The names in the title's row, right-aligned, clear of the curves.
  ctx.font = THEME.plot.font;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'right';
  let x = frame.width - 4;
  for (let j = 3; j >= 0; j--) {
    ctx.fillStyle = colours[j];
    ctx.fillText(text.names[j], x, 2);
    x -= ctx.measureText(text.names[j]).width + 8;
  }
  if (!(u >= 0 && u <= 1)) return;
  ctx.strokeStyle = THEME.plot.now;
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(Math.round(scale.x(u)) + 0.5, scale.box.top);
  ctx.lineTo(Math.round(scale.x(u)) + 0.5, scale.box.bottom);
  ctx.stroke();
  const weights = blendingWeights(m, u);
  for (let j = 0; j < 4; j++) {
    ctx.fillStyle = colours[j];
    ctx.beginPath();
    ctx.arc(scale.x(u), scale.y(weights[j]), 3, 0, 2 * Math.PI);
    ctx.fill();
  }
}
