import { THEME } from './theme.js';

/**
 * The live plot of the car's actual speed (px/s, vertical) against its position along the
 * path (0 … 1, horizontal), with the set speed as a dashed line (by arc length; the lab's mode
 * sets no speed): flat by arc length, jagged in the lab's mode.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../car/speedTrace.js').SpeedTrace} trace
 * @param {{ width: number, height: number, setSpeed: number | null, top: number, label: string }} frame
 *   CSS px; `top` is the axis's maximum in px/s (see speedScale), kept by the caller so that
 *   the axis does not jump from frame to frame
 */
export function drawSpeedPlot(ctx, trace, frame) {
  const { width, height, setSpeed, top } = frame;
  const look = THEME.speedPlot;
  ctx.fillStyle = look.background;
  ctx.fillRect(0, 0, width, height);
  const pad = 4;
  const x = (/** @type {number} */ f) => pad + f * (width - 2 * pad);
  const y = (/** @type {number} */ v) => height - pad - (Math.min(v, top) / top) * (height - 2 * pad - 12);
  if (setSpeed !== null) {
    ctx.strokeStyle = look.setSpeed;
    ctx.setLineDash([4, 3]);
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(pad, y(setSpeed));
    ctx.lineTo(width - pad, y(setSpeed));
    ctx.stroke();
    ctx.setLineDash([]);
  }
  ctx.fillStyle = look.trace;
  trace.forEach((f, v) => ctx.fillRect(x(f) - 1, y(v) - 1, 2, 2));
  ctx.fillStyle = look.text;
  ctx.font = look.font;
  ctx.textBaseline = 'top';
  ctx.fillText(`${frame.label} (0 – ${top} px/s)`, pad, 2);
}

/**
 * The top of the plot's axis, px/s, on a 1-2-5 scale: twice the set speed, or what the lab's
 * stepping can reach (N samples a frame across the widest sample gap at 60 Hz), or the
 * fastest value traced, whichever is largest.
 * @param {import('../car/speedTrace.js').SpeedTrace} trace
 * @param {number} floor px/s the axis reaches at least
 */
export function speedScale(trace, floor) {
  let top = floor;
  trace.forEach((_, v) => {
    if (v > top) top = v;
  });
  return niceCeil(top);
}

/** @param {number} v */
function niceCeil(v) {
  const p = 10 ** Math.floor(Math.log10(Math.max(v, 1)));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}
