import { buildSpline } from './buildSpline.js';
import { STRIDE } from './stride.js';
import { dxAt, dyAt, xAt, yAt } from './evaluate.js';

/**
 * @typedef {object} Fit
 * @property {{ x: number, y: number }[]} points the knots, in order: a Cardinal spline through
 *   them with the options given stays within `maxDeviation` of the input
 * @property {number} maxDeviation px, an upper bound of the two-way distance between the input
 *   polyline and the curve (each point of either is within it of the other); above the
 *   tolerance only when even every input point as a knot cannot meet it (a polyline whose own
 *   chords stray further from a smooth curve than the tolerance)
 * @property {number} tolerance px, what was asked
 */

/** @typedef {{ curve?: 'cardinal' | 'kochanek-bartels' | 'b-spline', tension?: number, continuity?: number, bias?: number, ends?: 'duplicate' | 'reflect', alpha?: number, closed: boolean }} CurveOptions */

/**
 * Few knots, taken from the input's own points, whose Cardinal spline (with the curve's τ, ends
 * and α) stays within a tolerance of an input polyline, measured both ways: every input point
 * near the curve and every point of the curve near the input. The fewest knots spread along the
 * input, denser where it bends, that pass; then each knot whose going keeps the curve within
 * the tolerance is taken away, cheapest first (on straight stretches). What an SVG path, a
 * pasted `d` or a sketched stroke becomes (sampled densely first).
 *
 * A segment is measured against the stretch of input between its two knots only, which is at
 * least the distance to the whole input, and its samples are close enough that what lies
 * between them is counted: `maxDeviation` is an upper bound.
 * @param {ArrayLike<number>} xy the input polyline [x0, y0, x1, y1, …], px; ≥ 1 point
 * @param {{ curve?: 'cardinal' | 'kochanek-bartels' | 'b-spline', tension?: number, continuity?: number, bias?: number, ends?: 'duplicate' | 'reflect', alpha?: number, closed?: boolean, tolerance?: number, anchors?: number[] }} [options]
 *   curve: the family (a local one; the Cardinal by default);
 *   the curve's options, the tolerance in px (> 0, 1 by default), and anchors: input indices
 *   that are natural knots (where an SVG path's commands meet), tried first: a path the app
 *   exported comes back as its own knots
 * @returns {Fit}
 * @throws {RangeError} for a tolerance that is not a positive number, a point that is not finite, or a
 *   family that is not local
 */
