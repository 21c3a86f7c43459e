import { drawProfilePlot } from '../render/drawProfilePlot.js';
import { subscript } from '../render/drawGuides.js';
import { h } from './dom.js';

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
  const at = breaks.map((b) => comb.s[Math.min(comb.s.length - 1, b.joint * per)] ?? 0);
  const text = { title: t('plot.curvature'), x: t('plot.arcLength'), y: t('plot.curvatureAxis') };
  drawProfilePlot(context(canvas), SIZE, { xs: comb.s, ys: comb.kappa, perSegment: per, breaks: at, least: 0.002 }, text);
  // One sentence per kind of break, naming each joint with its turn: "p₁ (21°), p₂ (89°)".
  const words = [true, false].flatMap((vanishes) => {
    const these = breaks.filter((b) => b.vanishes === vanishes);
    if (these.length === 0) return [];
    const points = these.map((b) => `p${subscript(b.joint)} (${Math.round(b.angle)}°)`).join(t('joint.list'));
    return [h('li', { text: t(vanishes ? 'joint.vanishes' : 'joint.reverses', { points }) })];
  });
  list.replaceChildren(...(words.length > 0 ? words : [h('li', { text: t('joint.none') })]));
}

/**
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {HTMLCanvasElement} canvas @param {import('../state/derive.js').Derived} derived
 */
function drawSpeed(t, canvas, derived) {
  const speed = derived.paramSpeed();
  const grain = derived.doc.grain;
  const per = grain + 1;
  const xs = Float64Array.from(speed, (_, i) => Math.floor(i / per) + (i % per) / grain);
  const text = { title: t('plot.paramSpeed'), x: t('plot.u'), y: t('plot.paramSpeedAxis') };
  drawProfilePlot(context(canvas), SIZE, { xs, ys: speed, perSegment: per }, text);
}

/** The canvas's context at the device's pixel ratio. @param {HTMLCanvasElement} canvas */
function context(canvas) {
  const dpr = window.devicePixelRatio || 1;
  if (canvas.width !== SIZE.width * dpr) canvas.width = SIZE.width * dpr;
  if (canvas.height !== SIZE.height * dpr) canvas.height = SIZE.height * dpr;
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  return ctx;
}
