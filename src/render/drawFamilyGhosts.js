import { strokeSamples, strokeSegments } from './drawCurve.js';
import { THEME } from './theme.js';

/**
 * The compare-families overlay: each other family's curve on the same points, thin, in its own
 * colour, under the current curve. A family that draws this very curve or an earlier ghost's
 * (Kochanek–Bartels with c = b = 0 beside the Cardinal) is left out here and named as such in
 * the legend.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ curve: string, samples: Float64Array, same: string | null }[]} ghosts
 * @param {import('./lens.js').Lens} lens
 */
export function drawFamilyGhosts(ctx, ghosts, lens) {
  ctx.lineWidth = THEME.ghostWidth + 0.5;
  for (const g of ghosts) {
    if (g.same !== null) continue;
    ctx.strokeStyle = /** @type {Record<string, string>} */ (THEME.families)[g.curve] ?? THEME.polygon;
    strokeSamples(ctx, g.samples, lens);
  }
}

/**
 * The segments a drag has changed so far, wide and pale under the curve: with a local family a
 * handful round the point, with the natural spline every one.
 * @param {CanvasRenderingContext2D} ctx
 * @param {Float64Array} b the Bézier form, 8 numbers a segment, world units
 * @param {readonly number[]} changed segment indices
 * @param {import('./lens.js').Lens} lens
 */
export function drawChangedSegments(ctx, b, changed, lens) {
  ctx.lineCap = 'round';
  strokeSegments(ctx, b, changed, lens, { colour: THEME.changed, width: THEME.curveWidth + 8, alpha: 0.85 });
  ctx.lineCap = 'butt';
}
