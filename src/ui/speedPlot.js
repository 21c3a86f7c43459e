import { labSamplesPerFrame } from '../car/labStepping.js';
import { drawSpeedPlot, speedScale } from '../render/drawSpeedPlot.js';

/** The refresh rate the lab's stepping is estimated at, Hz: what rAF runs at on most screens. */
const ASSUMED_HZ = 60;

/**
 * The speed plot on its small HiDPI canvas, with an axis that only grows while the mode and the
 * speed stay the same: points are added every frame and the path may be edited while the car
 * drives, and the scale must not jump.
 * @param {HTMLCanvasElement} plot
 * @param {Window} win
 */
export function createSpeedPlot(plot, win) {
  /** @type {{ mode: string, speed: number, doc: object | null, floor: number, top: number }} */
  let scale = { mode: '', speed: 0, doc: null, floor: 0, top: 0 };
  return {
    /**
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     * @param {import('../car/speedTrace.js').SpeedTrace} trace
     * @param {string} label
     */
    draw(state, derived, trace, label) {
      const width = plot.clientWidth || 300;
      const height = plot.clientHeight || 90;
      const dpr = win.devicePixelRatio || 1;
      if (plot.width !== Math.round(width * dpr)) plot.width = Math.round(width * dpr);
      if (plot.height !== Math.round(height * dpr)) plot.height = Math.round(height * dpr);
      const ctx = /** @type {CanvasRenderingContext2D} */ (plot.getContext('2d'));
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const { mode } = state.car;
      const { speed, kind } = state.doc.timing;
      const lab = mode === 'lab';
      if (scale.mode !== mode || scale.speed !== speed) scale = { mode, speed, doc: null, floor: 0, top: 0 };
      if (scale.doc !== derived.doc) {
        // An edit may widen the samples' gaps (and so the lab's speed): the axis may grow, never shrink.
        const floor = lab ? labSamplesPerFrame(speed) * widestGap(derived.samples) * ASSUMED_HZ : 2 * speed;
        scale = { ...scale, doc: derived.doc, floor: Math.max(scale.floor, floor) };
      }
      scale.top = Math.max(scale.top, speedScale(trace, scale.floor));
      drawSpeedPlot(ctx, trace, { width, height, setSpeed: lab || kind !== 'constant' ? null : speed, top: scale.top, label });
    },
  };
}

/** The widest gap between consecutive samples, px. @param {Float64Array} s */
function widestGap(s) {
  let widest = 0;
  for (let i = 2; i + 1 < s.length; i += 2) widest = Math.max(widest, Math.hypot(s[i] - s[i - 2], s[i + 1] - s[i - 1]));
  return widest;
}
