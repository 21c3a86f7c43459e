import { createCanvasView } from './canvasView.js';

/**
 * The canvas's size in CSS px, before and after it is measured. The canvas view is made late,
 * once the panel is in the page (the panel takes up width); until then the size is the
 * canvas's own box, or 800 × 600 when it has none.
 * @param {HTMLCanvasElement} canvas
 */
export function createStage(canvas) {
  /** @type {ReturnType<typeof createCanvasView> | null} */
  let canvasView = null;
  return {
    /** @returns {{ width: number, height: number }} */
    size: () => ({
      width: canvasView?.width || canvas.clientWidth || 800,
      height: canvasView?.height || canvas.clientHeight || 600,
    }),
    /** The measured canvas, null before `measure`. */
    canvasView: () => canvasView,
    /** Starts keeping the canvas at its container's size. @param {() => void} redraw */
    measure(redraw) {
      canvasView = createCanvasView(canvas, redraw);
      return canvasView;
    },
  };
}