export function fitKnots(xy, options = {}) {
  const steps = fitKnotsSteps(xy, options);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/**
 * fitKnots in steps, for a caller that must stay responsive (a page fitting a large import): a
 * generator that yields after every bounded piece of work (a few hundred segments measured, or
 * a few dozen knots weighed) and returns the fit. Nothing is shared between two of them.
 * @param {ArrayLike<number>} xy @param {Parameters<typeof fitKnots>[1]} [options] as fitKnots
 * @returns {Generator<void, Fit, void>}
 * @throws {RangeError} as fitKnots, on the first step
 */
export function* fitKnotsSteps(xy, options = {}) {
  const tolerance = options.tolerance ?? 1;
  if (!(typeof tolerance === 'number' && tolerance > 0 && Number.isFinite(tolerance))) {
    throw new RangeError(`tolerance must be a positive number of px, got ${String(tolerance)}`);
  }
  const input = distinct(xy, options.closed === true);
  const n = input.length >> 1;
  if (options.curve !== undefined && !LOCAL_FAMILIES.includes(options.curve)) {
    throw new RangeError(`fitKnots fits the local families (${LOCAL_FAMILIES.join(', ')}), not ${String(options.curve)}`);
  }
  const curve = {
    curve: options.curve ?? 'cardinal',
    ...{ tension: options.tension, continuity: options.continuity, bias: options.bias, ends: options.ends, alpha: options.alpha },
    closed: options.closed === true && n >= 3,
  };
  const point = (/** @type {number} */ i) => ({ x: input[2 * i], y: input[2 * i + 1] });
  if (n <= 2) return { points: Array.from({ length: n }, (_, i) => point(i)), maxDeviation: 0, tolerance };
  const fit = createFit(input, curve, tolerance / 4);
  /** @param {number[]} k @returns {Generator<void, boolean, void>} */
  const passes = function* (k) {
    return (yield* fit.worst(k, tolerance)) <= tolerance;
  };
  const anchored = anchorKnots(options.anchors, n, curve.closed);
  const start = anchored && (yield* passes(anchored)) ? anchored : yield* fewestSpread(input, curve.closed, passes);
  const idx = yield* prune(start, fit, curve.closed, tolerance);
  return { points: idx.map(point), maxDeviation: yield* fit.worst(idx, Infinity), tolerance };
}

/**
 * The fewest knots, spread along the input where it bends (denser where it turns: see
 * bendWeights), that pass: counts grow by a quarter until one passes, then a bisection between
 * the last that failed and the first that passed finds the fewest.
 * @param {Float64Array} input @param {boolean} closed
 * @param {(idx: number[]) => Generator<void, boolean, void>} passes
 * @returns {Generator<void, number[], void>} knot indices, ascending
 */
function* fewestSpread(input, closed, passes) {
  const n = input.length >> 1;
  const weights = bendWeights(input);
  const least = closed ? 3 : 2;
  let failed = least - 1;
  let count = least;
  let found = spread(weights, count, closed);
  while (!(yield* passes(found)) && count < n) {
    failed = count;
    count = Math.min(n, Math.ceil(count * 1.25) + 1);
    found = spread(weights, count, closed);
  }
  let [lo, hi] = [failed, count];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    const knots = spread(weights, mid, closed);
    if (yield* passes(knots)) [hi, found] = [mid, knots];
    else lo = mid;
  }
  return found;
}

/**
 * The anchors as knot indices: ascending, distinct, within the input, with its ends when open;
 * null when there are too few to make a curve.
 * @param {number[] | undefined} anchors @param {number} n input points @param {boolean} closed
 */
function anchorKnots(anchors, n, closed) {
  if (!anchors) return null;
  const set = new Set(anchors.filter((i) => Number.isInteger(i) && i >= 0 && i < n));
  if (!closed) [0, n - 1].forEach((i) => set.add(i));
  const idx = [...set].sort((a, b) => a - b);
  return idx.length >= (closed ? 3 : 2) ? idx : null;
}

/**
 * Knots taken away, one at a time while the curve stays within the tolerance, the cheapest first
 * (what each would cost is kept, and made again only round a knot taken away).
 * @param {number[]} start @param {ReturnType<typeof createFit>} fit @param {boolean} closed @param {number} tolerance
 * @returns {Generator<void, number[], void>}
 */
function* prune(start, fit, closed, tolerance) {
  const idx = [...start];
  const least = closed ? 3 : 2;
  const movable = (/** @type {number} */ j) => closed || (j > 0 && j < idx.length - 1);
  const costs = [];
  for (let j = 0; j < idx.length; j++) {
    costs.push(movable(j) ? fit.costWithout(idx, j, tolerance) : Infinity);
    if (j % STEP_KNOTS === STEP_KNOTS - 1) yield;
  }
  for (let removed = 1; idx.length > least; removed++) {
    if (removed % STEP_KNOTS === 0) yield;
    let best = 0;
    for (let j = 1; j < costs.length; j++) if (costs[j] < costs[best]) best = j;
    if (!(costs[best] <= tolerance)) break;
    idx.splice(best, 1);
    costs.splice(best, 1);
    // Taking a knot away changes the segments round it, and with them what taking away any knot
    // whose own segments reach them would cost: those within four of it.
    for (let d = -4; d <= 3; d++) {
      const j = closed ? (((best + d) % idx.length) + idx.length) % idx.length : best + d;
      if (j >= 0 && j < idx.length) costs[j] = movable(j) ? fit.costWithout(idx, j, tolerance) : Infinity;
    }
  }
  return idx;
}

