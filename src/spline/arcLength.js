import { speedAt } from './evaluate.js';

// 5-point Gauss–Legendre on [−1, 1]: exact for polynomials of degree ≤ 9.
const NODES = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const WEIGHTS = [0.5688888888888889, 0.47862867049936647, 0.47862867049936647, 0.23692688505618908, 0.23692688505618908];

// Deep enough to resolve a cusp's kink to ~1e-9 of the piece; bounded so that no input,
// however degenerate, can make the recursion explode (2^depth pieces at worst).
const MAX_DEPTH = 16;
// Two sums closer than this are equal as far as doubles can tell; asking for more never ends.
const ROUNDING = 1e-14;

/**
 * ∫ₐᵇ |P′(u)| du on one segment by 5-point Gauss–Legendre: the arc length of that piece.
 * @param {Float64Array} coeffs @param {number} o segment offset (STRIDE·k)
 * @param {number} a @param {number} b 0 ≤ a ≤ b ≤ 1
 */
export function gaussLength(coeffs, o, a, b) {
  const h = (b - a) / 2;
  const mid = (a + b) / 2;
  let sum = 0;
  for (let i = 0; i < 5; i++) sum += WEIGHTS[i] * speedAt(coeffs, o, mid + h * NODES[i]);
  return sum * h;
}

/**
 * Adaptive Gauss–Legendre arc length: splits [a, b] until the two halves agree with the whole
 * to `tol` (absolute). The speed √(x′² + y′²) is smooth except near cusps, where it has a kink;
 * only there does the recursion go deep.
 * @param {Float64Array} coeffs @param {number} o segment offset
 * @param {number} a @param {number} b 0 ≤ a ≤ b ≤ 1
 * @param {number} tol absolute tolerance, in the points' units
 * @param {number} [whole] gaussLength(coeffs, o, a, b) when the caller has it already
 * @returns {number} arc length
 */
export function adaptiveLength(coeffs, o, a, b, tol, whole = gaussLength(coeffs, o, a, b)) {
  return refine(coeffs, o, a, b, whole, tol, 0);
}

/**
 * @param {Float64Array} coeffs @param {number} o @param {number} a @param {number} b
 * @param {number} whole @param {number} tol @param {number} depth
 * @returns {number}
 */
function refine(coeffs, o, a, b, whole, tol, depth) {
  const m = (a + b) / 2;
  const left = gaussLength(coeffs, o, a, m);
  const right = gaussLength(coeffs, o, m, b);
  const both = left + right;
  if (depth >= MAX_DEPTH || Math.abs(both - whole) <= Math.max(tol, ROUNDING * both)) return both;
  return refine(coeffs, o, a, m, left, tol / 2, depth + 1) + refine(coeffs, o, m, b, right, tol / 2, depth + 1);
}

/**
 * Bernstein ellipses around a piece [m − h, m + h] (semi-axes h·(ρ + 1/ρ)/2 and h·(ρ − 1/ρ)/2),
 * as the reciprocals of their squared semi-axes. A singularity of the speed outside the ellipse
 * of ρ bounds the 5-point rule's error by about ρ⁻¹⁰ of the piece (NEAR, ρ = 3: ~2e-5 at worst,
 * and far less on the pieces of a real curve), and a 6-point interpolation's by about ρ⁻⁶ (FAR, ρ = 4).
 */
const ellipse = (/** @type {number} */ rho) => {
  const a = (rho + 1 / rho) / 2;
  const b = (rho - 1 / rho) / 2;
  return { ia: 1 / (a * a), ib: 1 / (b * b) };
};
const NEAR = ellipse(3);
const FAR = ellipse(4);
/** Pieces shorter than this (u units) are summed as they are: even at an exact cusp the error is nil. */
const SHORTEST = 1e-9;
/** At most this many halvings: only two roots at one place (where the speed is smooth again) go deep. */
const MAX_SPLITS = 40;

/**
 * Whether root k of speedRoots lies inside the ellipse `e` around [a, b].
 * @param {Float64Array} roots @param {number} k @param {number} m @param {number} h2
 * @param {{ ia: number, ib: number }} e
 */
