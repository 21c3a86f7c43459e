import { drawAxes, plotScale } from './plotAxes.js';
import { THEME } from './theme.js';

/**
 * The distance–time plot s(t) of one pass: the distance the timing gives at each time, and the
 * car's place in it now. Reads only; the scale is returned so a click can be turned into a time.
 * @param {CanvasRenderingContext2D} ctx @param {{ width: number, height: number }} frame CSS px
 * @param {{ samples: ReturnType<typeof import('../motion/sampleTiming.js').sampleTiming>,
 *   duration: number, now: { time: number, distance: number } | null }} data s, px
 * @param {{ title: string, x: string, y: string }} text
 * @returns {import('./plotAxes.js').PlotScale}
 */
export function drawDistancePlot(ctx, frame, data, text) {
  const look = THEME.plot;
  const { samples, duration, now } = data;
  const scale = plotScale(frame, look.margin, [0, duration > 0 ? duration : 1], [samples.lowDistance, samples.highDistance]);
  drawAxes(ctx, frame, scale, text, look);
  ctx.strokeStyle = look.profile;
  ctx.lineWidth = 2;
  ctx.beginPath();
  for (let i = 0; i < samples.times.length; i++) {
    const x = scale.x(samples.times[i]);
    const y = scale.y(samples.distances[i]);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
  drawDistanceNow(ctx, scale, now);
  return scale;
}

/**
 * The car's place on an s(t) plot drawn before (what changes from frame to frame while it drives).
 * @param {CanvasRenderingContext2D} ctx @param {import('./plotAxes.js').PlotScale} scale the plot's
 * @param {{ time: number, distance: number } | null} now s, px
 */
export function drawDistanceNow(ctx, scale, now) {
  if (now) marker(ctx, scale.x(now.time), scale.y(now.distance), scale.box, THEME.plot.now);
}

/**
 * The car now: a dot, with thin lines to both axes so its values can be read off them.
 * @param {CanvasRenderingContext2D} ctx @param {number} x @param {number} y px
 * @param {{ left: number, bottom: number }} box @param {string} colour
 */
export function marker(ctx, x, y, box, colour) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 3]);
  ctx.beginPath();
  ctx.moveTo(box.left, y);
  ctx.lineTo(x, y);
  ctx.lineTo(x, box.bottom);
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.fillStyle = colour;
  ctx.beginPath();
  ctx.arc(x, y, 4, 0, 2 * Math.PI);
  ctx.fill();
}
