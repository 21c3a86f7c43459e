/**
 * @typedef {{ t: number, c: number, b: number }} KnotTcb a knot's tension, continuity and bias
 */

/**
 * The Kochanek–Bartels segment's matrix M_KB of P(u) = [u³ u² u 1] · M_KB · [p_{k−1} p_k
 * p_{k+1} p_{k+2}]ᵀ, as 16 numbers, row-major: M_H · T, where T turns G into [p_k, p_{k+1},
 * m_k, m_{k+1}] with the outgoing tangent m_k = −A·p_{k−1} + (A − B)·p_k + B·p_{k+1} and the
 * incoming m_{k+1} = −C·p_k + (C − D)·p_{k+1} + D·p_{k+2}, where
 * A = (1−t₀)(1+b₀)(1+c₀)/2, B = (1−t₀)(1−b₀)(1−c₀)/2 (the segment's start, knot k) and
 * C = (1−t₁)(1+b₁)(1−c₁)/2, D = (1−t₁)(1−b₁)(1+c₁)/2 (its end, knot k + 1).
 * With c = b = 0 at both ends it is cardinalMatrix(t₀, t₁) (A = B = s₀, C = D = s₁).
 * @param {KnotTcb} start t, c, b at p_k (finite; [−1, 1] in the editor)
 * @param {KnotTcb} [end] at p_{k+1}; the start's by default
 * @returns {number[]} 16 numbers
 */
export function kochanekBartelsMatrix(start, end = start) {
  const A = ((1 - start.t) * (1 + start.b) * (1 + start.c)) / 2;
  const B = ((1 - start.t) * (1 - start.b) * (1 - start.c)) / 2;
  const C = ((1 - end.t) * (1 + end.b) * (1 - end.c)) / 2;
  const D = ((1 - end.t) * (1 - end.b) * (1 + end.c)) / 2;
  // prettier-ignore
  return [
    -A, 2 + A - B - C, -2 + B + C - D, D,
    2 * A, -3 - 2 * (A - B) + C, 3 - 2 * B - (C - D), -D,
    -A, A - B, B, 0,
    0, 1, 0, 0,
  ];
}
