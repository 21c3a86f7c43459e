import { marker } from './drawDistancePlot.js';
import { drawAxes, plotScale } from './plotAxes.js';
import { THEME } from './theme.js';

/**
 * The speed–distance plot v(s): the speed the timing sets along the path (a line), the speed
 * measured on screen over the last frames (dots), and the car now. The lab's stepping sets no
 * speed: it has dots only. Reads only; returns the scale, for a click.
 * @param {CanvasRenderingContext2D} ctx @param {{ width: number, height: number }} frame CSS px
 * @param {{ samples: ReturnType<typeof import('../motion/sampleTiming.js').sampleTiming> | null,
 *   trace: import('../car/speedTrace.js').SpeedTrace, length: number, top: number,
 *   now: { distance: number, speed: number } | null }} data px, px/s; `top` is the axis's
 *   maximum, kept by the caller so that it does not jump from frame to frame
 * @param {{ title: string, x: string, y: string }} text
 * @returns {import('./plotAxes.js').PlotScale}
 */
export function drawSpeedPlot(ctx, frame, data, text) {
  const look = THEME.plot;
  const { samples, trace, length, top, now } = data;
  const scale = plotScale(frame, look.margin, [0, length > 0 ? length : 1], [0, top]);
  drawAxes(ctx, frame, scale, text, look);
  const clampY = (/** @type {number} */ v) => scale.y(Math.min(Math.max(v, 0), scale.yAxis.max));
  if (samples) {
    ctx.strokeStyle = look.profile;
    ctx.lineWidth = 2;
    ctx.beginPath();
    for (let i = 0; i < samples.at.length; i++) {
      const x = scale.x(samples.at[i]);
      const y = clampY(samples.speeds[i]);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  drawSpeedNow(ctx, scale, { trace, length, now });
  return scale;
}

/**
 * What changes on a v(s) plot drawn before while the car drives: the speeds traced and the car now.
 * @param {CanvasRenderingContext2D} ctx @param {import('./plotAxes.js').PlotScale} scale the plot's
 * @param {{ trace: import('../car/speedTrace.js').SpeedTrace, length: number,
 *   now: { distance: number, speed: number } | null }} data px, px/s
 */
export function drawSpeedNow(ctx, scale, { trace, length, now }) {
  const look = THEME.plot;
  const clampY = (/** @type {number} */ v) => scale.y(Math.min(Math.max(v, 0), scale.yAxis.max));
  ctx.fillStyle = look.trace;
  trace.forEach((f, v) => ctx.fillRect(scale.x(f * length) - 1, clampY(v) - 1, 2, 2));
  if (now) marker(ctx, scale.x(now.distance), clampY(now.speed), scale.box, look.now);
}
