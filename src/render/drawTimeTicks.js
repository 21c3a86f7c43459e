import { THEME } from './theme.js';

/** More ticks than this would be a solid band: Δt is widened to keep under it. */
const MAX_TICKS = 2000;

/**
 * Equal-time ticks: a short line across the path wherever the car is at t = 0, Δt, 2Δt, … of a
 * pass, and a longer one each whole second, labelled. Where they bunch up the car is slow;
 * where they spread it is fast. Reads the timing; draws at constant size on screen.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../spline/createPath.js').Path} path
 * @param {import('../motion/createTiming.js').Timing} timing
 * @param {number} step Δt, s, > 0
 * @param {import('./lens.js').Lens} lens
 * @param {(seconds: number) => string} label a whole second's label, in the page's language ("3 s", "3 秒")
 */
export function drawTimeTicks(ctx, path, timing, step, lens, label) {
  const { duration } = timing;
  if (!(duration > 0) || !(path.length > 0) || !(step > 0)) return;
  const every = Math.max(1, Math.ceil(duration / step / MAX_TICKS));
  const dt = step * every;
  const look = THEME.timeTicks;
  const { zoom: z, ox, oy } = lens;
  const p = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  /** @type {{ x: number, y: number, s: number }[]} */
  const seconds = [];
  ctx.strokeStyle = look.colour;
  ctx.lineWidth = look.width;
  ctx.beginPath();
  const count = Math.floor(duration / dt + 1e-9);
  for (let k = 0; k <= count; k++) {
    const t = k * dt;
    path.pointAt(Math.min(path.length, Math.max(0, timing.distanceAt(t))), p);
    const whole = Math.abs(t - Math.round(t)) < dt / 2 && Math.round(t) > 0;
    const half = whole ? look.long : look.short;
    const nx = -Math.sin(p.angle) * half;
    const ny = Math.cos(p.angle) * half;
    const x = p.x * z + ox;
    const y = p.y * z + oy;
    ctx.moveTo(x - nx, y - ny);
    ctx.lineTo(x + nx, y + ny);
    if (whole) seconds.push({ x: x + nx * 1.4, y: y + ny * 1.4, s: Math.round(t) });
  }
  ctx.stroke();
  ctx.font = THEME.font;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  for (const { x, y, s } of seconds) {
    const text = label(s);
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(text, x, y);
    ctx.fillStyle = look.colour;
    ctx.fillText(text, x, y);
  }
  ctx.textAlign = 'start';
  ctx.textBaseline = 'alphabetic';
}
