import { THEME } from './theme.js';

/**
 * Parametrization made visible: dots at equal steps of u (the grain samples, where the lab's car
 * stood frame after frame) and short bars across the path at equal steps of arc length (where a
 * car at constant speed stands). Where the dots spread out |P′(u)| is large.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Float64Array} samples points at equal steps of u [x0, y0, …] (the grain samples, or every
 *   few of them on a long path), world units
 * @param {Float64Array} even as many points at equal arc length, world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawParamTicks(ctx, samples, even, lens) {
  const { zoom: z, ox, oy } = lens;
  const { equalU, equalS, dot, bar } = THEME.param;
  ctx.strokeStyle = equalS;
  ctx.lineWidth = 2;
  ctx.beginPath();
  const n = even.length / 2;
  for (let i = 0; i < n; i++) {
    // Across the path: perpendicular to the chord through the neighbours.
    const a = Math.max(0, i - 1);
    const b = Math.min(n - 1, i + 1);
    const dx = (even[2 * b] - even[2 * a]) * z;
    const dy = (even[2 * b + 1] - even[2 * a + 1]) * z;
    const d = Math.hypot(dx, dy) || 1;
    const x = even[2 * i] * z + ox;
    const y = even[2 * i + 1] * z + oy;
    ctx.moveTo(x - (dy / d) * bar, y + (dx / d) * bar);
    ctx.lineTo(x + (dy / d) * bar, y - (dx / d) * bar);
  }
  ctx.stroke();
  ctx.fillStyle = equalU;
  ctx.beginPath();
  for (let i = 0; i < samples.length; i += 2) {
    const x = samples[i] * z + ox;
    const y = samples[i + 1] * z + oy;
    ctx.moveTo(x + dot, y);
    ctx.arc(x, y, dot, 0, 2 * Math.PI);
  }
  // Ringed in the background colour: told apart from the curve they sit on.
  ctx.lineWidth = 1.5;
  ctx.strokeStyle = THEME.background;
  ctx.stroke();
  ctx.fill();
}