const inside = (roots, k, m, h2, e) => {
  const dx = roots[2 * k] - m;
  const dy = roots[2 * k + 1];
  if (!(dx * dx * e.ia + dy * dy * e.ib < h2)) return false;
  // A root beside the piece and (nearly) on the axis: the speed's factor √((u − r)² + w²) is
  // |u − r| there, straight, give or take w² (a straight line's ends, a reversal just outside).
  const gap = Math.abs(dx) - Math.sqrt(h2);
  return !(gap > 0 && dy * dy < 1e-9 * gap * gap);
};

/**
 * Whether one 5-point Gauss–Legendre rule measures [a, b] of a segment: no root of its speed
 * (speedRoots) comes near the piece.
 * @param {Float64Array} roots speedRoots' out @param {number} count its answer
 * @param {number} a @param {number} b 0 ≤ a < b ≤ 1
 */
export function smoothOn(roots, count, a, b) {
  const m = (a + b) / 2;
  const h = (b - a) / 2;
  for (let k = 0; k < count; k++) if (inside(roots, k, m, h * h, NEAR)) return false;
  return true;
}

/**
 * ∫ₐᵇ |P′(u)| du on one segment, accurate near cusps without searching for them: the roots of
 * P′ (speedRoots) say where the speed has a kink. A piece no root comes near gets one 5-point
 * Gauss–Legendre rule; a piece with one root near and the other far gets the product rule
 * (productLength), exact in the kink's factor; a piece with both near is halved. Relative
 * error per piece: 5.7e-7 at worst over the 400 000 quarters of 100 000 uniform random points,
 * where most segments have a cusp or a loop (1.8e-11 over their total); 2.2e-6 in a search of
 * the worst case, the other root just outside the ρ = 4 ellipse (the refinement before had 2.4e-6).
 * @param {Float64Array} coeffs @param {number} o segment offset
 * @param {number} a @param {number} b 0 ≤ a ≤ b ≤ 1
 * @param {Float64Array} roots speedRoots(coeffs, o, roots)'s out @param {number} count its answer
 * @returns {number} arc length
 */
export function partLength(coeffs, o, a, b, roots, count) {
  const m = (a + b) / 2;
  const h = (b - a) / 2;
  // (The product rule's 1/h⁵ overflows on pieces shorter than ~1e-62; they are nil anyway.)
  if (h < SHORTEST) return gaussLength(coeffs, o, a, b);
  const h2 = h * h;
  const near = nearRoot(roots, count, m, h2);
  if (near === NONE) return gaussLength(coeffs, o, a, b);
  if (near !== BOTH) {
    const other = count === 2 ? 1 - near : -1;
    if (other < 0 || !inside(roots, other, m, h2, FAR)) {
      // Written to a slot, not returned: a double returned from a call that is not inlined is
      // boxed, and the boxes of 100 000 segments cost a collection.
      productLength(a, b, roots, near, other);
      return scratch.sum[0];
    }
  }
  return split(coeffs, o, a, b, roots, count, 0);
}

/** nearRoot's answers besides a root's index. */
const NONE = -1;
const BOTH = 2;

/**
 * Which root of speedRoots is near the piece m ± h: its index (0 or 1), NONE or BOTH.
 * @param {Float64Array} roots @param {number} count @param {number} m @param {number} h2 h²
 */
function nearRoot(roots, count, m, h2) {
  const first = count > 0 && inside(roots, 0, m, h2, NEAR);
  const second = count > 1 && inside(roots, 1, m, h2, NEAR);
  if (first && second) return BOTH;
  return first ? 0 : second ? 1 : NONE;
}

/**
 * Both roots near [a, b]: its halves, each measured as partLength does.
 * @param {Float64Array} coeffs @param {number} o @param {number} a @param {number} b
 * @param {Float64Array} roots @param {number} count @param {number} depth
 * @returns {number}
 */
