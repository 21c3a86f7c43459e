import { THEME } from './theme.js';

/**
 * The curvature comb: at each sample a tooth along the normal, away from the side the curve
 * turns to, κ·scale px long (so its length is proportional to the curvature, up to
 * THEME.comb.maxTooth on screen), and the line
 * through the tips, segment by segment: where κ jumps at a joint the tips' line steps.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../spline/curvatureComb.js').Comb} comb world units, κ in 1/px
 * @param {number} scale a tooth's length per unit κ, px² (on screen: κ is taken per world unit)
 * @param {import('./lens.js').Lens} lens
 */
export function drawComb(ctx, comb, scale, lens) {
  const { zoom: z, ox, oy } = lens;
  const per = comb.perSegment + 1;
  const count = comb.kappa.length;
  const cap = THEME.comb.maxTooth / z;
  /** The tip of tooth i on screen. @param {number} i @returns {[number, number]} */
  const tip = (i) => {
    // κ per world unit: a tooth keeps its length in world units, so it scales with the curve;
    // cut at maxTooth px on screen, where a cusp's κ would send it off the canvas.
    const len = Math.max(-cap, Math.min(cap, -comb.kappa[i] * scale));
    return [(comb.xy[2 * i] + comb.normal[2 * i] * len) * z + ox, (comb.xy[2 * i + 1] + comb.normal[2 * i + 1] * len) * z + oy];
  };
  ctx.lineWidth = 1;
  ctx.strokeStyle = THEME.comb.tooth;
  ctx.beginPath();
  for (let i = 0; i < count; i++) {
    const [x, y] = tip(i);
    ctx.moveTo(comb.xy[2 * i] * z + ox, comb.xy[2 * i + 1] * z + oy);
    ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.strokeStyle = THEME.comb.tips;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  for (let i = 0; i < count; i++) {
    const [x, y] = tip(i);
    if (i % per === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
}

/**
 * Marks the joints that are not G¹ (the direction jumps: the car's heading too) with a red
 * triangle standing on the point, outlined in the background colour.
 * @param {CanvasRenderingContext2D} ctx
 * @param {readonly { x: number, y: number }[]} joints world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawJointMarks(ctx, joints, lens) {
  const size = THEME.comb.jointSize;
  const { zoom: z, ox, oy } = lens;
  ctx.beginPath();
  for (const j of joints) {
    const x = j.x * z + ox;
    const y = j.y * z + oy - THEME.pointRadius - 4;
    ctx.moveTo(x, y);
    ctx.lineTo(x - size / 2, y - size);
    ctx.lineTo(x + size / 2, y - size);
    ctx.closePath();
  }
  ctx.lineWidth = 3;
  ctx.strokeStyle = THEME.background;
  ctx.stroke();
  ctx.fillStyle = THEME.comb.joint;
  ctx.fill();
}
