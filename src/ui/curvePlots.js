import { drawProfilePlot } from '../render/drawProfilePlot.js';
import { subscript } from '../render/drawGuides.js';
import { h } from './dom.js';

/** Joints named in a sentence at most; the rest are counted ("and 17 more"). */
const MAX_NAMED = 12;

/** The plots' size, CSS px. */
const SIZE = Object.freeze({ width: 300, height: 140 });

/**
 * The matrix panel's two views of the curve along its length: κ(s) (with the comb) and the
 * parametric speed |P′(u)| (with the equal-u ticks), each shown while its overlay is on, and
 * the joints that are not G¹ in words. Redrawn only when the curve or the toggles change.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
export function createCurvePlots(t) {
  const canvas = () => /** @type {HTMLCanvasElement} */ (h('canvas', { class: 'basis-plot', role: 'img' }));
  const curvature = canvas();
  const speed = canvas();
  curvature.setAttribute('data-plot', 'curvature');
  curvature.setAttribute('aria-label', t('plot.curvature'));
  speed.setAttribute('data-plot', 'param-speed');
  speed.setAttribute('aria-label', t('plot.paramSpeed'));
  const joints = h('ul', { class: 'hint', 'data-plot': 'joints' });
  const combPart = h('div', { hidden: true }, [curvature, joints]);
  const speedPart = h('div', { hidden: true }, [speed]);
  const element = h('div', {}, [combPart, speedPart]);
  let last = '';
  /** @type {object | null} */
  let shownDoc = null;
  return {
    element,
    /** @param {import('../state/store.js').State} state @param {import('../state/derive.js').Derived} derived */
    update(state, derived) {
      const { showComb, showParam } = state.view;
      const key = `${showComb}|${showParam}`;
      if (key === last && derived.doc === shownDoc) return;
      last = key;
      shownDoc = derived.doc;
      combPart.hidden = !showComb;
      speedPart.hidden = !showParam;
      if (showComb) drawCurvature(t, curvature, derived, joints);
      if (showParam) drawSpeed(t, speed, derived);
    },
  };
}

/**
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {HTMLCanvasElement} canvas @param {import('../state/derive.js').Derived} derived @param {HTMLElement} list
 */
function drawCurvature(t, canvas, derived, list) {
  const comb = derived.comb();
  const breaks = derived.joints();
  const per = comb.perSegment + 1;
  const at = jointDistances(comb, breaks);
  const text = { title: t('plot.curvature'), x: t('plot.arcLength'), y: t('plot.curvatureAxis') };
  const ctx = context(canvas);
  if (ctx) drawProfilePlot(ctx, SIZE, { xs: comb.s, ys: comb.kappa, perSegment: per, breaks: at, least: 0.002 }, text);
  // One sentence per kind of break, naming each joint with its turn: "p₁ (21°), p₂ (89°)".
  const words = /** @type {const} */ (['vanishes', 'oneSided', 'corner']).flatMap((kind) => {
    const these = breaks.filter((b) => b.kind === kind);
    if (these.length === 0) return [];
    const named = these.slice(0, MAX_NAMED).map((b) => `p${subscript(b.joint)} (${Math.round(b.angle)}°)`);
    if (these.length > MAX_NAMED) named.push(t('joint.more', { count: these.length - MAX_NAMED }));
    return [h('li', { text: t(`joint.${kind}`, { points: named.join(t('joint.list')) }) })];
  });
  list.replaceChildren(...(words.length > 0 ? words : [h('li', { text: t('joint.none') })]));
}

/**
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {HTMLCanvasElement} canvas @param {import('../state/derive.js').Derived} derived
 */
function drawSpeed(t, canvas, derived) {
  const speed = derived.paramSpeed();
  // Steps per segment: the grain, or fewer on a long path (the derived data's budget).
  const per = derived.spline.segments > 0 ? speed.length / derived.spline.segments : 1;
  const steps = Math.max(1, per - 1);
  const xs = Float64Array.from(speed, (_, i) => Math.floor(i / per) + (i % per) / steps);
  const text = { title: t('plot.paramSpeed'), x: t('plot.u'), y: t('plot.paramSpeedAxis') };
  const ctx = context(canvas);
  if (ctx) drawProfilePlot(ctx, SIZE, { xs, ys: speed, perSegment: per }, text);
}

/**
 * The canvas's context at the device's pixel ratio, or null where there is none (a DOM without
 * canvas, as in the unit tests: the words are written all the same).
 * @param {HTMLCanvasElement} canvas
 */
function context(canvas) {
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== SIZE.width * dpr) canvas.width = SIZE.width * dpr;
  if (canvas.height !== SIZE.height * dpr) canvas.height = SIZE.height * dpr;
  const ctx = canvas.getContext('2d');
  ctx?.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}

/**
 * Where each joint that is not G¹ lies along the κ(s) plot: the arc length at the start of its
 * segment, as the comb sampled it.
 * @param {import('../spline/curvatureComb.js').Comb} comb
 * @param {readonly { joint: number }[]} breaks
 * @returns {number[]} px from the start of the path
 */
export function jointDistances(comb, breaks) {
  const per = comb.perSegment + 1;
  return breaks.map((b) => comb.s[Math.min(comb.s.length - 1, b.joint * per)] ?? 0);
}
