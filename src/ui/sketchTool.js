import { fittedFamily } from '../export/importPath.js';
import { fitKnots } from '../spline/fitKnots.js';

/** A stroke shorter than this on screen (px) is a click or a tap, not a sketch: it changes nothing (a finger slides further than a mouse). */
const SHORTEST = Object.freeze({ mouse: 4, touch: 12 });
/** A stroke that ends this near its start on screen (px), and is long enough to go round, closes the curve. */
const CLOSES_WITHIN = 12;

/**
 * @typedef {object} SketchFit what a stroke became
 * @property {{ x: number, y: number }[]} points the knots, world units
 * @property {boolean} closed the stroke ended where it began
 * @property {'cardinal' | 'kochanek-bartels' | 'b-spline'} curve the family the knots are for (fittedFamily)
 * @property {number} knots
 * @property {number} maxDeviation px on screen: an upper bound of how far the curve strays from the stroke
 */

/**
 * The Sketch tool: while it is on, a drag with the primary button (a finger, a pen) draws a
 * stroke, and on release the stroke becomes the fewest knots whose curve (the work's τ, ends,
 * α) stays within the tolerance of it, in px on screen (so a stroke is followed as closely at
 * every zoom). The stroke is shown while it is drawn; Escape drops it. The hand, the middle
 * button and a pinch still pan and zoom.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {{ takes: (e: PointerEvent) => boolean }} deps.gestures presses that pan or zoom
 * @param {() => number} deps.tolerance px on screen, > 0
 * @param {(fit: SketchFit, tolerance: number) => void} deps.sketched makes the fit the work (may throw: shown by the caller)
 * @param {() => void} deps.onSwitch the tool was switched on or off (the button, the cursor)
 */
export function attachSketchTool(canvas, { store, camera, toCanvas, gestures, tolerance, sketched, onSwitch }) {
  let on = false;
  /** @type {{ id: number, xy: number[], touch: boolean } | null} */
  let stroke = null;
  const show = () => store.actions.showStroke(stroke ? Float64Array.from(stroke.xy) : null);
  const drop = () => {
    stroke = null;
    show();
  };
  const add = (/** @type {{ clientX: number, clientY: number }} */ e) => {
    const p = camera.toWorld(toCanvas(e));
    stroke?.xy.push(p.x, p.y);
  };

  canvas.addEventListener('pointerdown', (e) => {
    // A second finger makes the gesture a pinch: the stroke it interrupts is dropped, not fitted.
    if (stroke && e.pointerId !== stroke.id) return drop();
    if (!on || e.button !== 0 || gestures.takes(e)) return;
    stroke = { id: e.pointerId, xy: [], touch: e.pointerType === 'touch' };
    add(e);
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // No capture (the pointer is already gone): its up or cancel still ends the stroke.
    }
    show();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!stroke || e.pointerId !== stroke.id) return;
    // A release that never came (it happened over another window): the stroke ends there.
    if (e.pointerType === 'mouse' && (e.buttons & 1) === 0) return end();
    // Every position the pointer reported since the last event, not only the last one (a
    // script's event reports none).
    const coalesced = e.getCoalescedEvents?.();
    for (const c of coalesced?.length ? coalesced : [e]) add(c);
    show();
  });
  canvas.addEventListener('pointerup', (e) => {
    if (stroke && e.pointerId === stroke.id) end();
  });
  /** The stroke is done: it becomes knots. */
  function end() {
    if (!stroke) return;
    const { xy, touch } = stroke;
    drop();
    finish(xy, touch ? SHORTEST.touch : SHORTEST.mouse);
  }
  canvas.addEventListener('pointercancel', (e) => {
    if (stroke && e.pointerId === stroke.id) drop();
  });
  canvas.ownerDocument.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && stroke) drop();
  });

  /** The stroke as knots, made the work. @param {number[]} xy world units @param {number} shortest px on screen */
  function finish(xy, shortest) {
    const zoom = camera.current().zoom;
    const screen = (/** @type {number} */ i, /** @type {number} */ j) => Math.hypot(xy[i] - xy[j], xy[i + 1] - xy[j + 1]) * zoom;
    let length = 0;
    for (let i = 2; i < xy.length; i += 2) length += screen(i, i - 2);
    if (length < shortest) return;
    const closed = length > 4 * CLOSES_WITHIN && screen(0, xy.length - 2) <= CLOSES_WITHIN;
    const { tension, continuity, bias, ends, alpha, curve: family } = store.getState().doc;
    const curve = fittedFamily(family);
    const px = tolerance();
    const fit = fitKnots(xy, { curve, tension, continuity, bias, ends, alpha, closed, tolerance: px / zoom });
    sketched({ points: fit.points, closed, curve, knots: fit.points.length, maxDeviation: fit.maxDeviation * zoom }, px);
  }

  return {
    /** Whether the tool is on. */
    on: () => on,
    /** A press the tool takes (pointerTool leaves it alone). @param {PointerEvent} e */
    takes: (e) => on && e.button === 0 && !gestures.takes(e),
    /** Switches the tool on or off (a stroke being drawn is dropped). */
    toggle() {
      on = !on;
      if (stroke) drop();
      canvas.classList.toggle('sketch', on);
      onSwitch();
    },
  };
}
