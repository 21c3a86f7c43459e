import {
  buildSpline,
  CURVE_OPTIONS,
  KNOT_OPTIONS,
  setKnotValue,
  coefficientsToBezier,
  createPathFromSpline,
  curvatureComb,
  jointBreaks,
  moveSplinePoint,
  parametricSpeed,
  xAt,
  yAt,
  sampleBuilt,
  updatePath,
  updateSamples,
  STRIDE,
} from '../spline/index.js';
import { createTiming } from '../motion/createTiming.js';
import { speedPieces } from '../motion/speedPieces.js';
import { timeTicks } from '../motion/timeTicks.js';
import { timingProfile } from './timingSettings.js';
import { COMPARE_TENSIONS, makeGhosts, updateGhosts } from './ghosts.js';

/** The tensions the compare overlay draws (ghosts.js). */
export { COMPARE_TENSIONS };

/**
 * @typedef {object} Derived everything computed from the document, in one place
 * @property {import('./document.js').Doc} doc the document it was computed from
 * @property {import('../spline/buildSpline.js').Spline} spline coefficients of every segment
 * @property {Float64Array} samples the grain samples [x0, y0, …]
 * @property {Float64Array} bezier 8 numbers per segment
 * @property {import('../spline/createPath.js').Path} path arc length, for the car and hit tests
 * @property {import('./ghosts.js').TensionGhost[] | null} ghosts compare overlay
 * @property {import('./ghosts.js').FamilyGhost[] | null} familyGhosts the other families on the same points
 * @property {(start: import('./document.js').Doc) => number[]} changedSince the segments whose
 *   coefficients differ from those `start` has (all of them when the count differs)
 * @property {() => import('../spline/curvatureComb.js').Comb} comb the curvature comb and κ(s), made on first use
 * @property {() => import('../spline/jointBreaks.js').JointBreak[]} joints the joints that are not G¹
 * @property {() => Float64Array} paramSpeed |P′(u)| at equal steps of u on each segment, both
 *   ends included: grain + 1 a segment, fewer on a long path (VIEW_BUDGET)
 * @property {() => { equalU: Float64Array, equalS: Float64Array, every: number }} paramTicks
 *   the ticks at equal u (every `every`-th grain sample) and as many at equal arc length
 * @property {number[] | null} changed segments changed by the last update, null after a rebuild
 * @property {() => import('../motion/createTiming.js').Timing} timing the car's timing on this path,
 *   made on first use (the 'limits' profile samples the whole path) and kept for this document
 * @property {() => ReturnType<typeof speedPieces>} speedPieces the path in pieces with the timing's
 *   speed on each (the speed colours), made on first use
 * @property {(step: number) => ReturnType<typeof timeTicks>} timeTicks where the car is every
 *   `step` s (the equal-time ticks), made on first use for each step
 */

/**
 * Keeps the derived data in step with the state. A move of one point, or a change of one
 * point's own τ, c or b, updates only the segments it influences; an edit that changes no
 * geometry (a speed, the timing) keeps the curve and its views; anything else rebuilds. There is no "needs update" flag to forget:
 * the result is always computed from the state it is given.
 * @returns {(state: import('./store.js').State, change?: import('./store.js').Change) => Derived}
 */
export function createDeriver() {
  /** @type {Derived | null} */
  let last = null;
  let lastCompare = '';
  // The coefficients of a drag's first document, kept while it lasts (changedSince).
  const starts = { doc: /** @type {import('./document.js').Doc | null} */ (null), coeffs: new Float64Array(0) };

  return function derive(state, change) {
    const { doc, view } = state;
    if (last && last.doc === doc) {
      if (lastCompare === overlays(view)) return last;
      // An overlay turned on or off: the curve is the same, only the ghosts are not.
      lastCompare = overlays(view);
      last = { ...last, ...makeGhosts(doc, view, last.samples) };
      return last;
    }
    const local = last && lastCompare === overlays(view) && change ? localChange(last, doc, change) : null;
    if (last && local && local.length === 0) {
      // Nothing the curve is made of changed (a point's speed, the timing): the ghosts, the comb
      // and the ticks stay; only the timing is new.
      last = { ...last, doc, changed: local, ...timed(last.path, doc) };
      return last;
    }
    if (last && local) {
      updateSamples(last.samples, last.spline, local);
      coefficientsToBezier(last.spline, last.bezier, local);
      updatePath(last.path, local);
      last = {
        ...last,
        doc,
        changed: local,
        // The ghosts follow the same edit, segment by segment (ghosts.js).
        ...updateGhosts({ ghosts: last.ghosts, familyGhosts: last.familyGhosts }, doc, /** @type {any} */ (change), last.samples),
        ...timed(last.path, doc),
        ...analysed(last.path, doc, starts),
      };
      return last;
    }
    const spline = buildSpline(doc.points, doc);
    const path = createPathFromSpline(spline);
    const samples = sampleBuilt(spline);
    last = {
      doc,
      spline,
      samples,
      bezier: coefficientsToBezier(spline),
      path,
      ...makeGhosts(doc, view, samples),
      changed: null,
      ...timed(path, doc),
      ...analysed(path, doc, starts),
    };
    lastCompare = overlays(view);
    return last;
  };
}