/**
 * How much of the knots each stretch between input points should have: its length, weighted by
 * the cube root of how sharply the input turns there (smoothed over a few points, so a noisy
 * stroke does not draw knots to its noise), plus a little everywhere.
 * @param {Float64Array} input
 * @returns {Float64Array} cumulative weight at each input point, from 0
 */
function bendWeights(input) {
  const n = input.length >> 1;
  const len = (/** @type {number} */ i, /** @type {number} */ j) =>
    Math.hypot(input[2 * j] - input[2 * i], input[2 * j + 1] - input[2 * i + 1]);
  const turn = new Float64Array(n);
  for (let i = 1; i < n - 1; i++) {
    const a = Math.atan2(input[2 * i + 1] - input[2 * i - 1], input[2 * i] - input[2 * i - 2]);
    const b = Math.atan2(input[2 * i + 3] - input[2 * i + 1], input[2 * i + 2] - input[2 * i]);
    turn[i] = Math.abs(Math.atan2(Math.sin(b - a), Math.cos(b - a))) / Math.max(1e-9, (len(i - 1, i) + len(i, i + 1)) / 2);
  }
  let total = 0;
  for (let i = 1; i < n; i++) total += len(i - 1, i);
  const floor = 1 / Math.max(1e-9, total);
  const out = new Float64Array(n);
  for (let i = 1; i < n; i++) {
    let k = 0;
    for (let j = Math.max(0, i - 3); j <= Math.min(n - 1, i + 2); j++) k = Math.max(k, turn[j]);
    out[i] = out[i - 1] + len(i - 1, i) * Math.cbrt(k + floor);
  }
  return out;
}

/**
 * `count` knots at equal steps of the cumulative weight: the ends included when open; round the
 * loop from the first point when closed.
 * @param {Float64Array} weights cumulative @param {number} count @param {boolean} closed
 * @returns {number[]}
 */
function spread(weights, count, closed) {
  const n = weights.length;
  if (count >= n) return Array.from({ length: n }, (_, i) => i);
  const total = weights[n - 1];
  const parts = closed ? count : count - 1;
  const out = [0];
  let i = 0;
  for (let k = 1; k < parts; k++) {
    const target = (k * total) / parts;
    while (i < n - 1 && weights[i] < target) i++;
    if (i > out[out.length - 1] && i < n - 1) out.push(i);
  }
  if (!closed) out.push(n - 1);
  return out;
}

/**
 * The measure of knots against the input: each segment's two-way deviation from its stretch of
 * input, and what a knot's going would cost (the worst of the segments it changes, made again
 * from the knots round them: a Cardinal segment depends on four knots only).
 * @param {Float64Array} input @param {CurveOptions} curve @param {number} step px between curve samples
 */
