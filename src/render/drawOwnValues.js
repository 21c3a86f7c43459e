import { MAX_NUMBERED } from './drawPointNumbers.js';
import { THEME } from './theme.js';

/**
 * Where a point's own values go, in order of preference: below right, as ever, unless a
 * neighbouring chord runs through the label there; then above left, below left, above right.
 * The corners other labels use (the point numbers above right, the keys' speeds below left) are
 * passed in `taken`.
 */
const CORNERS = Object.freeze([
  { name: 'below-right', right: true, below: true },
  { name: 'above-left', right: false, below: false },
  { name: 'below-left', right: false, below: true },
  { name: 'above-right', right: true, below: false },
]);

/**
 * Marks the points that have their own value of a per-knot option the curve reads (τ; and c, b
 * under Kochanek–Bartels): a dashed ring and the values ("τ 0.80 c −1.00") in a corner beside
 * the point that no chord to a neighbour crosses (the curve runs near its chords there), on a
 * halo of the background colour. Drawn with the words, after the car, so that nothing hides
 * which points differ from the global values.
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points world units, with their own values by key
 * @param {ReadonlyArray<{ key: string, symbol: string }>} rows the per-knot options to mark
 * @param {import('./lens.js').Lens} lens
 * @param {{ closed?: boolean, taken?: ReadonlyArray<string> }} [layout] the path's closure (whose
 *   neighbours wrap) and the corners other labels use ('above-right', 'below-left')
 */
export function drawOwnValues(ctx, points, rows, lens, layout = {}) {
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
  const screen = (/** @type {{x: number, y: number}} */ p) => ({ x: p.x * z + ox, y: p.y * z + oy });
  ctx.strokeStyle = colour;
  ctx.lineWidth = ringWidth;
  ctx.setLineDash(/** @type {number[]} */ (dash));
  ctx.beginPath();
  points.forEach((p, i) => {
    if (marked[i] === '') return;
    const { x, y } = screen(p);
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
  const corners = CORNERS.filter((c) => !layout.taken?.includes(c.name));
  points.forEach((p, i) => {
    if (marked[i] === '') return;
    const at = screen(p);
    const chords = neighbours(points, i, !!layout.closed).map((q) => [at, screen(q)]);
    const box = labelBox(at, r, ctx.measureText(marked[i]).width, corners, chords);
    ctx.strokeStyle = THEME.background;
    ctx.strokeText(marked[i], box.left, box.top);
    ctx.fillStyle = colour;
    ctx.fillText(marked[i], box.left, box.top);
  });
  ctx.textBaseline = 'alphabetic';
}

/** The label's height on screen, CSS px (the 12 px font with its halo). */
const LABEL_HEIGHT = 14;

/**
 * The first corner whose label box no chord crosses; the first corner when every one is crossed.
 * @param {{x: number, y: number}} at the point, CSS px @param {number} r the ring's radius, CSS px
 * @param {number} width the label's width, CSS px
 * @param {ReadonlyArray<(typeof CORNERS)[number]>} corners in order of preference
 * @param {ReadonlyArray<ReadonlyArray<{x: number, y: number}>>} chords segments, CSS px
 * @returns {{ left: number, top: number }} the box's top-left, CSS px
 */
function labelBox(at, r, width, corners, chords) {
  const boxes = corners.map((c) => {
    const left = c.right ? at.x + r - 2 : at.x - r + 2 - width;
    const top = c.below ? at.y + r - 2 : at.y - r + 2 - LABEL_HEIGHT;
    return { left, top, right: left + width, bottom: top + LABEL_HEIGHT };
  });
  return boxes.find((b) => !chords.some(([a, q]) => segmentMeetsBox(a, q, b))) ?? boxes[0] ?? { left: at.x, top: at.y };
}

/**
 * A point's neighbours along the path (the chords from it run where the curve does, near it).
 * @param {ReadonlyArray<{x: number, y: number}>} points @param {number} i @param {boolean} closed
 */
function neighbours(points, i, closed) {
  const n = points.length;
  const out = [];
  if (i > 0 || (closed && n > 2)) out.push(points[(i - 1 + n) % n]);
  if (i < n - 1 || (closed && n > 2)) out.push(points[(i + 1) % n]);
  return out;
}

/**
 * Whether the segment a–b meets the box (Liang–Barsky clipping).
 * @param {{x: number, y: number}} a @param {{x: number, y: number}} b
 * @param {{ left: number, top: number, right: number, bottom: number }} box
 */
export function segmentMeetsBox(a, b, box) {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  let t0 = 0;
  let t1 = 1;
  for (const [p, q] of [
    [-dx, a.x - box.left],
    [dx, box.right - a.x],
    [-dy, a.y - box.top],
    [dy, box.bottom - a.y],
  ]) {
    if (p === 0) {
      if (q < 0) return false;
      continue;
    }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t);
    else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

/** Two decimals, with a true minus sign. @param {number} v */
const format = (v) => v.toFixed(2).replace('-', '−');
