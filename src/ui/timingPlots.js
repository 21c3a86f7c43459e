import { carTime } from '../car/advance.js';
import { labSamplesPerFrame } from '../car/labStepping.js';
import { sampleTiming } from '../motion/sampleTiming.js';
import { drawDistanceNow, drawDistancePlot } from '../render/drawDistancePlot.js';
import { drawSpeedNow, drawSpeedPlot } from '../render/drawSpeedPlot.js';
import { createPlotLayer } from './plotLayer.js';

/** No speeds traced: the plot's base shows none (they are drawn over it each frame). */
const NO_TRACE = /** @type {import('../car/speedTrace.js').SpeedTrace} */ (/** @type {unknown} */ ({ forEach() {} }));

/** The refresh rate the lab's stepping is estimated at, Hz: what rAF runs at on most screens. */
const ASSUMED_HZ = 60;

/**
 * The car panel's two plots on their HiDPI canvases: distance against time s(t) and speed
 * against distance v(s), with the car marked. A click on s(t) puts the car at that time, on
 * v(s) at that distance. The timing is sampled once per timing; the speed axis only grows
 * while the mode and the timing stay the same (points are traced every frame, the path may be
 * edited while the car drives, and the axis must not jump).
 * @param {{ distance: HTMLCanvasElement, speed: HTMLCanvasElement }} canvases
 * @param {Window} win
 * @param {{ scrub: (fraction: number) => void, scrubTime: (time: number, fraction: number) => void }} on
 */
export function createTimingPlots(canvases, win, on) {
  /** @type {{ timing: import('../motion/createTiming.js').Timing | null, samples: ReturnType<typeof sampleTiming> | null, length: number }} */
  let shown = { timing: null, samples: null, length: 0 };
  /** @type {{ key: unknown, doc: object | null, floor: number, top: number }} */
  let axis = { key: null, doc: null, floor: 0, top: 0 };
  /** @type {{ distance: import('../render/plotAxes.js').PlotScale | null, speed: import('../render/plotAxes.js').PlotScale | null }} */
  const scales = { distance: null, speed: null };
  // Sizes from a ResizeObserver, so a frame never reads layout after the panel's writes; a
  // collapsed section's plots (size 0) are not drawn.
  const sizes = new Map();
  const observer =
    typeof ResizeObserver === 'function'
      ? new ResizeObserver((entries) => {
          for (const e of entries) sizes.set(e.target, { width: e.contentRect.width, height: e.contentRect.height });
        })
      : null;
  for (const c of [canvases.distance, canvases.speed]) observer?.observe(c);
  /** @param {HTMLCanvasElement} c */
  const sizeOf = (c) => sizes.get(c) ?? { width: c.clientWidth, height: c.clientHeight };
  const layers = { distance: createPlotLayer(canvases.distance, win), speed: createPlotLayer(canvases.speed, win) };

  canvases.distance.addEventListener('click', (e) => {
    const { timing, length } = shown;
    if (!scales.distance || !timing || !(length > 0)) return;
    const time = Math.min(timing.duration, Math.max(0, scales.distance.xValue(offsetX(canvases.distance, e))));
    on.scrubTime(time, timing.distanceAt(time) / length);
  });
  canvases.speed.addEventListener('click', (e) => {
    if (!scales.speed || !(shown.length > 0)) return;
    on.scrub(Math.min(1, Math.max(0, scales.speed.xValue(offsetX(canvases.speed, e)) / shown.length)));
  });

  return {
    /**
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     * @param {import('../car/speedTrace.js').SpeedTrace} trace
     * @param {(key: string) => string} t
     */
    draw(state, derived, trace, t) {
      const lab = state.car.mode === 'lab';
      const timing = derived.timing();
      const length = derived.path.length;
      if (shown.timing !== timing) shown = { timing, samples: sampleTiming(timing, length), length };
      const samples = /** @type {ReturnType<typeof sampleTiming>} */ (shown.samples);
      const tau = carTime(state.car, derived.path, timing);
      const distance = state.car.fraction * length;
      if (canvases.distance.hidden !== lab) canvases.distance.hidden = lab;
      if (!lab && sizeOf(canvases.distance).width > 0) {
        const now = length > 0 ? { time: tau, distance } : null;
        const text = { title: t('plot.distance'), x: t('plot.axis.time'), y: t('plot.axis.distance') };
        const data = { samples, duration: timing.duration, now: null };
        scales.distance = layers.distance.draw(
          sizeOf(canvases.distance),
          [samples, timing.duration, text.title, text.x, text.y],
          (ctx, frame) => drawDistancePlot(ctx, frame, data, text),
          (ctx, scale) => drawDistanceNow(ctx, scale, now),
        );
      }
      axis = speedAxis(axis, state, derived, samples, trace, lab);
      if (!(sizeOf(canvases.speed).width > 0)) return;
      const now = length > 0 && !lab ? { distance, speed: timing.speedAt(distance) } : null;
      const text = { title: t('plot.speed'), x: t('plot.axis.distance'), y: t('plot.axis.speed') };
      const profile = lab ? null : samples;
      const data = { samples: profile, trace: NO_TRACE, length, top: axis.top, now: null };
      scales.speed = layers.speed.draw(
        sizeOf(canvases.speed),
        [profile, length, axis.top, text.title, text.x, text.y],
        (ctx, frame) => drawSpeedPlot(ctx, frame, data, text),
        (ctx, scale) => drawSpeedNow(ctx, scale, { trace, length, now }),
      );
    },
  };
}