function createFit(input, curve, step) {
  const n = input.length >> 1;
  const knot = (/** @type {number} */ i) => ({ x: input[2 * i], y: input[2 * i + 1] });
  /**
   * Deviations of segments [first, last] of the spline through knots `idx(0)` … `idx(m − 1)`
   * (indices wrap when closed); read through a function, so that a knot's going copies nothing.
   * @param {(i: number) => number} idx @param {number} m @param {number} first @param {number} last
   * @param {number} cap px: stop above it
   */
  const worstOf = (idx, m, first, last, cap) => {
    const segments = curve.closed ? m : m - 1;
    const [a, b] = curve.closed ? [first, last] : [Math.max(0, first), Math.min(segments - 1, last)];
    if (b < a) return 0;
    // The knots those segments need, one before and two after each (or the real ends), and one
    // more each side: the window's own ends are then never next to a segment measured.
    const lo = curve.closed ? a - 2 : Math.max(0, a - 2);
    const hi = curve.closed ? b + 3 : Math.min(m - 1, b + 3);
    const whole = curve.closed && hi - lo + 1 >= m;
    const at = (/** @type {number} */ i) => idx(((i % m) + m) % m);
    const knots = whole ? Array.from({ length: m }, (_, i) => idx(i)) : Array.from({ length: hi - lo + 1 }, (_, i) => at(lo + i));
    const spline = buildSpline(knots.map(knot), whole ? curve : { ...curve, closed: false });
    let worst = 0;
    for (let k = a; k <= b; k++) {
      const kk = ((k % m) + m) % m;
      const from = idx(kk);
      const to = kk + 1 < m ? idx(kk + 1) : idx(0) + n;
      const local = whole ? kk : k - lo;
      worst = Math.max(worst, segmentDeviation(spline.coeffs, local, stretchOf(input, from, to), step, cap));
      if (worst > cap) break;
    }
    return worst;
  };
  return {
    /** The worst deviation with knot j taken away (any value above the cap once it exceeds it). @param {number[]} idx @param {number} j @param {number} cap */
    costWithout(idx, j, cap) {
      return worstOf((i) => idx[i < j ? i : i + 1], idx.length - 1, j - 2, j + 1, cap);
    },
    /**
     * The worst deviation of the whole curve (as costWithout for the cap), a step at a time.
     * @param {number[]} idx @param {number} cap @returns {Generator<void, number, void>}
     */
    *worst(idx, cap) {
      const segments = curve.closed ? idx.length : idx.length - 1;
      let worst = 0;
      for (let a = 0; a < segments && worst <= cap; a += STEP_SEGMENTS) {
        worst = Math.max(
          worst,
          worstOf((i) => idx[i], idx.length, a, Math.min(segments, a + STEP_SEGMENTS) - 1, cap),
        );
        yield;
      }
      return worst;
    },
  };
}

/**
 * One segment against its stretch of input: the farthest input point from the curve's samples
 * (as a polyline), and the farthest curve sample from the input polyline, each plus half the
 * samples' spacing (a distance changes no faster than the point moves). With a cap, it stops
 * as soon as the deviation is known to exceed it (a fit that fails is found out cheaply).
 * @param {Float64Array} coeffs @param {number} k @param {Float64Array} stretch [x, y, …] from knot to knot
 * @param {number} step px @param {number} cap px: above it, any value above it will do
 */
function segmentDeviation(coeffs, k, stretch, step, cap) {
  const o = STRIDE * k;
  // How far the curve moves between samples: at most its largest speed |P′| over their spacing
  // (taken at a few parameters, with a quarter more for what lies between them).
  let speed = 0;
  for (let j = 0; j <= 8; j++) speed = Math.max(speed, Math.hypot(dxAt(coeffs, o, j / 8), dyAt(coeffs, o, j / 8)));
  const m = Math.min(4096, Math.max(4, Math.ceil((1.25 * speed) / step)));
  const samples = new Float64Array(2 * (m + 1));
  for (let j = 0; j <= m; j++) {
    samples[2 * j] = xAt(coeffs, o, j / m);
    samples[2 * j + 1] = yAt(coeffs, o, j / m);
  }
  const pad = (1.25 * speed) / m / 2;
  const count = stretch.length >> 1;
  const there = farthest(stretch, 1, count - 2, samples, 0, cap - pad);
  if (there + pad > cap) return there + pad;
  return farthest(samples, 0, m, stretch, there, cap - pad) + pad;
}

/**
 * The largest distance from points [first, last] of `from` to the polyline `line`, at least
 * `worst`: an upper bound, exact where it matters. Both run the same way along the same stretch,
 * so each point's nearest piece is looked for first in a window that follows the last one found;
 * the whole line is searched only when the window's answer could matter (above the cap, or
 * above the worst so far when there is no cap). Stops once the cap is exceeded.
 * @param {Float64Array} from @param {number} first @param {number} last
 * @param {Float64Array} line @param {number} worst @param {number} cap px
 */
