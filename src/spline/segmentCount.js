/**
 * How many cubic segments n control points make.
 * @param {number} n number of control points, ≥ 0
 * @param {boolean} closed a closed curve needs n ≥ 3; with fewer it behaves as open
 * @returns {number} n − 1 open (0 for n < 2), n closed
 */
export function segmentCount(n, closed) {
  if (closed && n >= 3) return n;
  return n >= 2 ? n - 1 : 0;
}

/**
 * Whether the curve is really closed: `closed` asked for, and enough points for it.
 * @param {number} n
 * @param {boolean} closed
 */
export function isClosed(n, closed) {
  return closed && n >= 3;
}