/**
 * The segments to update in place when `next` differs from the derived data's document only in
 * what `change` says (one point's position, or one point's own value), else null for a
 * rebuild. The derived data may have skipped states, so this is checked, not assumed; points
 * are shared frozen objects, so comparing references is enough and cheap.
 * @param {Derived} last @param {import('./document.js').Doc} next @param {import('./store.js').Change} change
 * @returns {number[] | null}
 */
function localChange(last, next, change) {
  if (change.kind === 'timing') return sameCurve(last.doc, next) ? [] : null;
  if (change.kind !== 'move' && change.kind !== 'knot') return null;
  const prev = last.doc;
  const { index } = change;
  if (prev.points.length !== next.points.length || index >= next.points.length) return null;
  // A point's own speed is timing, not geometry: no segment changes.
  if (change.kind === 'knot' && !KNOT_OPTIONS.some((r) => r.key === change.key)) return sameCurve(prev, next) ? [] : null;
  for (let i = 0; i < next.points.length; i++) if (i !== index && prev.points[i] !== next.points[i]) return null;
  for (const { key } of CURVE_OPTIONS) if (field(prev, key) !== field(next, key)) return null;
  const p = prev.points[index];
  const q = next.points[index];
  if (change.kind === 'move') {
    for (const { key } of KNOT_OPTIONS) if (field(p, key) !== field(q, key)) return null;
    return moveSplinePoint(last.spline, index, q.x, q.y);
  }
  if (p.x !== q.x || p.y !== q.y) return null;
  for (const { key } of KNOT_OPTIONS) if (key !== change.key && field(p, key) !== field(q, key)) return null;
  return setKnotValue(
    last.spline,
    index,
    /** @type {'tension' | 'continuity' | 'bias'} */ (change.key),
    /** @type {number | undefined} */ (field(q, change.key)),
  );
}

/**
 * Whether two documents make the same curve: the same positions and curve options, and the same
 * own values of the options the curve reads (a point's speed is not one of them).
 * @param {import('./document.js').Doc} a @param {import('./document.js').Doc} b
 */
function sameCurve(a, b) {
  if (a.points.length !== b.points.length) return false;
  for (const { key } of CURVE_OPTIONS) if (field(a, key) !== field(b, key)) return false;
  return a.points.every((p, i) => {
    const q = b.points[i];
    return p === q || (p.x === q.x && p.y === q.y && KNOT_OPTIONS.every(({ key }) => field(p, key) === field(q, key)));
  });
}

/**
 * The timing of a document on its path and what is drawn from it, each made once, when first
 * asked for.
 * @param {import('../spline/createPath.js').Path} path @param {import('./document.js').Doc} doc
 */
function timed(path, doc) {
  /** @type {import('../motion/createTiming.js').Timing | null} */
  let made = null;
  const timing = () => (made ??= createTiming(path, timingProfile(doc.timing, doc.points)));
  /** @type {ReturnType<typeof speedPieces> | null} */
  let pieces = null;
  /** @type {Map<number, ReturnType<typeof timeTicks>>} */
  const ticks = new Map();
  return {
    timing,
    speedPieces: () => (pieces ??= speedPieces(path, timing())),
    /** @param {number} step */
    timeTicks(step) {
      if (!ticks.has(step)) ticks.set(step, timeTicks(path, timing(), step));
      return /** @type {ReturnType<typeof timeTicks>} */ (ticks.get(step));
    },
  };
}

/** Which ghost overlays the derived data was made with. @param {import('./document.js').View} view */
const overlays = (view) => `${view.compare}|${view.compareFamilies}`;