function farthest(from, first, last, line, worst, cap) {
  const pieces = (line.length >> 1) - 1;
  const ahead = WINDOW + Math.ceil(pieces / Math.max(1, last - first + 1));
  let at = 0;
  for (let i = first; i <= last; i++) {
    const [x, y] = [from[2 * i], from[2 * i + 1]];
    let d = nearest(x, y, line, Math.max(0, at - WINDOW), Math.min(pieces, at + ahead));
    let found = nearestAt;
    if (d > (cap < Infinity ? cap : worst)) {
      d = nearest(x, y, line, 0, pieces);
      found = nearestAt;
    }
    at = found;
    if (d > worst) worst = d;
    if (worst > cap) return worst;
  }
  return worst;
}

/**
 * The families a fit can measure a segment at a time: a segment of them depends on four knots
 * only, so a window of knots round it gives it exactly. A natural spline's segments depend on
 * every knot, and a window would measure another curve.
 */
const LOCAL_FAMILIES = Object.freeze(['cardinal', 'kochanek-bartels', 'b-spline']);

/** The work between two steps of fitKnotsSteps: segments measured, knots weighed. */
const STEP_SEGMENTS = 256;
const STEP_KNOTS = 32;

/** How many pieces behind (and, beyond the expected step, ahead of) the last nearest one a search looks first. */
const WINDOW = 4;
/** The piece `nearest` last found. */
let nearestAt = 0;

/**
 * The distance from (x, y) to pieces [from, to) of a polyline [x0, y0, …] (a single point when it
 * has one), px; the piece it is on is left in nearestAt.
 * @param {number} x @param {number} y @param {ArrayLike<number>} line @param {number} from @param {number} to
 */
function nearest(x, y, line, from, to) {
  nearestAt = from;
  if (line.length <= 2) return Math.hypot(x - line[0], y - line[1]);
  let best = Infinity;
  for (let i = from; i < Math.max(to, from + 1); i++) {
    const [ax, ay, bx, by] = [line[2 * i], line[2 * i + 1], line[2 * i + 2], line[2 * i + 3]];
    const dx = bx - ax;
    const dy = by - ay;
    const len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
    const d = Math.hypot(x - ax - t * dx, y - ay - t * dy);
    if (d < best) [best, nearestAt] = [d, i];
  }
  return best;
}

/** The input's points from index `from` to `to` (past the last: round to the start). @param {Float64Array} input @param {number} from @param {number} to */
function stretchOf(input, from, to) {
  const n = input.length >> 1;
  const out = new Float64Array(2 * (to - from + 1));
  for (let i = from; i <= to; i++) {
    out[2 * (i - from)] = input[2 * (i % n)];
    out[2 * (i - from) + 1] = input[2 * (i % n) + 1];
  }
  return out;
}

/**
 * The input without points that repeat the one before (a knot twice is a cusp), nor, closed,
 * a last point that comes back to the first (an SVG path's Z).
 * @param {ArrayLike<number>} xy @param {boolean} closed
 */
function distinct(xy, closed) {
  const out = [];
  for (let i = 0; i + 1 < xy.length; i += 2) {
    const [x, y] = [xy[i], xy[i + 1]];
    if (!Number.isFinite(x) || !Number.isFinite(y)) throw new RangeError(`point ${i / 2} is not finite: (${x}, ${y})`);
    const last = out.length - 2;
    if (last < 0 || Math.hypot(x - out[last], y - out[last + 1]) > 1e-9) out.push(x, y);
  }
  const e = out.length - 2;
  if (closed && e >= 2 && Math.hypot(out[e] - out[0], out[e + 1] - out[1]) <= 1e-9) out.length = e;
  return Float64Array.from(out);
}