function split(coeffs, o, a, b, roots, count, depth) {
  const m = (a + b) / 2;
  const h = (b - a) / 2;
  if (h < SHORTEST || depth >= MAX_SPLITS) return gaussLength(coeffs, o, a, b);
  let sum = 0;
  for (const [x, y] of [
    [a, m],
    [m, b],
  ]) {
    const c = (x + y) / 2;
    const g2 = ((y - x) / 2) ** 2;
    const near = nearRoot(roots, count, c, g2);
    if (near === NONE) sum += gaussLength(coeffs, o, x, y);
    else if (near !== BOTH && (count < 2 || !inside(roots, 1 - near, c, g2, FAR))) {
      productLength(x, y, roots, near, count === 2 ? 1 - near : -1);
      sum += scratch.sum[0];
    } else sum += split(coeffs, o, x, y, roots, count, depth + 1);
  }
  return sum;
}

/** The product rule's nodes: 6 Chebyshev points on [−1, 1]. */
const CHEBYSHEV = Float64Array.from({ length: 6 }, (_, i) => Math.cos(((2 * i + 1) * Math.PI) / 12));
/**
 * The monomial coefficients of the polynomial through 6 values at CHEBYSHEV, folded for the
 * nodes' symmetry (ξ₅₋ᵢ = −ξᵢ): row k's three numbers weigh the sums gᵢ + g₅₋ᵢ (k even) or the
 * differences gᵢ − g₅₋ᵢ (k odd), i = 0, 1, 2.
 */
const INTERPOLATE = foldSymmetric(inverseVandermonde(CHEBYSHEV));
const scratch = { g: new Float64Array(6), moments: new Float64Array(6), sum: new Float64Array(1) };

/**
 * ∫ₐᵇ √((u − r)² + w²) · g(u) du for the near root (r, w) and g = lead · √((u − r₂)² + w₂²) (the
 * other root, smooth here) or lead: g is interpolated by a degree-5 polynomial and each of its
 * powers integrated against the kink exactly (moments in closed form), so the kink costs nothing
 * however sharp it is.
 * @param {number} a @param {number} b @param {Float64Array} roots speedRoots' out (lead at 4)
 * @param {number} near the root whose factor is integrated exactly @param {number} other the other, or −1
 * @returns {void} the length, in scratch.sum[0]
 */
function productLength(a, b, roots, near, other) {
  const { g, moments } = scratch;
  const r = roots[2 * near];
  const w = roots[2 * near + 1];
  const lead = roots[4];
  const m = (a + b) / 2;
  const h = (b - a) / 2;
  const r2 = other < 0 ? 0 : roots[2 * other];
  const w2 = other < 0 ? 0 : roots[2 * other + 1];
  for (let i = 0; i < 6; i++) {
    const e = m + h * CHEBYSHEV[i] - r2;
    g[i] = other < 0 ? lead : lead * Math.sqrt(e * e + w2 * w2);
  }
  // q(ξ) = Σ q_k ξ^k through the values (the nodes are symmetric: even powers read the sums of
  // mirrored values, odd ones their differences), then p(x) = q((x − d)/h) in x = u − r,
  // d = m − r, by Horner's rule from the highest power: p ← p·(x − d) + q_k / h^k.
  const s0 = g[0] + g[5];
  const s1 = g[1] + g[4];
  const s2 = g[2] + g[3];
  const t0 = g[0] - g[5];
  const t1 = g[1] - g[4];
  const t2 = g[2] - g[3];
  const E = INTERPOLATE;
  const d = m - r;
  const ih = 1 / h;
  const ih2 = ih * ih;
  const q5 = (E[30] * t0 + E[31] * t1 + E[32] * t2) * ih2 * ih2 * ih;
  const q4 = (E[24] * s0 + E[25] * s1 + E[26] * s2) * ih2 * ih2;
  const q3 = (E[18] * t0 + E[19] * t1 + E[20] * t2) * ih2 * ih;
  const q2 = (E[12] * s0 + E[13] * s1 + E[14] * s2) * ih2;
  const q1 = (E[6] * t0 + E[7] * t1 + E[8] * t2) * ih;
  const q0 = E[0] * s0 + E[1] * s1 + E[2] * s2;
  // Taylor shift by −d (Ruffini–Horner, pass i lowering p₄ … pᵢ): the coefficients of
  // q₅(x − d)⁵ + … + q₀ in powers of x.
  const p5 = q5;
  let p4 = q4 - d * p5;
  let p3 = q3 - d * p4;
  let p2 = q2 - d * p3;
  let p1 = q1 - d * p2;
  let p0 = q0 - d * p1;
  p4 -= d * p5;
  p3 -= d * p4;
  p2 -= d * p3;
  p1 -= d * p2;
  p4 -= d * p5;
  p3 -= d * p4;
  p2 -= d * p3;
  p4 -= d * p5;
  p3 -= d * p4;
  p4 -= d * p5;
  kinkMoments(a - r, b - r, w, moments);
  scratch.sum[0] = p0 * moments[0] + p1 * moments[1] + p2 * moments[2] + p3 * moments[3] + p4 * moments[4] + p5 * moments[5];
}

