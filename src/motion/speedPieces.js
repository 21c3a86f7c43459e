/** Pieces the path is coloured in: fine enough for smooth colour, cheap at any length. */
export const PIECES = 400;
/** Points along each piece (its polyline), ends included. */
const PER_PIECE = 5;

/**
 * The path in pieces with the timing's speed on each, for colouring it by speed: computed once
 * per timing (through derived.speedPieces), so a frame only strokes.
 * @param {import('../spline/createPath.js').Path} path
 * @param {import('./createTiming.js').Timing} timing
 * @returns {{ xy: Float64Array, fraction: Float64Array, top: number, perPiece: number }}
 *   xy: PER_PIECE points a piece, world units; fraction: each piece's speed over the fastest,
 *   ∈ [0, 1]; top: the fastest, px/s (0: nothing to colour)
 */
export function speedPieces(path, timing) {
  const { length } = path;
  const xy = new Float64Array(PIECES * PER_PIECE * 2);
  const fraction = new Float64Array(PIECES);
  if (!(length > 0)) return { xy, fraction, top: 0, perPiece: PER_PIECE };
  let top = 0;
  for (let i = 0; i < PIECES; i++) {
    const v = Math.abs(timing.speedAt(((i + 0.5) / PIECES) * length));
    fraction[i] = Number.isFinite(v) ? v : 0;
    top = Math.max(top, fraction[i]);
  }
  const p = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  for (let i = 0; i < PIECES; i++) {
    fraction[i] = top > 0 ? fraction[i] / top : 0;
    for (let j = 0; j < PER_PIECE; j++) {
      path.pointAt(((i + j / (PER_PIECE - 1)) / PIECES) * length, p);
      xy[2 * (i * PER_PIECE + j)] = p.x;
      xy[2 * (i * PER_PIECE + j) + 1] = p.y;
    }
  }
  return { xy, fraction, top, perPiece: PER_PIECE };
}
