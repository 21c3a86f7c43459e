/**
 * The Cardinal basis matrix M_C of P(u) = [u³ u² u 1] · M_C · [p_{k−1} p_k p_{k+1} p_{k+2}]ᵀ,
 * as 16 numbers, row-major.
 *
 * Tension convention (used everywhere in this project): s = (1 − τ) / 2.
 * - τ = 0 gives s = ½, the Catmull-Rom spline;
 * - τ = 1 gives s = 0: zero tangents, every segment is the straight chord p_k → p_{k+1};
 * - τ outside [0, 1] is allowed: τ < 0 lengthens the tangents (looser, overshooting curves),
 *   τ > 1 reverses them. The matrix stays finite for any finite τ.
 *
 * The tangents it encodes are P′(0) = s·(p_{k+1} − p_{k−1}) and P′(1) = s·(p_{k+2} − p_k).
 * (The lab's code fed the slider value in as s directly; that inverts the meaning of τ.)
 *
 * With per-knot tension a segment has a τ at each end, s₀ at p_k and s₁ at p_{k+1}; the tangents
 * become s₀·(p_{k+1} − p_{k−1}) and s₁·(p_{k+2} − p_k), and the matrix
 * [−s₀, 2−s₁, s₀−2, s₁,  2s₀, s₁−3, 3−2s₀, −s₁,  −s₀, 0, s₀, 0,  0, 1, 0, 0], which is M_C when s₀ = s₁.
 *
 * @param {number} tension τ at the segment's start (and end, by default), finite; [0, 1] is the meaningful range
 * @param {number} [tensionEnd] τ at the segment's end, finite
 * @param {number[]} [out] receives the 16 numbers (a new array when absent)
 * @returns {number[]} [−s, 2−s, s−2, s,  2s, s−3, 3−2s, −s,  −s, 0, s, 0,  0, 1, 0, 0]
 * @throws {TypeError} when a tension is not a finite number
 */
export function cardinalMatrix(tension, tensionEnd = tension, out) {
  if (typeof tension !== 'number' || !Number.isFinite(tension)) {
    throw new TypeError(`tension must be a finite number, got ${tension}`);
  }
  if (typeof tensionEnd !== 'number' || !Number.isFinite(tensionEnd)) {
    throw new TypeError(`tensionEnd must be a finite number, got ${tensionEnd}`);
  }
  const s = (1 - tension) / 2;
  const e = (1 - tensionEnd) / 2;
  // e is the end's s: the same s unless p_{k+1} has its own τ.
  // prettier-ignore
  const m = [
    -s, 2 - e, s - 2, e,
    2 * s, e - 3, 3 - 2 * s, -e,
    -s, 0, s, 0,
    0, 1, 0, 0,
  ];
  if (out === undefined) return m;
  for (let i = 0; i < 16; i++) out[i] = m[i];
  return out;
}
