import { isClosed } from './segmentCount.js';

/**
 * Writes the geometry vector G = [p_{k−1}, p_k, p_{k+1}, p_{k+2}] of segment k into `g` as
 * [x₋₁, y₋₁, x₀, y₀, x₁, y₁, x₂, y₂], making the phantom points at the ends of an open curve:
 * - 'duplicate' (the lab's): p₋₁ = p₀ and pₙ = pₙ₋₁;
 * - 'reflect': p₋₁ = 2p₀ − p₁ and pₙ = 2pₙ₋₁ − pₙ₋₂, so the end tangent points along the
 *   first/last chord instead of shrinking.
 * A closed curve wraps around instead.
 * @param {Float64Array} xy control points [x0, y0, …], n = xy.length / 2 ≥ 2
 * @param {number} k segment index, 0 ≤ k < segmentCount
 * @param {boolean} closed
 * @param {'duplicate' | 'reflect'} ends
 * @param {Float64Array | number[]} g receives 8 numbers
 * @returns {number} a bit mask: 1 when p_{k−1} is a phantom, 8 when p_{k+2} is
 */
export function segmentGeometry(xy, k, closed, ends, g) {
  const n = xy.length >> 1;
  let phantom = 0;
  if (isClosed(n, closed)) {
    for (let j = 0; j < 4; j++) {
      const i = (k - 1 + j + n) % n;
      g[2 * j] = xy[2 * i];
      g[2 * j + 1] = xy[2 * i + 1];
    }
    return 0;
  }
  for (let j = 0; j < 4; j++) {
    const i = k - 1 + j;
    if (i >= 0 && i < n) {
      g[2 * j] = xy[2 * i];
      g[2 * j + 1] = xy[2 * i + 1];
    }
  }
  if (k === 0) {
    phantom |= 1;
    if (ends === 'reflect') {
      g[0] = 2 * xy[0] - xy[2];
      g[1] = 2 * xy[1] - xy[3];
    } else {
      g[0] = xy[0];
      g[1] = xy[1];
    }
  }
  if (k + 2 >= n) {
    phantom |= 8;
    const last = 2 * (n - 1);
    if (ends === 'reflect') {
      g[6] = 2 * xy[last] - xy[last - 2];
      g[7] = 2 * xy[last + 1] - xy[last - 1];
    } else {
      g[6] = xy[last];
      g[7] = xy[last + 1];
    }
  }
  return phantom;
}
