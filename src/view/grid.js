/**
 * The background grid: which spacing to draw at a zoom, which lines are on the canvas, and how to
 * label them on a ruler. Pure functions of plain numbers, no DOM.
 *
 * Spacings come from the 1-2-5 sequence (…, 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, …): round numbers a
 * ruler can label, and neighbours never more than 2.5× apart, so some member always lands in a
 * band of on-screen sizes that is at least 2.5× wide.
 *
 * @typedef {import('./camera.js').Camera} Camera
 * @typedef {import('./camera.js').Size} Size
 * @typedef {{ minor: number, major: number, every: number }} GridLevels world units; major = every · minor
 * @typedef {{ xs: Float64Array, ys: Float64Array, kx: number, ky: number }} GridLines
 */
import { ZOOM } from './camera.js';

// Member n of the sequence is MANTISSA[n mod 3] · 10^⌊n / 3⌋; n = 0 is 1.
const MANTISSA = [1, 2, 5];
// The widest gap between neighbours (2 → 5): a spacing picked as "the first ≥ t" is below 2.5·t.
const WIDEST_RATIO = 2.5;
// The target of the default band [8, 80] px: see targetPx. Also the fallback for a nonsense band.
const DEFAULT_TARGET_PX = 16;
// Lines closer than 8 px are a grey wash, not a grid; refusing them also caps the work at
// about width / 8 lines per axis whatever step a caller passes.
const MIN_LINE_PX = 8;
// Label decimals are searched up to here; a 1-2-5 step inside the zoom range needs at most 1.
const MAX_DECIMALS = 15;

/**
 * The grid spacing for a zoom: the smallest 1-2-5 value whose on-screen size step·zoom is at
 * least a target t. The target is the geometric centre of the targets that keep the spacing in
 * [minPx, maxPx] (see targetPx): 16 px for the defaults, so the spacing is in [16, 40) px, well
 * inside [8, 80].
 * @param {number} zoom screen px per world unit; clamped to ZOOM ([0.05, 50]) as the camera is,
 *   NaN reads as 1
 * @param {number} [minPx] smallest on-screen spacing, CSS px, > 0
 * @param {number} [maxPx] largest on-screen spacing, CSS px, ≥ 2.5·minPx (below that no 1-2-5
 *   step fits every zoom; then the spacing is still ≥ minPx but may exceed maxPx)
 * @returns {number} world units, > 0, a member of the 1-2-5 sequence
 */
export function gridStep(zoom, minPx = 8, maxPx = 80) {
  return stepAt(levelIndex(clampZoom(zoom), targetPx(minPx, maxPx)));
}

/**
 * The minor spacing (gridStep) and the major one, drawn stronger and labelled: the smallest
 * 1-2-5 value ≥ 5·minor. That is always a whole multiple of the minor step, so major lines are
 * minor lines: 1 → 5 and 2 → 10 (every 5th line), 5 → 50 (every 10th; 25 would not be round).
 * With the defaults, major lines are 80–400 px apart: room for a label.
 * @param {number} zoom screen px per world unit (as gridStep)
 * @param {number} [minPx] CSS px (as gridStep) @param {number} [maxPx] CSS px (as gridStep)
 * @returns {GridLevels} minor and major in world units; every ∈ {5, 10} minor steps per major
 */
export function gridLevels(zoom, minPx = 8, maxPx = 80) {
  const n = levelIndex(clampZoom(zoom), targetPx(minPx, maxPx));
  const up = mod3(n) === 2 ? 3 : 2;
  return { minor: stepAt(n), major: stepAt(n + up), every: up === 3 ? 10 : 5 };
}

/**
 * The grid lines on the canvas: world x of the vertical lines and world y of the horizontal ones
 * whose screen position (by toScreen) is within [0, width] and [0, height], edges included.
 * Each value is k·step for an integer k, never a running sum, so lines do not drift and a point
 * snapped with Math.round(v / step)·step lies exactly on one. kx and ky are the k of xs[0] and
 * ys[0] (0 when empty): line i is major when (kx + i) % every === 0, with no float modulo.
 * An axis is empty when its lines would be under 8 px apart (step·zoom < 8; gridStep never is)
 * or an input is not a finite positive number, so there are at most width / 8 + 2 per axis.
 * @param {Camera} camera @param {Size} size CSS px @param {number} step world units, > 0
 * @returns {GridLines} world units, ascending
 */
export function gridLines(camera, size, step) {
  const x = axisLines(camera.x, camera.zoom, size.width, step);
  const y = axisLines(camera.y, camera.zoom, size.height, step);
  return { xs: x.values, ys: y.values, kx: x.k, ky: y.k };
}

/**
 * A ruler label: the value with the decimals its step needs and no more (step 0.5 → "1.5" and
 * "1", step 0.2 → "0.4", step 10 → "30"), so float residue (0.30000000000000004) never shows,
 * and never "-0".
 * @param {number} value world units @param {number} step world units, > 0 (the spacing labelled)
 * @returns {string} "" for a value that is not finite
 */
