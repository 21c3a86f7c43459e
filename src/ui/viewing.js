import { attachViewGestures } from './viewGestures.js';
import { createViewTools } from './viewTools.js';

/**
 * The view's input on the canvas: the wheel, pan and pinch gestures, and the toolbar in the
 * canvas's corner, sharing one hand (the cursor shows it).
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {() => { on: () => boolean, toggle: () => void } | undefined} deps.sketch the Sketch tool (its button is in the toolbar)
 */
export function attachViewing(canvas, { store, camera, toCanvas, sketch }) {
  /** @type {ReturnType<typeof createViewTools> | null} */
  let tools = null;
  const gestures = attachViewGestures(canvas, {
    camera,
    toCanvas,
    onHand: (on) => {
      canvas.classList.toggle('hand', on);
      tools?.update();
    },
  });
  tools = createViewTools(canvas.parentElement ?? canvas, { store, camera, gestures, sketch });
  return { gestures, tools };
}
