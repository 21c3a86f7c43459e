import {
  buildSpline,
  coefficientsToBezier,
  createPathFromSpline,
  moveSplinePoint,
  sampleBuilt,
  sampleSpline,
  updatePath,
  updateSamples,
} from '../spline/index.js';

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
 * @property {number[] | null} changed segments changed by the last update, null after a rebuild
 */

/**
 * Keeps the derived data in step with the state. A move of one point updates only the
 * segments it influences; anything else rebuilds. There is no "needs update" flag to forget:
 * the result is always computed from the state it is given.
 * @returns {(state: import('./store.js').State, change?: import('./store.js').Change) => Derived}
 */
export function createDeriver() {
  /** @type {Derived | null} */
  let last = null;
  let lastCompare = false;

  return function derive(state, change) {
    const { doc, view } = state;
    if (last && last.doc === doc && lastCompare === view.compare) return last;
    if (last && change?.kind === 'move' && onlyMoved(last.doc, doc, change.index) && lastCompare === view.compare) {
      const p = doc.points[change.index];
      const changed = moveSplinePoint(last.spline, change.index, p.x, p.y);
      updateSamples(last.samples, last.spline, changed);
      coefficientsToBezier(last.spline, last.bezier, changed);
      updatePath(last.path, changed);
      last = { ...last, doc, changed, ghosts: view.compare ? ghosts(doc) : null };
      return last;
    }
    const spline = buildSpline(doc.points, doc);
    last = {
      doc,
      spline,
      samples: sampleBuilt(spline),
      bezier: coefficientsToBezier(spline),
      path: createPathFromSpline(spline),
      ghosts: view.compare ? ghosts(doc) : null,
      changed: null,
    };
    lastCompare = view.compare;
    return last;
  };
}

/**
 * True when `next` differs from `prev` in the position of point `index` alone (the derived
 * data may have skipped states, so this is checked, not assumed; points are shared frozen
 * objects, so comparing references is enough and cheap).
 * @param {import('./document.js').Doc} prev @param {import('./document.js').Doc} next
 * @param {number} index
 */
function onlyMoved(prev, next, index) {
  if (prev.points.length !== next.points.length) return false;
  for (let i = 0; i < next.points.length; i++) if (i !== index && prev.points[i] !== next.points[i]) return false;
  return (
    prev.tension === next.tension &&
    prev.grain === next.grain &&
    prev.closed === next.closed &&
    prev.ends === next.ends &&
    prev.alpha === next.alpha
  );
}

/** @param {import('./document.js').Doc} doc */
function ghosts(doc) {
  return COMPARE_TENSIONS.map((tension) => ({ tension, samples: sampleSpline(doc.points, { ...doc, tension }) }));
}
