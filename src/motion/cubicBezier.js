/**
 * A CSS cubic-bezier(x1, y1, x2, y2) easing: the curve from (0, 0) to (1, 1) with control points
 * (x1, y1) and (x2, y2). For an input x it finds the curve parameter s with X(s) = x (to 1e-7 in
 * x, as CSS Easing Level 2 asks) and returns Y(s). Outside [0, 1] the curve is extended along its
 * end tangents, as the spec says.
 *
 * X(s) = 3(1−s)²s·x1 + 3(1−s)s²·x2 + s³ = ((ax·s + bx)·s + cx)·s, with cx = 3x1,
 * bx = 3(x2 − x1) − cx, ax = 1 − cx − bx; Y likewise.
 */

/**
 * @param {number} x1 ∈ [0, 1] @param {number} y1 any finite number
 * @param {number} x2 ∈ [0, 1] @param {number} y2 any finite number
 * @returns {{ at: (x: number) => number, slope: (x: number) => number }} at: output progress at
 *   input progress x; slope: dy/dx there (finite: where X′ vanishes, the end tangent's)
 */
export function cubicBezier(x1, y1, x2, y2) {
  const cx = 3 * x1;
  const bx = 3 * (x2 - x1) - cx;
  const ax = 1 - cx - bx;
  const cy = 3 * y1;
  const by = 3 * (y2 - y1) - cy;
  const ay = 1 - cy - by;
  const X = (/** @type {number} */ s) => ((ax * s + bx) * s + cx) * s;
  const Y = (/** @type {number} */ s) => ((ay * s + by) * s + cy) * s;
  const dX = (/** @type {number} */ s) => (3 * ax * s + 2 * bx) * s + cx;
  const dY = (/** @type {number} */ s) => (3 * ay * s + 2 * by) * s + cy;
  // The tangents at the ends, for inputs outside [0, 1] (and where X′ = 0 at an end).
  const startSlope = x1 > 0 ? y1 / x1 : x2 > 0 ? y2 / x2 : 0;
  const endSlope = x2 < 1 ? (y2 - 1) / (x2 - 1) : x1 < 1 ? (y1 - 1) / (x1 - 1) : 0;

  /**
   * The parameter s ∈ [0, 1] with X(s) = x, to the last bits of s (far inside the spec's 1e-7 in
   * x: where X′ is near 0 — a vertical tangent — a tiny error in x is a large one in y). Newton
   * steps inside a bisection bracket, which X's monotonicity on [0, 1] keeps valid.
   * @param {number} x
   */
  function solve(x) {
    let lo = 0;
    let hi = 1;
    let s = x;
    for (let i = 0; i < 100; i++) {
      const err = X(s) - x;
      if (err === 0) return s;
      if (err > 0) hi = s;
      else lo = s;
      if (hi - lo < 1e-15) break;
      const d = dX(s);
      const next = d > 0 ? s - err / d : NaN;
      s = next > lo && next < hi ? next : (lo + hi) / 2;
    }
    return s;
  }

  return {
    at(x) {
      if (x <= 0) return x < 0 ? startSlope * x : 0;
      if (x >= 1) return x > 1 ? 1 + endSlope * (x - 1) : 1;
      return Y(solve(x));
    },
    slope(x) {
      if (x <= 0) return startSlope;
      if (x >= 1) return endSlope;
      const s = solve(x);
      const d = dX(s);
      return Math.abs(d) > 1e-12 ? dY(s) / d : s < 0.5 ? startSlope : endSlope;
    },
  };
}
