/** Depth of the bisection in time: 2^16 pieces at most, far below a frame for any duration. */
const MAX_DEPTH = 16;
/** Probes inside each piece, checked against the straight line between its ends. */
const PROBES = 4;

/**
 * A timing as a piecewise-linear progress curve: stops (time fraction, distance fraction) with
 * as few as keep the distance within `tolerance` px of the timing's at every probed time — and
 * a position along the path is never further from the right one than its distance along it,
 * so the position is within `tolerance` too. What CSS `linear(…)`, SMIL keyTimes/keyPoints and
 * keyframe times carry for the 'keys' and 'limits' timings, which no easing function names.
 * @param {import('./createTiming.js').Timing} timing
 * @param {number} length px, > 0
 * @param {number} [tolerance] px, > 0
 * @returns {{ t: Float64Array, d: Float64Array }} t ∈ [0, 1] ascending from 0 to 1; d ∈ [0, 1]
 */
export function progressStops(timing, length, tolerance = 0.5) {
  const T = timing.duration;
  const at = (/** @type {number} */ x) => Math.min(1, Math.max(0, timing.distanceAt(x * T) / length));
  /** @type {number[]} */
  const ts = [0];
  /** @type {number[]} */
  const ds = [at(0)];
  // The probes see a piece's worst at 4/5 of it or better (a chord's error is near a parabola):
  // asking a little more of them keeps the error between probes within the tolerance too.
  const tol = (0.85 * tolerance) / length;
  /** @param {number} t0 @param {number} d0 @param {number} t1 @param {number} d1 @param {number} depth */
  const piece = (t0, d0, t1, d1, depth) => {
    let worst = 0;
    for (let i = 1; i <= PROBES; i++) {
      const x = t0 + ((t1 - t0) * i) / (PROBES + 1);
      worst = Math.max(worst, Math.abs(at(x) - (d0 + ((d1 - d0) * (x - t0)) / (t1 - t0))));
    }
    if (worst <= tol || depth >= MAX_DEPTH) {
      ts.push(t1);
      ds.push(d1);
      return;
    }
    const tm = (t0 + t1) / 2;
    const dm = at(tm);
    piece(t0, d0, tm, dm, depth + 1);
    piece(tm, dm, t1, d1, depth + 1);
  };
  if (T > 0 && length > 0) {
    // Start from a few pieces, so a feature inside a long straight stretch is not skipped.
    const n = 8;
    for (let i = 0; i < n; i++) piece(i / n, at(i / n), (i + 1) / n, at((i + 1) / n), 3);
  } else {
    ts.push(1);
    ds.push(ds[0]);
  }
  return { t: Float64Array.from(ts), d: Float64Array.from(ds) };
}
