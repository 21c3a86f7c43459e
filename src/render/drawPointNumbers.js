import { subscript } from './drawGuides.js';
import { THEME } from './theme.js';

/** Past this many points the numbers would overlap into a grey band: they are not drawn. */
export const MAX_NUMBERED = 500;

/**
 * The control points' names p₀ … pₙ₋₁ beside them, so that "Segment 2: p₂ → p₃" in the
 * matrix panel is what a student sees on the canvas. Drawn on a halo of the background
 * colour so that the curve, the guides and the car never hide them.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points world units
 * @param {import('./lens.js').Lens} lens
 */
export function drawPointNumbers(ctx, points, lens) {
  if (points.length > MAX_NUMBERED) return;
  ctx.font = THEME.font;
  ctx.textBaseline = 'bottom';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  ctx.strokeStyle = THEME.background;
  ctx.fillStyle = THEME.label;
  const offset = THEME.pointRadius + 3;
  const { zoom: z, ox, oy } = lens;
  points.forEach((p, i) => {
    const text = `p${subscript(i)}`;
    const x = p.x * z + ox + offset;
    const y = p.y * z + oy - offset;
    ctx.strokeText(text, x, y);
    ctx.fillText(text, x, y);
  });
}
