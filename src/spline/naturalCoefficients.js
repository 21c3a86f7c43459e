import { isClosed, segmentCount } from './segmentCount.js';
import { STRIDE } from './stride.js';

/**
 * Per-segment coefficients of the natural cubic spline through the points, uniform in the
 * parameter (each segment u ∈ [0, 1]), stored as cardinalCoefficients stores them. It is C²: the
 * second derivatives M_i at the points solve M_{i−1} + 4 M_i + M_{i+1} = 6 (p_{i−1} − 2 p_i + p_{i+1}),
 * with M = 0 at the two ends (open; `ends` does not enter it) or round the loop (closed, a cyclic
 * system). Then segment k is a = (M_{k+1} − M_k)/6, b = M_k/2, c = p_{k+1} − p_k − (2 M_k + M_{k+1})/6,
 * d = p_k. Global: every point moves every segment, so each call solves the whole system, O(n);
 * the callers that compute segments a few at a time ask for all of them at once (family.global).
 * τ, α and a point's own τ do not enter it.
 * @param {Float64Array} xy control points [x0, y0, …]
 * @param {import('./resolveOptions.js').ResolvedOptions} opts
 * @param {Float64Array} [out] @param {number} [first] @param {number} [last] @param {number} [base]
 *   as cardinalCoefficients
 * @returns {Float64Array} out (or the new array)
 */
export function naturalCoefficients(xy, opts, out, first = 0, last = Infinity, base = 0) {
  const n = xy.length >> 1;
  const closed = isClosed(n, opts.closed);
  const end = Math.min(last, segmentCount(n, opts.closed) - 1);
  const size = STRIDE * (end - base + 1);
  const c = out && out.length >= size ? out : new Float64Array(size);
  if (end < 0) return c;
  // Into a buffer kept between calls: a drag solves the whole system on every move.
  if (scratch.second.length < 2 * n) scratch.second = new Float64Array(2 * n);
  const second = solveInto(scratch.second, xy, n, closed);
  for (let k = Math.max(0, first); k <= end; k++) {
    const j = (k + 1) % n;
    const o = STRIDE * (k - base);
    for (let axis = 0; axis < 2; axis++) {
      const p0 = xy[2 * k + axis],
        p1 = xy[2 * j + axis];
      const m0 = second[2 * k + axis],
        m1 = second[2 * j + axis];
      c[o + 4 * axis] = (m1 - m0) / 6;
      c[o + 4 * axis + 1] = m0 / 2;
      c[o + 4 * axis + 2] = p1 - p0 - (2 * m0 + m1) / 6;
      c[o + 4 * axis + 3] = p0;
    }
  }
  return c;
}

/**
 * The second derivatives at the points, [Mx0, My0, …]: zero at the ends of an open curve; by
 * the Thomas algorithm (open) or Sherman–Morrison over it (closed, the corners of the cyclic
 * matrix as a rank-one correction).
 * @param {Float64Array} xy @param {number} n points @param {boolean} closed
 * @returns {Float64Array}
 */
export function secondDerivatives(xy, n, closed) {
  return solveInto(new Float64Array(2 * n), xy, n, closed);
}

/** Buffers reused from call to call (the core is single-threaded): the M_i and the solver's rows. */
const scratch = { second: new Float64Array(0), cp: new Float64Array(0), dp: new Float64Array(0), z: new Float64Array(0) };

/**
 * secondDerivatives into `out` (its first 2n numbers; the rest is left alone).
 * @param {Float64Array} out @param {Float64Array} xy @param {number} n @param {boolean} closed
 * @returns {Float64Array} out
 */
function solveInto(out, xy, n, closed) {
  out.fill(0, 0, 2 * n);
  const rhs = (/** @type {number} */ i, /** @type {number} */ axis) =>
    6 * (xy[2 * ((i - 1 + n) % n) + axis] - 2 * xy[2 * i + axis] + xy[2 * ((i + 1) % n) + axis]);
  if (scratch.cp.length < n) {
    scratch.cp = new Float64Array(n);
    scratch.dp = new Float64Array(n);
    scratch.z = new Float64Array(n);
  }
  if (!closed) {
    if (n < 3) return out;
    // Unknowns M_1 … M_{n−2}: the tridiagonal system with 4 on the diagonal and 1 beside it.
    const m = n - 2;
    for (let axis = 0; axis < 2; axis++) {
      const x = thomas(m, (i) => rhs(i + 1, axis), 4);
      for (let i = 0; i < m; i++) out[2 * (i + 1) + axis] = x[i];
    }
    return out;
  }
  // Cyclic: A = T + u vᵀ with u = (γ, 0, …, 0, 1), v = (1, 0, …, 0, 1/γ), γ = −4, T the
  // tridiagonal matrix with its first and last diagonal entries changed to 4 − γ and 4 − 1/γ.
  const gamma = -4;
  // z is kept apart: the next solve reuses the rows thomas works in.
  const z = scratch.z;
  z.set(thomasEnds(n, (i) => (i === 0 ? gamma : i === n - 1 ? 1 : 0), gamma).subarray(0, n));
  for (let axis = 0; axis < 2; axis++) {
    const y = thomasEnds(n, (i) => rhs(i, axis), gamma);
    const factor = (y[0] + y[n - 1] / gamma) / (1 + z[0] + z[n - 1] / gamma);
    for (let i = 0; i < n; i++) out[2 * i + axis] = y[i] - factor * z[i];
  }
  return out;
}

/**
 * Solves the m × m tridiagonal system with `diagonal` on the diagonal, 1 beside it, and
 * right-hand side d(i) (the Thomas algorithm; the matrix is diagonally dominant, so no pivoting).
 * @param {number} m @param {(i: number) => number} d @param {number} diagonal
 * @param {number} [first] the first diagonal entry (default `diagonal`) @param {number} [lastEntry] the last
 * @returns {Float64Array} the solution in its first m numbers (the scratch row: read it before the next solve)
 */
function thomas(m, d, diagonal, first = diagonal, lastEntry = diagonal) {
  const { cp, dp } = scratch;
  for (let i = 0; i < m; i++) {
    const b = i === 0 ? first : i === m - 1 ? lastEntry : diagonal;
    const denominator = b - (i > 0 ? cp[i - 1] : 0);
    cp[i] = 1 / denominator;
    dp[i] = (d(i) - (i > 0 ? dp[i - 1] : 0)) / denominator;
  }
  for (let i = m - 2; i >= 0; i--) dp[i] -= cp[i] * dp[i + 1];
  return dp;
}

/** thomas on the cyclic system's T (its corner entries moved onto the diagonal). @param {number} n @param {(i: number) => number} d @param {number} gamma */
function thomasEnds(n, d, gamma) {
  return thomas(n, d, 4, 4 - gamma, 4 - 1 / gamma);
}
