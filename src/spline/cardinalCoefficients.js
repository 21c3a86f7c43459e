import { cardinalMatrix } from './cardinalMatrix.js';
import { segmentGeometry } from './geometry.js';
import { NO_KNOTS } from './readPoints.js';
import { segmentCount } from './segmentCount.js';
import { STRIDE } from './stride.js';

const g = new Float64Array(8);

/**
 * Per-segment polynomial coefficients of P(u) = a·u³ + b·u² + c·u + d, u ∈ [0, 1], for x and y,
 * stored as [ax, bx, cx, dx, ay, by, cy, dy] per segment.
 *
 * Uniform (α = 0): [a b c d]ᵀ = M_C · G, literally the lab's matrix product (cardinalMatrix).
 * Non-uniform (α > 0): the Catmull-Rom tangents of Yuksel, Schaefer & Keyser (2011) on knots
 * t_{i+1} − t_i = |p_{i+1} − p_i|^α, re-expressed per unit u and scaled by (1 − τ), then the
 * Hermite form. With α = 0 every knot interval is 1 and those tangents reduce to s·(p_{k+1} − p_{k−1}),
 * so both branches describe the same curve there; the uniform branch is kept as the lab wrote it.
 *
 * A point's own τ_k (knots.tension, NaN where it has none) replaces τ at that knot: the segment
 * from p_k to p_{k+1} then has two tensions, one per end, and its matrix is
 * cardinalMatrix(τ_k, τ_{k+1}); with every τ_k = τ that is M_C, number for number.
 *
 * @param {Float64Array} xy control points [x0, y0, …]
 * @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} [out] receives STRIDE·segmentCount numbers; allocated when absent or short
 * @param {number} [first] first segment to compute (default 0)
 * @param {number} [last] last segment to compute, inclusive (default the last one)
 * @param {number} [base] segment stored at offset 0 of out (default 0): lets a caller compute
 *   a block of segments into a small buffer that stays in cache
 * @param {import('./readPoints.js').Knots} [knots] per-knot values
 * @returns {Float64Array} out (or the new array)
 */
export function cardinalCoefficients(xy, opts, out, first = 0, last = Infinity, base = 0, knots = NO_KNOTS) {
  const n = xy.length >> 1;
  const end = Math.min(last, segmentCount(n, opts.closed) - 1);
  const size = STRIDE * (end - base + 1);
  const c = out && out.length >= size ? out : new Float64Array(size);
  const start = Math.max(0, first);
  const { alpha, closed, ends, tension } = opts;
  const own = knots.tension;
  if (alpha === 0 && own === null) {
    uniform(xy, opts, c, start, end, base);
    return c;
  }
  // Only segments that meet a point with its own τ need a matrix of their own.
  const global = alpha === 0 ? cardinalMatrix(tension) : mk;
  for (let k = start; k <= end; k++) {
    segmentGeometry(xy, k, closed, ends, g);
    // The segment's two ends: knots k and k + 1 (wrapping to 0 on a closed curve).
    const t0 = own === null ? tension : knotTension(own, k, tension);
    const t1 = own === null ? tension : knotTension(own, (k + 1) % n, tension);
    if (alpha !== 0) nonUniform(g, t0, t1, alpha, c, STRIDE * (k - base));
    else multiply(t0 === tension && t1 === tension ? global : cardinalMatrix(t0, t1, mk), g, c, STRIDE * (k - base));
  }
  return c;
}

const mk = new Array(16).fill(0);

/**
 * τ at knot i: the point's own, or the global one where it has none (NaN).
 * @param {Float64Array} own @param {number} i @param {number} tension
 */
function knotTension(own, i, tension) {
  const v = own[i];
  return v === v ? v : tension;
}

/**
 * The lab's uniform case, one matrix for every segment.
 * @param {Float64Array} xy @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} c @param {number} start @param {number} end @param {number} base
 */
