import { MAX_NUMBERED } from './drawPointNumbers.js';
import { THEME } from './theme.js';

/**
 * Marks the points that have their own value of a per-knot option the curve reads (τ; and c, b
 * under Kochanek–Bartels): a dashed ring and the values ("τ 0.80 c −1.00") below and to the
 * right (the point numbers sit above), on a halo of the background colour. Drawn with the
 * words, after the car, so that nothing hides which points differ from the global values.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points world units, with their own values by key
 * @param {ReadonlyArray<{ key: string, symbol: string }>} rows the per-knot options to mark
 * @param {import('./lens.js').Lens} lens
 */
export function drawOwnValues(ctx, points, rows, lens) {
  const { colour, ringGap, ringWidth, dash } = THEME.ownValue;
  const r = THEME.pointRadius + ringGap;
  const { zoom: z, ox, oy } = lens;
  /** @param {{x: number, y: number}} p */
  const label = (p) => {
    const own = /** @type {Record<string, number | undefined>} */ (p);
    const parts = rows.filter((row) => own[row.key] !== undefined);
    return parts.map((row) => `${row.symbol} ${format(/** @type {number} */ (own[row.key]))}`).join(' ');
  };
  const marked = points.map(label);
  ctx.strokeStyle = colour;
  ctx.lineWidth = ringWidth;
  ctx.setLineDash(/** @type {number[]} */ (dash));
  ctx.beginPath();
  points.forEach((p, i) => {
    if (marked[i] === '') return;
    const x = p.x * z + ox;
    const y = p.y * z + oy;
    ctx.moveTo(x + r, y);
    ctx.arc(x, y, r, 0, 2 * Math.PI);
  });
  ctx.stroke();
  ctx.setLineDash([]);
  // Like the numbers, the values would merge into a band on a very dense path.
  if (points.length > MAX_NUMBERED) return;
  ctx.font = THEME.font;
  ctx.textBaseline = 'top';
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  points.forEach((p, i) => {
    if (marked[i] === '') return;
    const x = p.x * z + ox + r - 2;
    const y = p.y * z + oy + r - 2;
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(marked[i], x, y);
    ctx.fillStyle = colour;
    ctx.fillText(marked[i], x, y);
  });
  ctx.textBaseline = 'alphabetic';
}

/** Two decimals, with a true minus sign. @param {number} v */
const format = (v) => v.toFixed(2).replace('-', '−');
