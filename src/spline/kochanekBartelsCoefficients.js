import { cardinalCoefficients } from './cardinalCoefficients.js';
import { segmentGeometry } from './geometry.js';
import { NO_KNOTS } from './readPoints.js';
import { segmentCount } from './segmentCount.js';
import { STRIDE } from './stride.js';

const g = new Float64Array(8);

/**
 * Per-segment coefficients of the Kochanek–Bartels spline (1984), stored as cardinalCoefficients
 * stores them. Each knot k has a tension t, a continuity c and a bias b (its own, from `knots`,
 * or the options' where it has none; t ∈ [0, 1] and c, b ∈ [−1, 1] in the editor), and two tangents, with
 * Δ₋ = p_k − p_{k−1} and Δ₊ = p_{k+1} − p_k:
 *   outgoing (the start of segment k):  (1−t)(1+b)(1+c)/2 · Δ₋ + (1−t)(1−b)(1−c)/2 · Δ₊
 *   incoming (the end of segment k−1):  (1−t)(1+b)(1−c)/2 · Δ₋ + (1−t)(1−b)(1+c)/2 · Δ₊
 * then the Hermite form of each segment. c ≠ 0 makes the two tangents differ (c = −1: a corner,
 * each tangent along its own chord); b leans both towards Δ₋ (b > 0) or Δ₊ (b < 0). With c = b = 0
 * both are (1−t)/2 · (p_{k+1} − p_{k−1}), the Cardinal tangent with τ = t: when no c or b is set
 * anywhere that case is the Cardinal's own code, so its samples are the Cardinal's number for
 * number; so is every segment with c = b = 0 at both its ends. The ends' phantoms
 * and the closed wrap are the Cardinal's; the parametrization is uniform (α does not enter).
 * @param {Float64Array} xy control points [x0, y0, …]
 * @param {import('./resolveOptions.js').ResolvedOptions} opts tension, continuity, bias, closed, ends
 * @param {Float64Array} [out] @param {number} [first] @param {number} [last] @param {number} [base]
 *   as cardinalCoefficients
 * @param {import('./readPoints.js').Knots} [knots] the points' own tension, continuity, bias
 * @returns {Float64Array} out (or the new array)
 */
export function kochanekBartelsCoefficients(xy, opts, out, first = 0, last = Infinity, base = 0, knots = NO_KNOTS) {
  const uniform = opts.alpha === 0 ? opts : { ...opts, alpha: 0 };
  if (opts.continuity === 0 && opts.bias === 0 && knots.continuity === null && knots.bias === null) {
    return cardinalCoefficients(xy, uniform, out, first, last, base, knots);
  }
  const n = xy.length >> 1;
  const end = Math.min(last, segmentCount(n, opts.closed) - 1);
  const size = STRIDE * (end - base + 1);
  const c = out && out.length >= size ? out : new Float64Array(size);
  for (let k = Math.max(0, first); k <= end; k++) {
    segmentGeometry(xy, k, opts.closed, opts.ends, g);
    const j = (k + 1) % n;
    const t0 = 1 - own(knots.tension, k, opts.tension);
    const c0 = own(knots.continuity, k, opts.continuity);
    const b0 = own(knots.bias, k, opts.bias);
    const t1 = 1 - own(knots.tension, j, opts.tension);
    const c1 = own(knots.continuity, j, opts.continuity);
    const b1 = own(knots.bias, j, opts.bias);
    // c = b = 0 at both ends: the Cardinal's own numbers for this segment, so that whether a far
    // point has a c of its own never changes this segment by a rounding (local updates equal rebuilds).
    if (c0 === 0 && b0 === 0 && c1 === 0 && b1 === 0) {
      cardinalCoefficients(xy, uniform, c, k, k, base, knots);
      continue;
    }
    // The weights of Δ₋ and Δ₊ in the start's outgoing and the end's incoming tangent.
    const outBefore = (t0 * (1 + b0) * (1 + c0)) / 2;
    const outAfter = (t0 * (1 - b0) * (1 - c0)) / 2;
    const inBefore = (t1 * (1 + b1) * (1 - c1)) / 2;
    const inAfter = (t1 * (1 - b1) * (1 + c1)) / 2;
    const o = STRIDE * (k - base);
    for (let axis = 0; axis < 2; axis++) {
      const p0 = g[axis],
        p1 = g[2 + axis],
        p2 = g[4 + axis],
        p3 = g[6 + axis];
      const m1 = outBefore * (p1 - p0) + outAfter * (p2 - p1);
      const m2 = inBefore * (p2 - p1) + inAfter * (p3 - p2);
      const at = o + 4 * axis;
      c[at] = 2 * p1 - 2 * p2 + m1 + m2;
      c[at + 1] = -3 * p1 + 3 * p2 - 2 * m1 - m2;
      c[at + 2] = m1;
      c[at + 3] = p1;
    }
  }
  return c;
}

/**
 * A knot's own value, or the option's where it has none (NaN) or no knot has one (null).
 * @param {Float64Array | null} values @param {number} i @param {number} fallback
 */
function own(values, i, fallback) {
  if (values === null) return fallback;
  const v = values[i];
  return v === v ? v : fallback;
}
