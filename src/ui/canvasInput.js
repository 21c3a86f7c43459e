import { attachClipboard } from './clipboard.js';
import { attachKeyboard } from './keyboard.js';
import { attachPointerTool } from './pointerTool.js';
import { attachViewing } from './viewing.js';

/**
 * Everything a user does on the canvas, once it has a size: the first view (camera.start), the
 * view's gestures and toolbar, pointer editing, the keys, and copy and paste of points. The view's gestures are attached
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
 * @param {() => void} deps.togglePlay
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {Window} deps.win
 */
export function attachCanvasInput(canvas, { store, derived, camera, toCanvas, size, savedOn, refused, togglePlay, t, win }) {
  camera.start(/** @type {{ width?: unknown, height?: unknown } | null} */ (savedOn ?? null));
  const viewing = attachViewing(canvas, { store, camera, toCanvas });
  viewing.tools.rebuild(t);
  const { gestures } = viewing;
  const pointer = attachPointerTool(canvas, { store, derived, toCanvas, bounds: size, camera, gestures, notify: refused, win });
  attachKeyboard(canvas, store, refused, { ...pointer, derived, togglePlay, camera, gestures });
  attachClipboard(canvas.ownerDocument, { store, camera, refused });
  return viewing;
}
