import { attachClipboard } from './clipboard.js';
import { attachKeyboard } from './keyboard.js';
import { attachPointerTool } from './pointerTool.js';
import { attachSketchTool } from './sketchTool.js';
import { attachViewing } from './viewing.js';

/**
 * Everything a user does on the canvas, once it has a size: the first view (camera.start), the
 * view's gestures and toolbar, pointer editing, the Sketch tool, the keys, and copy and paste of points. The view's gestures are attached
 * first, so a press that pans is known before editing looks at it.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {() => { width: number, height: number }} deps.size the canvas, CSS px
 * @param {unknown} deps.savedOn the canvas size the autosave was made on (extra.canvas), if any
 * @param {(error: unknown) => void} deps.refused says why an edit was refused
 * @param {(text: string) => void} [deps.notify] says what an action did (copied, pasted)
 * @param {() => void} deps.togglePlay
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {Window} deps.win
 * @param {() => number} deps.sketchTolerance px on screen
 * @param {(fit: import('./sketchTool.js').SketchFit, tolerance: number) => void} deps.sketched makes a sketch the work
 */
export function attachCanvasInput(canvas, deps) {
  const { store, derived, camera, toCanvas, size, savedOn, refused, togglePlay, t, win } = deps;
  /** @type {ReturnType<typeof attachSketchTool> | undefined} */
  let sketch;
  const viewing = attachViewing(canvas, { store, camera, toCanvas, sketch: () => sketch });
  const { gestures } = viewing;
  const sketched = (/** @type {import('./sketchTool.js').SketchFit} */ fit, /** @type {number} */ px) => {
    try {
      deps.sketched(fit, px);
    } catch (e) {
      refused(e);
    }
  };
  sketch = attachSketchTool(canvas, {
    store,
    camera,
    toCanvas,
    gestures,
    tolerance: deps.sketchTolerance,
    sketched,
    onSwitch: () => viewing.tools.update(),
  });
  viewing.tools.rebuild(t);
  // The first view once the toolbar is there: a fit keeps the path clear of its buttons.
  camera.start(/** @type {{ width?: unknown, height?: unknown } | null} */ (savedOn ?? null));
  // While the Sketch tool is on, presses draw: no point is added, moved, highlighted or deleted
  // (a double-click is two short strokes), as while the hand is on.
  const drawing = sketch;
  const editing = {
    ...gestures,
    takes: (/** @type {PointerEvent} */ e) => gestures.takes(e) || drawing.takes(e),
    hand: () => gestures.hand() || drawing.on(),
  };
  const pointer = attachPointerTool(canvas, {
    store,
    derived,
    toCanvas,
    bounds: size,
    camera,
    gestures: editing,
    notify: refused,
    win,
  });
  attachKeyboard(canvas, store, refused, { ...pointer, derived, togglePlay, camera, gestures, sketch });
  attachClipboard(canvas.ownerDocument, { store, camera, refused, notify: deps.notify, t });
  return viewing;
}
