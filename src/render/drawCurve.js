import { CHUNK } from './chunk.js';
import { worldPath } from './lens.js';
import { THEME } from './theme.js';

/**
 * Strokes the curve: exactly, from its Bézier form, or as the polyline through the grain
 * samples (what the lab drew, and what grain means).
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../state/derive.js').Derived} derived
 * @param {'exact' | 'polyline'} mode
 * @param {import('./lens.js').Lens} lens
 */
export function drawCurve(ctx, derived, mode, lens) {
  ctx.strokeStyle = THEME.curve;
  ctx.lineWidth = THEME.curveWidth;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  if (mode === 'polyline') strokeSamples(ctx, derived.samples, lens);
  else strokeBezier(ctx, derived.bezier, derived.spline.closed, lens);
}

/** @param {CanvasRenderingContext2D} ctx @param {Float64Array} samples world units @param {import('./lens.js').Lens} lens */
export function strokeSamples(ctx, samples, lens) {
  const count = samples.length / 2;
  for (let first = 0; first + 1 < count; first += CHUNK) {
    const last = Math.min(count - 1, first + CHUNK);
    worldPath(ctx, lens, (rx, ry) => {
      ctx.beginPath();
      ctx.moveTo(samples[2 * first] - rx, samples[2 * first + 1] - ry);
      for (let i = first + 1; i <= last; i++) ctx.lineTo(samples[2 * i] - rx, samples[2 * i + 1] - ry);
    });
    ctx.stroke();
  }
}

/**
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} b the Bézier form, world units
 * @param {boolean} closed @param {import('./lens.js').Lens} lens
 */
export function strokeBezier(ctx, b, closed, lens) {
  const segments = b.length / 8;
  for (let first = 0; first < segments; first += CHUNK) {
    const last = Math.min(segments, first + CHUNK);
    worldPath(ctx, lens, (rx, ry) => {
      ctx.beginPath();
      ctx.moveTo(b[8 * first] - rx, b[8 * first + 1] - ry);
      for (let k = first; k < last; k++) {
        const i = 8 * k;
        ctx.bezierCurveTo(b[i + 2] - rx, b[i + 3] - ry, b[i + 4] - rx, b[i + 5] - ry, b[i + 6] - rx, b[i + 7] - ry);
      }
      if (closed && segments <= CHUNK) ctx.closePath();
    });
    ctx.stroke();
  }
}

/**
 * Highlights one segment (hovered or selected in the matrix panel).
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} b @param {number} k
 * @param {import('./lens.js').Lens} lens
 */
export function drawSegmentHighlight(ctx, b, k, lens) {
  if (k < 0 || 8 * k >= b.length) return;
  strokeSegments(ctx, b, [k], lens, { colour: THEME.hover, width: THEME.curveWidth + 4, alpha: 0.45 });
}

/**
 * Strokes some segments of the Bézier form wide and translucent, in world units (worldPath):
 * the hovered segment, the segments a drag changed.
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} b 8 numbers a segment
 * @param {readonly number[]} segments indices @param {import('./lens.js').Lens} lens
 * @param {{ colour: string, width: number, alpha: number }} look width in CSS px
 */
export function strokeSegments(ctx, b, segments, lens, { colour, width, alpha }) {
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.globalAlpha = alpha;
  worldPath(ctx, lens, (rx, ry) => {
    ctx.beginPath();
    for (const k of segments) {
      const i = 8 * k;
      ctx.moveTo(b[i] - rx, b[i + 1] - ry);
      ctx.bezierCurveTo(b[i + 2] - rx, b[i + 3] - ry, b[i + 4] - rx, b[i + 5] - ry, b[i + 6] - rx, b[i + 7] - ry);
    }
  });
  ctx.stroke();
  ctx.globalAlpha = 1;
}

/**
 * The compare overlay: one thin curve per tension, drawn under the current one.
 * @param {CanvasRenderingContext2D} ctx
 * @param {{ tension: number, samples: Float64Array }[]} ghosts
 * @param {import('./lens.js').Lens} lens
 */
export function drawGhosts(ctx, ghosts, lens) {
  ctx.lineWidth = THEME.ghostWidth;
  ghosts.forEach((g, i) => {
    ctx.strokeStyle = THEME.ghosts[i % THEME.ghosts.length];
    strokeSamples(ctx, g.samples, lens);
  });
}

/**
 * The rows the compare-tensions legend shows, the current curve first, each ghost in its colour.
 * @param {number[]} tensions of the ghosts, in their colour order
 * @param {(tension: number) => string} label legend text for a tension
 * @param {string} current legend text for the current curve
 * @returns {LegendRow[]}
 */
export function tensionRows(tensions, label, current) {
  /** @type {LegendRow[]} */
  const rows = [{ text: current, colour: THEME.curve, line: THEME.curveWidth }];
  tensions.forEach((t, i) =>
    rows.push({ text: label(t), colour: THEME.ghosts[i % THEME.ghosts.length], line: THEME.ghostWidth }),
  );
  return rows;
}

/** @typedef {{ text: string, colour: string, line: number }} LegendRow a swatch line and its words */

/**
 * The overlays' legend in the top right corner: drawn last, on a plate of the background
 * colour, so that neither the curve nor the car can hide it.
 * @param {CanvasRenderingContext2D} ctx
 * @param {readonly LegendRow[]} rows top to bottom
 * @param {number} width canvas width in CSS px, to place the legend
 */
export function drawLegend(ctx, rows, width) {
  ctx.font = THEME.font;
  ctx.textBaseline = 'middle';
  const textWidth = Math.max(...rows.map((r) => ctx.measureText(r.text).width));
  const L = THEME.legend;
  const textX = L.swatchLength + L.swatchGap;
  // The whole-pixel sums are formed before the (fractional) text width enters, so that x and the
  // plate round exactly as the literal layout (x = width − textWidth − 54) did.
  const x = width - textWidth - (L.margin + textX + L.padRight);
  const top = width <= L.narrowWidth ? L.narrowTop : L.margin;
  ctx.fillStyle = THEME.background;
  ctx.globalAlpha = 0.9;
  ctx.fillRect(x - L.padLeft, top, textWidth + (L.padLeft + textX + L.padRight), rows.length * L.rowHeight + 2 * L.padY);
  ctx.globalAlpha = 1;
  const firstY = top + L.padY + L.rowHeight / 2;
  rows.forEach((r, i) => {
    const y = firstY + i * L.rowHeight;
    ctx.strokeStyle = r.colour;
    ctx.lineWidth = r.line;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + L.swatchLength, y);
    ctx.stroke();
    ctx.fillStyle = THEME.label;
    ctx.fillText(r.text, x + textX, y);
  });
}