function uniform(xy, opts, c, start, end, base) {
  const n = xy.length >> 1;
  const { closed, ends } = opts;
  // The matrix entries in locals, row by row: the hot path of sampling runs through here.
  const [m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15] = cardinalMatrix(opts.tension);
  for (let k = start; k <= end; k++) {
    const o = STRIDE * (k - base);
    let x0, y0, x1, y1, x2, y2, x3, y3;
    if (k >= 1 && k + 2 < n) {
      // Interior segment: G is four consecutive points, no phantom, no wrap-around.
      const i = 2 * (k - 1);
      x0 = xy[i];
      y0 = xy[i + 1];
      x1 = xy[i + 2];
      y1 = xy[i + 3];
      x2 = xy[i + 4];
      y2 = xy[i + 5];
      x3 = xy[i + 6];
      y3 = xy[i + 7];
    } else {
      segmentGeometry(xy, k, closed, ends, g);
      x0 = g[0];
      y0 = g[1];
      x1 = g[2];
      y1 = g[3];
      x2 = g[4];
      y2 = g[5];
      x3 = g[6];
      y3 = g[7];
    }
    // [a b c d]ᵀ = M_C · G, one coordinate at a time
    c[o] = m0 * x0 + m1 * x1 + m2 * x2 + m3 * x3;
    c[o + 1] = m4 * x0 + m5 * x1 + m6 * x2 + m7 * x3;
    c[o + 2] = m8 * x0 + m9 * x1 + m10 * x2 + m11 * x3;
    c[o + 3] = m12 * x0 + m13 * x1 + m14 * x2 + m15 * x3;
    c[o + 4] = m0 * y0 + m1 * y1 + m2 * y2 + m3 * y3;
    c[o + 5] = m4 * y0 + m5 * y1 + m6 * y2 + m7 * y3;
    c[o + 6] = m8 * y0 + m9 * y1 + m10 * y2 + m11 * y3;
    c[o + 7] = m12 * y0 + m13 * y1 + m14 * y2 + m15 * y3;
  }
}

/**
 * [a b c d]ᵀ = M · G for x and y, in the same order of operations as the uniform loop, so
 * that equal tensions give equal numbers.
 * @param {number[]} m 16 entries, row-major @param {Float64Array} g @param {Float64Array} c @param {number} o
 */
function multiply(m, g, c, o) {
  for (let axis = 0; axis < 2; axis++) {
    const p0 = g[axis],
      p1 = g[2 + axis],
      p2 = g[4 + axis],
      p3 = g[6 + axis];
    for (let r = 0; r < 4; r++) {
      c[o + 4 * axis + r] = m[4 * r] * p0 + m[4 * r + 1] * p1 + m[4 * r + 2] * p2 + m[4 * r + 3] * p3;
    }
  }
}

/**
 * @param {Float64Array} g @param {number} t0 τ at the segment's start @param {number} t1 τ at its end
 * @param {number} alpha @param {Float64Array} c @param {number} o
 */
function nonUniform(g, t0, t1, alpha, c, o) {
  const dt0 = knotInterval(g[0], g[1], g[2], g[3], alpha);
  const dt1 = knotInterval(g[2], g[3], g[4], g[5], alpha);
  const dt2 = knotInterval(g[4], g[5], g[6], g[7], alpha);
  const k0 = 1 - t0;
  const k1 = 1 - t1;
  for (let axis = 0; axis < 2; axis++) {
    const p0 = g[axis],
      p1 = g[2 + axis],
      p2 = g[4 + axis],
      p3 = g[6 + axis];
    // Tangents w.r.t. the knot parameter, times the segment's interval dt1 to make them per unit u.
    // A zero interval means coincident points; its difference quotient is taken as 0 (0/0 → 0).
    const m1 = k0 * dt1 * (q(p1 - p0, dt0) - q(p2 - p0, dt0 + dt1) + q(p2 - p1, dt1));
    const m2 = k1 * dt1 * (q(p2 - p1, dt1) - q(p3 - p1, dt1 + dt2) + q(p3 - p2, dt2));
    const base = o + 4 * axis;
    c[base] = 2 * p1 - 2 * p2 + m1 + m2;
    c[base + 1] = -3 * p1 + 3 * p2 - 2 * m1 - m2;
    c[base + 2] = m1;
    c[base + 3] = p1;
  }
}

/** @param {number} n @param {number} d */
function q(n, d) {
  return d > 0 ? n / d : 0;
}

/** |p_b − p_a|^α @param {number} ax @param {number} ay @param {number} bx @param {number} by @param {number} alpha */
function knotInterval(ax, ay, bx, by, alpha) {
  const d = Math.hypot(bx - ax, by - ay);
  return alpha === 0.5 ? Math.sqrt(d) : Math.pow(d, alpha);
}
