import { render } from '../render/render.js';
import { createSceneLayers } from '../render/sceneLayers.js';
import { loadCarImage } from './carImage.js';

/**
 * What one animation frame does: draws the canvas from the state and writes the state into the
 * page around it. Nothing is drawn before the canvas has a size.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {HTMLCanvasElement} deps.canvas
 * @param {{ canvasView: () => ReturnType<typeof import('./canvasView.js').createCanvasView> | null }} deps.stage
 * @param {{ current: () => import('../view/camera.js').Camera }} deps.camera what part of the world to draw
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {() => string} deps.lang the words' language (the layers are redrawn when it changes)
 * @param {{ active: () => boolean }} deps.grain whether the grain's samples are shown now
 * @param {Pick<ReturnType<typeof import('./liveChrome.js').createLiveChrome>, 'update'>} deps.chrome
 * @param {Pick<ReturnType<typeof import('./carMotion.js').createCarMotion>, 'actualSpeed' | 'trace'>} deps.motion
 * @param {() => void} deps.requestFrame asks for a frame (when the car's picture has loaded)
 * @returns {() => void}
 */
export function createDrawFrame({ store, derived, canvas, stage, camera, t, lang, grain, chrome, motion, requestFrame }) {
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  const carImage = loadCarImage(requestFrame);
  // While the car plays, the picture it drives over is drawn once (see sceneLayers); an edit
  // redraws everything anyway, so frames of a stopped car draw straight onto the canvas.
  let pathShown = false;
  const layers = createSceneLayers((w, h) => Object.assign(document.createElement('canvas'), { width: w, height: h }));
  return () => {
    const canvasView = stage.canvasView();
    if (!canvasView) return;
    const began = performance.now();
    const state = store.getState();
    const d = derived();
    canvasView.prepare(ctx);
    const { width, height } = canvasView;
    // What a drag has changed so far, for the compare-families overlay.
    const start = state.view.compareFamilies ? store.gestureStart() : null;
    const changed = start && start !== state.doc ? d.changedSince(start) : null;
    const frame = { width, height, camera: camera.current(), t, carImage, grainPreview: grain.active(), changed };
    if (state.car.playing) layers.draw(ctx, state, d, frame, { dpr: canvasView.dpr, lang: lang() });
    else {
      layers.forget();
      render(ctx, state, d, frame);
    }
    const extra = { canUndo: store.canUndo(), canRedo: store.canRedo(), actualSpeed: motion.actualSpeed(), trace: motion.trace };
    chrome.update(state, d, extra);
    // A User Timing entry per frame: npm run bench:ui reads these (and so can devtools).
    performance.measure('cps:frame', { start: began, end: performance.now() });
    // And once, when the path is first on screen: how soon a page is ready (bench:ui, single file).
    if (!pathShown && state.doc.points.length >= 2) {
      pathShown = true;
      performance.mark('cps:path-shown');
    }
  };
}