/**
 * Samples the comb, the |P′(u)| plot and the ticks take at most, over the whole path: a curve of
 * a few hundred segments gets 16 teeth a segment and every grain sample, one of 20 000 a tooth at
 * each end of a segment and a tick every few samples, which is all a screen shows of it and keeps
 * a drag's frame in milliseconds.
 */
const VIEW_BUDGET = 20000;

/** Steps per segment within the budget: at most `most`, at least 1. @param {number} segments @param {number} most */
const withinBudget = (segments, most) => Math.max(1, Math.min(most, Math.floor(VIEW_BUDGET / Math.max(1, segments))));

/**
 * What the curvature, joint and parametrization views draw, each made once, when first asked for.
 * @param {import('../spline/createPath.js').Path} path @param {import('./document.js').Doc} doc
 * @param {{ doc: import('./document.js').Doc | null, coeffs: Float64Array }} starts
 */
function analysed(path, doc, starts) {
  /** @type {import('../spline/curvatureComb.js').Comb | null} */
  let comb = null;
  /** @type {import('../spline/jointBreaks.js').JointBreak[] | null} */
  let joints = null;
  /** @type {Float64Array | null} */
  let speed = null;
  /** @type {{ equalU: Float64Array, equalS: Float64Array, every: number } | null} */
  let ticks = null;
  const { spline } = path;
  return {
    comb: () => (comb ??= curvatureComb(path, withinBudget(spline.segments, 16))),
    joints: () => (joints ??= jointBreaks(spline)),
    paramSpeed: () => (speed ??= parametricSpeed(spline, withinBudget(spline.segments, doc.grain))),
    paramTicks: () => (ticks ??= paramTicks(path, doc.grain)),
    /** @param {import('./document.js').Doc} start */
    changedSince(start) {
      if (starts.doc !== start) {
        starts.doc = start;
        // A gesture that began by adding the point it drags (a click on the curve or past its
        // end) is measured from the first document that has that point: the drag, not the add.
        const same = start.points.length === doc.points.length;
        starts.coeffs = same ? buildSpline(start.points, start).coeffs : spline.coeffs.slice();
      }
      return changedSegments(starts.coeffs, spline.coeffs, spline.segments);
    },
  };
}

/**
 * The two kinds of tick: points at equal steps of u (the grain samples, every `every`-th of them
 * when there are more than the budget) and as many at equal steps of arc length, both ends
 * included.
 * @param {import('../spline/createPath.js').Path} path @param {number} grain
 * @returns {{ equalU: Float64Array, equalS: Float64Array, every: number }}
 */
function paramTicks(path, grain) {
  const { spline } = path;
  const steps = spline.segments * grain;
  const every = Math.max(1, Math.ceil(steps / VIEW_BUDGET));
  const n = Math.floor(steps / every);
  const equalU = new Float64Array(2 * (n + 1));
  const equalS = new Float64Array(2 * (n + 1));
  if (!(path.length > 0) || n === 0) return { equalU: equalU.subarray(0, 0), equalS: equalS.subarray(0, 0), every };
  const point = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  for (let i = 0; i <= n; i++) {
    const j = i * every;
    const k = Math.min(spline.segments - 1, Math.floor(j / grain));
    const o = STRIDE * k;
    const u = j / grain - k;
    equalU[2 * i] = xAt(spline.coeffs, o, u);
    equalU[2 * i + 1] = yAt(spline.coeffs, o, u);
    path.pointAt((i / n) * path.length, point);
    equalS[2 * i] = point.x;
    equalS[2 * i + 1] = point.y;
  }
  return { equalU, equalS, every };
}

/**
 * The segments whose 8 coefficients differ between two sets; every segment when their counts differ.
 * @param {Float64Array} before @param {Float64Array} after @param {number} segments
 */
function changedSegments(before, after, segments) {
  /** @type {number[]} */
  const out = [];
  const all = before.length < STRIDE * segments || before.length !== after.length;
  for (let k = 0; k < segments; k++) {
    const o = STRIDE * k;
    let differs = all;
    for (let i = 0; i < STRIDE && !differs; i++) differs = before[o + i] !== after[o + i];
    if (differs) out.push(k);
  }
  return out;
}

/** @param {object} o @param {string} key */
const field = (o, key) => /** @type {Record<string, unknown>} */ (o)[key];
