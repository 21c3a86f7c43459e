import { dxAt, dyAt, segmentGeometry, STRIDE, xAt, yAt } from '../spline/index.js';
import { CHUNK } from './chunk.js';
import { THEME } from './theme.js';

/**
 * The control polygon p₀ → p₁ → … (closed when the curve is).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points @param {boolean} closed
 */
export function drawPolygon(ctx, points, closed) {
  if (points.length < 2) return;
  ctx.strokeStyle = THEME.polygon;
  ctx.lineWidth = 1;
  ctx.setLineDash([4, 4]);
  const n = points.length;
  const edges = closed && n >= 3 ? n : n - 1;
  for (let first = 0; first < edges; first += CHUNK) {
    ctx.beginPath();
    ctx.moveTo(points[first].x, points[first].y);
    for (let i = first + 1; i <= Math.min(edges, first + CHUNK); i++) ctx.lineTo(points[i % n].x, points[i % n].y);
    ctx.stroke();
  }
  ctx.setLineDash([]);
}

/**
 * Tangent vectors at the control points: m_k = P′(0) of each segment (and P′(1) of the last),
 * at full length, so that the picture shows the length s·(p_{k+1} − p_{k−1}) shrink as τ grows.
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/derive.js').Derived} derived
 */
export function drawTangents(ctx, derived) {
  const { coeffs, segments, closed } = derived.spline;
  ctx.strokeStyle = THEME.tangent;
  ctx.fillStyle = THEME.tangent;
  ctx.lineWidth = 1.5;
  for (let k = 0; k < segments; k++) {
    const o = STRIDE * k;
    // P(0) = d and P′(0) = c: the coefficients themselves, exactly (Horner at u = 0 would turn
    // a −0 into +0).
    arrow(ctx, coeffs[o + 3], coeffs[o + 7], coeffs[o + 2], coeffs[o + 6]);
  }
  if (!closed && segments > 0) {
    const o = STRIDE * (segments - 1);
    arrow(ctx, xAt(coeffs, o, 1), yAt(coeffs, o, 1), dxAt(coeffs, o, 1), dyAt(coeffs, o, 1));
  }
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} x @param {number} y @param {number} dx @param {number} dy
 */
function arrow(ctx, x, y, dx, dy) {
  const len = Math.hypot(dx, dy);
  if (!(len > 0.5)) return;
  const ux = dx / len,
    uy = dy / len;
  ctx.beginPath();
  ctx.moveTo(x, y);
  ctx.lineTo(x + dx, y + dy);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x + dx, y + dy);
  const { length: l, halfWidth: w } = THEME.arrowhead;
  ctx.lineTo(x + dx - l * ux + w * uy, y + dy - l * uy - w * ux);
  ctx.lineTo(x + dx - l * ux - w * uy, y + dy - l * uy + w * ux);
  ctx.closePath();
  ctx.fill();
}

/**
 * The Bézier handles b₀b₁ and b₂b₃ of every segment, with the inner control points.
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} b
 */
export function drawHandles(ctx, b) {
  ctx.strokeStyle = THEME.handle;
  ctx.fillStyle = THEME.handle;
  ctx.lineWidth = 1;
  ctx.beginPath();
  for (let i = 0; i < b.length; i += 8) {
    ctx.moveTo(b[i], b[i + 1]);
    ctx.lineTo(b[i + 2], b[i + 3]);
    ctx.moveTo(b[i + 6], b[i + 7]);
    ctx.lineTo(b[i + 4], b[i + 5]);
  }
  ctx.stroke();
  for (let i = 0; i < b.length; i += 8) {
    ctx.fillRect(b[i + 2] - 2.5, b[i + 3] - 2.5, 5, 5);
    ctx.fillRect(b[i + 4] - 2.5, b[i + 5] - 2.5, 5, 5);
  }
}

/**
 * The phantom end points of an open curve: where each is, the end it extends, its name and
 * the side its label reads to.
 * @param {import('../state/derive.js').Derived} derived
 * @returns {{ x: number, y: number, ax: number, ay: number, name: string, side: 'left' | 'right' }[]}
 */
function phantomEnds(derived) {
  const { xy, segments, closed, options } = derived.spline;
  if (closed || segments === 0) return [];
  const g = new Float64Array(8);
  segmentGeometry(xy, 0, false, options.ends, g);
  const start = { x: g[0], y: g[1], ax: g[2], ay: g[3], name: 'p₋₁', side: /** @type {const} */ ('left') };
  segmentGeometry(xy, segments - 1, false, options.ends, g);
  const end = { x: g[6], y: g[7], ax: g[4], ay: g[5], name: `p${subscript(segments + 1)}`, side: /** @type {const} */ ('right') };
  return [start, end];
}

/**
 * The phantom end points p₋₁ and pₙ of an open curve, dashed to the end they extend.
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/derive.js').Derived} derived
 */
export function drawPhantoms(ctx, derived) {
  ctx.strokeStyle = THEME.phantom;
  ctx.lineWidth = 1.5;
  for (const { x, y, ax, ay } of phantomEnds(derived)) {
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(x, y);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.beginPath();
    ctx.arc(x, y, 8, 0, 2 * Math.PI);
    ctx.stroke();
  }
}

/**
 * The phantom points' names, on a halo of the background colour: drawn after the car, so
 * that it never hides them.
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/derive.js').Derived} derived
 * @param {string} [label] text after each name, e.g. "(phantom)"
 */
export function drawPhantomLabels(ctx, derived, label) {
  ctx.font = THEME.font;
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  ctx.strokeStyle = THEME.background;
  ctx.fillStyle = THEME.phantom;
  // The start's label reads to the right of it, the end's to the left, so neither leaves the canvas
  // when the path runs from edge to edge.
  for (const { x, y, name, side } of phantomEnds(derived)) {
    ctx.textAlign = side === 'right' ? 'right' : 'left';
    const text = `${name}${label ? ' ' + label : ''}`;
    const tx = x + (side === 'right' ? -11 : 11);
    ctx.strokeText(text, tx, y - 11);
    ctx.fillText(text, tx, y - 11);
  }
  ctx.textAlign = 'left';
}

/** @param {number} n */
export function subscript(n) {
  return String(n).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]);
}