/**
 * ∫ x^k √(x² + w²) dx over [xa, xb] for k = 0…5, in closed form (by parts: each from the one two
 * below). For x < 0 the logarithm's argument x + √(x² + w²) is written w² / (√(x² + w²) − x),
 * which does not cancel.
 * @param {number} xa @param {number} xb @param {number} w ≥ 0 @param {Float64Array} out 6 moments
 */
function kinkMoments(xa, xb, w, out) {
  const w2 = w * w;
  const sa = Math.sqrt(xa * xa + w2);
  const sb = Math.sqrt(xb * xb + w2);
  let log = 0;
  if (w2 > 0) {
    const ta = xa >= 0 ? xa + sa : w2 / (sa - xa);
    const tb = xb >= 0 ? xb + sb : w2 / (sb - xb);
    // They vanish only when w² is near the smallest double, where the term is nil anyway; their
    // ratio overflows a little above it.
    const ratio = tb / ta;
    if (ta > 0 && tb > 0) log = w2 * (ratio < Infinity ? Math.log(ratio) : Math.log(tb) - Math.log(ta));
  }
  out[0] = 0.5 * (xb * sb - xa * sa + log);
  const ca = sa * sa * sa;
  const cb = sb * sb * sb;
  out[1] = (cb - ca) / 3;
  let pa = 1;
  let pb = 1;
  for (let k = 2; k < 6; k++) {
    pa *= xa;
    pb *= xb;
    out[k] = (pb * cb - pa * ca) / (k + 2) - (((k - 1) * w2) / (k + 2)) * out[k - 2];
  }
}

/**
 * For symmetric nodes, V⁻¹[k][i] = ±V⁻¹[k][5 − i] (+ for even k, − for odd): keeps i = 0…2,
 * rows laid out 6 apart as before.
 * @param {Float64Array} inverse 6 × 6 @returns {Float64Array}
 */
function foldSymmetric(inverse) {
  const out = new Float64Array(36);
  for (let k = 0; k < 6; k++) for (let i = 0; i < 3; i++) out[6 * k + i] = inverse[6 * k + i];
  return out;
}

/**
 * The inverse of the Vandermonde matrix of `nodes`, row k giving the coefficient of ξ^k.
 * @param {Float64Array} nodes distinct @returns {Float64Array} n × n, row-major
 */
function inverseVandermonde(nodes) {
  const n = nodes.length;
  // Gauss–Jordan on [V | I], V[i][k] = nodes[i]^k.
  const a = Array.from({ length: n }, (_, i) => [
    ...Array.from({ length: n }, (_, k) => nodes[i] ** k),
    ...Array.from({ length: n }, (_, k) => (k === i ? 1 : 0)),
  ]);
  for (let c = 0; c < n; c++) {
    let pivot = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(a[r][c]) > Math.abs(a[pivot][c])) pivot = r;
    [a[c], a[pivot]] = [a[pivot], a[c]];
    const inv = 1 / a[c][c];
    for (let k = 0; k < 2 * n; k++) a[c][k] *= inv;
    for (let r = 0; r < n; r++) {
      if (r === c) continue;
      const f = a[r][c];
      for (let k = 0; k < 2 * n; k++) a[r][k] -= f * a[c][k];
    }
  }
  // (V⁻¹)[k][i]: the coefficient of ξ^k takes value i with this weight.
  return Float64Array.from({ length: n * n }, (_, j) => a[(j / n) | 0][n + (j % n)]);
}
