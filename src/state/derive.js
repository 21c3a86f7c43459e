import {
  buildSpline,
  CURVE_OPTIONS,
  KNOT_OPTIONS,
  setKnotValue,
  coefficientsToBezier,
  createPathFromSpline,
  CURVE_OPTION,
  curvatureComb,
  jointBreaks,
  moveSplinePoint,
  parametricSpeed,
  sampleBuilt,
  sampleSpline,
  updatePath,
  updateSamples,
  STRIDE,
} from '../spline/index.js';
import { createTiming } from '../motion/createTiming.js';
import { speedPieces } from '../motion/speedPieces.js';
import { timeTicks } from '../motion/timeTicks.js';
import { timingProfile } from './timingSettings.js';
import { VIEW_OPTIONS } from './viewOptions.js';

/** The families whose τ the compare overlay varies: the rows' own list (viewOptions.js). */
const COMPARED = /** @type {readonly string[]} */ (VIEW_OPTIONS.find((r) => r.key === 'compare')?.families ?? []);

/** The tensions the compare overlay draws. */
export const COMPARE_TENSIONS = Object.freeze([0, 0.25, 0.5, 0.75, 1]);

/**
 * @typedef {object} Derived everything computed from the document, in one place
 * @property {import('./document.js').Doc} doc the document it was computed from
 * @property {import('../spline/buildSpline.js').Spline} spline coefficients of every segment
 * @property {Float64Array} samples the grain samples [x0, y0, …]
 * @property {Float64Array} bezier 8 numbers per segment
 * @property {import('../spline/createPath.js').Path} path arc length, for the car and hit tests
 * @property {{ tension: number, samples: Float64Array }[] | null} ghosts compare overlay
 * @property {{ curve: string, samples: Float64Array, same: string | null }[] | null} familyGhosts the
 *   other families on the same points; same: the family whose curve it is number for number
 *   (this curve's, or an earlier ghost's), null for a curve of its own
 * @property {(start: import('./document.js').Doc) => number[]} changedSince the segments whose
 *   coefficients differ from those `start` has (all of them when the count differs)
 * @property {() => import('../spline/curvatureComb.js').Comb} comb the curvature comb and κ(s), made on first use
 * @property {() => import('../spline/jointBreaks.js').JointBreak[]} joints the joints that are not G¹
 * @property {() => Float64Array} paramSpeed |P′(u)| at the grain samples (grain + 1 per segment)
 * @property {() => Float64Array} equalLength as many points as there are grain samples, at equal
 *   steps of arc length [x0, y0, …]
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
 * point's own τ, updates only the segments it influences; anything else rebuilds. There is no "needs update" flag to forget:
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
    if (last && last.doc === doc && lastCompare === overlays(view)) return last;
    const local = last && lastCompare === overlays(view) && change ? localChange(last, doc, change) : null;
    if (last && local) {
      updateSamples(last.samples, last.spline, local);
      coefficientsToBezier(last.spline, last.bezier, local);
      updatePath(last.path, local);
      last = {
        ...last,
        doc,
        changed: local,
        ghosts: view.compare && COMPARED.includes(doc.curve) ? ghosts(doc) : null,
        familyGhosts: view.compareFamilies ? familyGhosts(doc, last.samples) : null,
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
      ghosts: view.compare && COMPARED.includes(doc.curve) ? ghosts(doc) : null,
      familyGhosts: view.compareFamilies ? familyGhosts(doc, samples) : null,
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

/** Ticks and comb teeth per segment: enough to draw κ smoothly, few enough for 20 000 points. */
const COMB_PER_SEGMENT = 16;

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
  /** @type {Float64Array | null} */
  let even = null;
  const { spline } = path;
  return {
    comb: () => (comb ??= curvatureComb(path, COMB_PER_SEGMENT)),
    joints: () => (joints ??= jointBreaks(spline)),
    paramSpeed: () => (speed ??= parametricSpeed(spline, doc.grain)),
    equalLength: () => (even ??= equalLength(path, spline.segments * doc.grain)),
    /** @param {import('./document.js').Doc} start */
    changedSince(start) {
      if (starts.doc !== start) {
        starts.doc = start;
        starts.coeffs = buildSpline(start.points, start).coeffs;
      }
      return changedSegments(starts.coeffs, spline.coeffs, spline.segments);
    },
  };
}

/**
 * n + 1 points at equal steps of arc length, both ends included.
 * @param {import('../spline/createPath.js').Path} path @param {number} n
 */
function equalLength(path, n) {
  const out = new Float64Array(2 * (n + 1));
  if (!(path.length > 0)) return out.subarray(0, 0);
  for (let i = 0; i <= n; i++) {
    const p = path.pointAt((i / n) * path.length);
    out[2 * i] = p.x;
    out[2 * i + 1] = p.y;
  }
  return out;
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

/**
 * The compare-families overlay: the curve as each other family draws it on the same points.
 * @param {import('./document.js').Doc} doc @param {Float64Array} samples this curve's
 */
function familyGhosts(doc, samples) {
  const families = /** @type {readonly string[]} */ (CURVE_OPTION.curve.values).filter((f) => f !== doc.curve);
  /** @type {{ curve: string, samples: Float64Array, same: string | null }[]} */
  const out = [];
  const equal = (/** @type {Float64Array} */ a, /** @type {Float64Array} */ b) =>
    a.length === b.length && a.every((v, i) => v === b[i]);
  for (const curve of families) {
    const own = sampleSpline(doc.points, { ...doc, curve: /** @type {any} */ (curve) });
    const twin = equal(own, samples) ? doc.curve : (out.find((g) => g.same === null && equal(own, g.samples))?.curve ?? null);
    out.push({ curve, samples: own, same: twin });
  }
  return out;
}

/** @param {object} o @param {string} key */
const field = (o, key) => /** @type {Record<string, unknown>} */ (o)[key];

/**
 * The compare overlay: the curve at each global τ of COMPARE_TENSIONS, which is what the τ
 * slider would give. Points with their own τ keep it, as they would under the slider. Only for
 * the Cardinal: τ does not enter the other families, whose five ghosts would be the curve itself.
 * @param {import('./document.js').Doc} doc
 */
function ghosts(doc) {
  return COMPARE_TENSIONS.map((tension) => ({ tension, samples: sampleSpline(doc.points, { ...doc, tension }) }));
}