export function formatGridLabel(value, step) {
  if (!Number.isFinite(value)) return '';
  let text = value.toFixed(decimalsFor(step));
  // "1.50" → "1.5", "2.0" → "2": a ruler reads 1, 1.5, 2, not 1.0, 1.5, 2.0.
  if (text.includes('.')) text = text.replace(/\.?0+$/, '');
  // A tiny negative value (-1e-17 beside 0) rounds to "-0".
  return text === '-0' ? '0' : text;
}

/** Member n of the 1-2-5 sequence. @param {number} n integer @returns {number} */
function stepAt(n) {
  const e = Math.floor(n / 3);
  const m = MANTISSA[n - 3 * e];
  // Dividing by an exact power of ten gives the double nearest the decimal (5 / 100 is 0.05).
  return e >= 0 ? m * 10 ** e : m / 10 ** -e;
}

/** @param {number} n integer @returns {number} n mod 3 in {0, 1, 2} */
function mod3(n) {
  return ((n % 3) + 3) % 3;
}

/**
 * The index of the smallest member with step·zoom ≥ target.
 * @param {number} zoom > 0 @param {number} target CSS px, > 0
 */
function levelIndex(zoom, target) {
  // Start one decade low, below the answer even if log10 rounds up at a power of ten, then walk
  // up comparing in screen px, the unit the bound is stated in: at most 6 steps.
  let n = 3 * (Math.floor(Math.log10(target / zoom)) - 1);
  while (stepAt(n) * zoom < target) n++;
  return n;
}

/**
 * The on-screen target t. The picked spacing is in [t, 2.5·t), which is inside [minPx, maxPx] for
 * every t in [minPx, maxPx / 2.5]; the geometric centre of that range leaves equal room (as a
 * ratio) at both ends: √(minPx · maxPx / 2.5), √(8 · 32) = 16 px for the defaults.
 * @param {number} minPx @param {number} maxPx CSS px
 */
function targetPx(minPx, maxPx) {
  const t = Math.max(minPx, Math.sqrt((minPx * maxPx) / WIDEST_RATIO));
  return t > 0 && t < Infinity ? t : DEFAULT_TARGET_PX;
}

/** @param {number} zoom */
function clampZoom(zoom) {
  return Number.isNaN(zoom) ? 1 : Math.min(ZOOM.max, Math.max(ZOOM.min, zoom));
}

/**
 * The k·step on one axis whose screen position is in [0, extent].
 * @param {number} centre world units at the canvas centre @param {number} zoom px per unit
 * @param {number} extent CSS px @param {number} step world units
 * @returns {{ values: Float64Array, k: number }}
 */
function axisLines(centre, zoom, extent, step) {
  const none = { values: new Float64Array(0), k: 0 };
  if (!(positive(zoom) && positive(extent) && positive(step)) || step * zoom < MIN_LINE_PX) return none;
  // The same expression as toScreen, so "on the canvas" means the same here and in the renderer.
  const screen = (/** @type {number} */ k) => (k * step - centre) * zoom + extent / 2;
  let first = Math.ceil((centre - extent / 2 / zoom) / step);
  let last = Math.floor((centre + extent / 2 / zoom) / step);
  // The division estimate can be one off where k·step rounds across an edge. The screen position
  // is monotonic in k, so a bounded walk settles it (and cannot spin where k is beyond 2^53).
  for (let i = 0; i < 3 && screen(first) < 0; i++) first++;
  for (let i = 0; i < 3 && screen(first - 1) >= 0; i++) first--;
  for (let i = 0; i < 3 && screen(last) > extent; i++) last--;
  for (let i = 0; i < 3 && screen(last + 1) <= extent; i++) last++;
  const count = last - first + 1;
  // Past 2^53, k·step no longer steps by one line; such a camera shows no grid rather than a wrong one.
  if (!Number.isSafeInteger(first) || !Number.isSafeInteger(last) || count <= 0) return none;
  if (count > Math.floor(extent / MIN_LINE_PX) + 2) return none;
  const values = new Float64Array(count);
  // Math.ceil(-0.3) is -0; first + i (-0 + 0 = 0) and first + 0 make that k and its line 0.
  for (let i = 0; i < count; i++) values[i] = (first + i) * step;
  return { values, k: first + 0 };
}

/** @param {number} v @returns {boolean} finite and > 0 */
function positive(v) {
  return v > 0 && v < Infinity;
}

/**
 * The fewest decimals at which the step is a whole number, within float error.
 * @param {number} step world units
 */
function decimalsFor(step) {
  if (!positive(step)) return MAX_DECIMALS;
  for (let d = 0; d < MAX_DECIMALS; d++) {
    const scaled = step * 10 ** d;
    if (Math.abs(scaled - Math.round(scaled)) <= 1e-9 * scaled) return d;
  }
  return MAX_DECIMALS;
}
