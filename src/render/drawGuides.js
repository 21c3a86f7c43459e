import { dxAt, dyAt, segmentGeometry, STRIDE, xAt, yAt } from '../spline/index.js';
import { CHUNK } from './chunk.js';
import { worldPath } from './lens.js';
import { THEME } from './theme.js';

/** @typedef {import('./lens.js').Lens} Lens */

/**
 * The control polygon p₀ → p₁ → … (closed when the curve is).
 * @param {CanvasRenderingContext2D} ctx
 * @param {ReadonlyArray<{x: number, y: number}>} points @param {boolean} closed @param {Lens} lens
 */
export function drawPolygon(ctx, points, closed, lens) {
  if (points.length < 2) return;
  ctx.strokeStyle = THEME.polygon;
  ctx.lineWidth = 1;
  ctx.setLineDash([4, 4]);
  const n = points.length;
  const edges = closed && n >= 3 ? n : n - 1;
  for (let first = 0; first < edges; first += CHUNK) {
    worldPath(ctx, lens, (rx, ry) => {
      ctx.beginPath();
      ctx.moveTo(points[first].x - rx, points[first].y - ry);
      for (let i = first + 1; i <= Math.min(edges, first + CHUNK); i++) ctx.lineTo(points[i % n].x - rx, points[i % n].y - ry);
    });
    ctx.stroke();
  }
  ctx.setLineDash([]);
}

/**
 * Tangent vectors at the control points: m_k = P′(0) of each segment (and P′(1) of the last),
 * at full length, so that the picture shows the length s·(p_{k+1} − p_{k−1}) shrink as τ grows.
 * The vectors are in world units (they scale with the curve); the arrowheads keep their size.
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/derive.js').Derived} derived @param {Lens} lens
 */
export function drawTangents(ctx, derived, lens) {
  const { coeffs, segments, closed } = derived.spline;
  const { zoom: z, ox, oy } = lens;
  ctx.strokeStyle = THEME.tangent;
  ctx.fillStyle = THEME.tangent;
  ctx.lineWidth = 1.5;
  for (let k = 0; k < segments; k++) {
    const o = STRIDE * k;
    // P(0) = d and P′(0) = c: the coefficients themselves, exactly (Horner at u = 0 would turn
    // a −0 into +0).
    arrow(ctx, coeffs[o + 3] * z + ox, coeffs[o + 7] * z + oy, coeffs[o + 2] * z, coeffs[o + 6] * z);
  }
  if (!closed && segments > 0) {
    const o = STRIDE * (segments - 1);
    arrow(ctx, xAt(coeffs, o, 1) * z + ox, yAt(coeffs, o, 1) * z + oy, dxAt(coeffs, o, 1) * z, dyAt(coeffs, o, 1) * z);
  }
}

/**
 * @param {CanvasRenderingContext2D} ctx
 * @param {number} x @param {number} y @param {number} dx @param {number} dy screen px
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
 * @param {CanvasRenderingContext2D} ctx @param {Float64Array} b world units @param {Lens} lens
 */
export function drawHandles(ctx, b, lens) {
  ctx.strokeStyle = THEME.handle;
  ctx.fillStyle = THEME.handle;
  ctx.lineWidth = 1;
  worldPath(ctx, lens, (rx, ry) => {
    ctx.beginPath();
    for (let i = 0; i < b.length; i += 8) {
      ctx.moveTo(b[i] - rx, b[i + 1] - ry);
      ctx.lineTo(b[i + 2] - rx, b[i + 3] - ry);
      ctx.moveTo(b[i + 6] - rx, b[i + 7] - ry);
      ctx.lineTo(b[i + 4] - rx, b[i + 5] - ry);
    }
  });
  ctx.stroke();
  const { zoom: z, ox, oy } = lens;
  for (let i = 0; i < b.length; i += 8) {
    ctx.fillRect(b[i + 2] * z + ox - 2.5, b[i + 3] * z + oy - 2.5, 5, 5);
    ctx.fillRect(b[i + 4] * z + ox - 2.5, b[i + 5] * z + oy - 2.5, 5, 5);
  }
}

/**
 * The phantom end points of an open curve: where each is, the end it extends, its name and
 * the side its label reads to, on the canvas.
 * @param {import('../state/derive.js').Derived} derived @param {Lens} lens
 * @returns {{ x: number, y: number, ax: number, ay: number, name: string, side: 'left' | 'right' }[]} CSS px
 */
function phantomEnds(derived, lens) {
  const { xy, segments, closed, options } = derived.spline;
  if (closed || segments === 0) return [];
  const g = new Float64Array(8);
  const { zoom: z, ox, oy } = lens;
  segmentGeometry(xy, 0, false, options.ends, g);
  const start = {
    x: g[0] * z + ox,
    y: g[1] * z + oy,
    ax: g[2] * z + ox,
    ay: g[3] * z + oy,
    name: 'p₋₁',
    side: /** @type {const} */ ('left'),
  };
  segmentGeometry(xy, segments - 1, false, options.ends, g);
  const name = `p${subscript(segments + 1)}`;
  const end = {
    x: g[6] * z + ox,
    y: g[7] * z + oy,
    ax: g[4] * z + ox,
    ay: g[5] * z + oy,
    name,
    side: /** @type {const} */ ('right'),
  };
  return [start, end];
}

/**
 * The phantom end points p₋₁ and pₙ of an open curve, dashed to the end they extend.
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/derive.js').Derived} derived @param {Lens} lens
 */
export function drawPhantoms(ctx, derived, lens) {
  ctx.strokeStyle = THEME.phantom;
  ctx.lineWidth = 1.5;
  for (const { x, y, ax, ay } of phantomEnds(derived, lens)) {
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
 * @param {string} label text after each name, e.g. "(phantom)"; '' for none @param {Lens} lens
 */
export function drawPhantomLabels(ctx, derived, label, lens) {
  ctx.font = THEME.font;
  ctx.lineJoin = 'round';
  ctx.lineWidth = 3;
  ctx.strokeStyle = THEME.background;
  ctx.fillStyle = THEME.phantom;
  // The start's label reads to the right of it, the end's to the left, so neither leaves the canvas
  // when the path runs from edge to edge.
  for (const { x, y, name, side } of phantomEnds(derived, lens)) {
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
