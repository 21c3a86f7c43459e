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
 * @param {number} tension τ, finite; [0, 1] is the meaningful range
 * @returns {number[]} [−s, 2−s, s−2, s,  2s, s−3, 3−2s, −s,  −s, 0, s, 0,  0, 1, 0, 0]
 * @throws {TypeError} when tension is not a finite number
 */
export function cardinalMatrix(tension) {
  if (typeof tension !== 'number' || !Number.isFinite(tension)) {
    throw new TypeError(`tension must be a finite number, got ${tension}`);
  }
  const s = (1 - tension) / 2;
  // prettier-ignore
  return [
    -s, 2 - s, s - 2, s,
    2 * s, s - 3, 3 - 2 * s, -s,
    -s, 0, s, 0,
    0, 1, 0, 0,
  ];
}