/**
 * The speed axis's top, px/s: at least a tenth above the set profile's fastest (or, in the lab's
 * mode, what its stepping can reach: N samples a frame across the widest sample gap at 60 Hz),
 * and the fastest speed traced; never shrinking while the timing stays (the plot rounds it up
 * to a whole tick).
 * @param {{ key: unknown, doc: object | null, floor: number, top: number }} axis
 * @param {import('../state/store.js').State} state @param {import('../state/derive.js').Derived} derived
 * @param {ReturnType<typeof sampleTiming>} samples @param {import('../car/speedTrace.js').SpeedTrace} trace
 * @param {boolean} lab
 */
function speedAxis(axis, state, derived, samples, trace, lab) {
  const key = lab ? `lab:${state.doc.timing.speed}` : state.doc.timing;
  let next = axis.key === key ? axis : { key, doc: null, floor: 0, top: 0 };
  if (next.doc !== derived.doc) {
    // An edit may widen the samples' gaps (and so the lab's speed): the axis may grow, never shrink.
    const speed = state.doc.timing.speed;
    const floor = lab ? labSamplesPerFrame(speed) * widestGap(derived.samples) * ASSUMED_HZ : 1.1 * samples.topSpeed;
    next = { ...next, doc: derived.doc, floor: Math.max(next.floor, floor) };
  }
  let top = Math.max(next.floor, next.top, 1);
  trace.forEach((_, v) => {
    if (v > top) top = v;
  });
  return { ...next, top };
}

/**
 * CSS px of a click from the left of the canvas's content box (inside its border, where it draws).
 * @param {HTMLCanvasElement} canvas @param {MouseEvent} e
 */
function offsetX(canvas, e) {
  const rect = canvas.getBoundingClientRect();
  const border = canvas.clientLeft || 0;
  const inner = rect.width - 2 * border;
  const scale = inner > 0 ? (canvas.clientWidth || inner) / inner : 1;
  return (e.clientX - rect.left - border) * scale;
}

/** The widest gap between consecutive samples, px. @param {Float64Array} s */
function widestGap(s) {
  let widest = 0;
  for (let i = 2; i + 1 < s.length; i += 2) widest = Math.max(widest, Math.hypot(s[i] - s[i - 2], s[i + 1] - s[i - 1]));
  return widest;
}
