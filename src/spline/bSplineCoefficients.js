import { segmentGeometry } from './geometry.js';
import { segmentCount } from './segmentCount.js';
import { STRIDE } from './stride.js';

/**
 * The uniform cubic B-spline's basis matrix M_B of P(u) = [u³ u² u 1] · M_B · [p_{k−1} p_k
 * p_{k+1} p_{k+2}]ᵀ, row-major: (1/6)·[−1 3 −3 1; 3 −6 3 0; −3 0 3 0; 1 4 1 0]. Its rows are
 * the cubic B-spline basis functions' coefficients; at u = 0 the weights are 1/6, 4/6, 1/6, 0.
 */
// prettier-ignore
export const B_SPLINE_MATRIX = Object.freeze([
  -1 / 6, 3 / 6, -3 / 6, 1 / 6,
  3 / 6, -6 / 6, 3 / 6, 0,
  -3 / 6, 0, 3 / 6, 0,
  1 / 6, 4 / 6, 1 / 6, 0,
]);

const g = new Float64Array(8);

/**
 * Per-segment coefficients of the uniform cubic B-spline on the control points, stored as
 * cardinalCoefficients stores them ([ax, bx, cx, dx, ay, by, cy, dy] per segment): the same four
 * points per segment (the `ends` phantoms and the closed wrap as for the Cardinal), a different
 * matrix. It approximates: the curve passes near the points, not through them, and is C²
 * everywhere. τ, α and a point's own τ do not enter it (the basis has no tension and is uniform).
 * @param {Float64Array} xy control points [x0, y0, …]
 * @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} [out] @param {number} [first] @param {number} [last] @param {number} [base]
 *   as cardinalCoefficients
 * @returns {Float64Array} out (or the new array)
 */
export function bSplineCoefficients(xy, opts, out, first = 0, last = Infinity, base = 0) {
  const n = xy.length >> 1;
  const end = Math.min(last, segmentCount(n, opts.closed) - 1);
  const size = STRIDE * (end - base + 1);
  const c = out && out.length >= size ? out : new Float64Array(size);
  // The matrix in locals, and interior segments read straight from xy (as the Cardinal's
  // uniform loop does): sampling runs through here for every segment of every frame.
  const [m0, m1, m2, m3, m4, m5, m6, , m8, , m10, , m12, m13, m14] = B_SPLINE_MATRIX;
  for (let k = Math.max(0, first); k <= end; k++) {
    let q = xy;
    let i = 2 * (k - 1);
    if (!(k >= 1 && k + 2 < n)) {
      segmentGeometry(xy, k, opts.closed, opts.ends, g);
      q = g;
      i = 0;
    }
    const o = STRIDE * (k - base);
    for (let axis = 0; axis < 2; axis++) {
      const p0 = q[i + axis],
        p1 = q[i + 2 + axis],
        p2 = q[i + 4 + axis],
        p3 = q[i + 6 + axis];
      const at = o + 4 * axis;
      c[at] = m0 * p0 + m1 * p1 + m2 * p2 + m3 * p3;
      c[at + 1] = m4 * p0 + m5 * p1 + m6 * p2;
      c[at + 2] = m8 * p0 + m10 * p2;
      c[at + 3] = m12 * p0 + m13 * p1 + m14 * p2;
    }
  }
  return c;
}
