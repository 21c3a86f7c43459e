/**
 * The lab's motion: the car jumps N samples per frame, N = ⌈speed / 100⌉. The lab computed
 * N = ⌈slider / 10⌉ from a 0–100 slider; our slider is in px/s over 10–1000, ten times the
 * lab's scale, so the same positions of the slider give the same N (1 … 10). The point is to
 * show what is wrong with it: the speed on screen depends on the grain, on the spacing of the
 * samples and on the display's frame rate.
 * @param {number} speed px/s of our slider
 * @returns {number} samples per frame, integer ≥ 1
 */
export function labSamplesPerFrame(speed) {
  return Math.max(1, Math.ceil(speed / 100));
}

/**
 * The sample index nearest to a position on the path.
 * @param {import('../spline/createPath.js').Path} path @param {number} grain @param {number} fraction ∈ [0, 1]
 */
export function sampleIndexAt(path, grain, fraction) {
  const p = path.pointAt(fraction * path.length);
  return Math.round((p.segment + p.u) * grain);
}

/**
 * The position of sample `index` as a fraction of the length.
 * @param {import('../spline/createPath.js').Path} path @param {number} grain @param {number} index
 */
export function fractionOfSample(path, grain, index) {
  if (!(path.length > 0)) return 0;
  const segment = Math.floor(index / grain);
  const u = (index - segment * grain) / grain;
  const segments = path.spline.segments;
  const d = segment >= segments ? path.length : path.distanceAt(segment, u);
  return Math.min(1, Math.max(0, d / path.length));
}
