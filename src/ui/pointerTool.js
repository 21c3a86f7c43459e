import { HIT_RADIUS, hitPoint, nearestOnCurve } from './hitTest.js';

/**
 * Mouse, touch and pen editing on the canvas, with Pointer Events. Handlers only call store
 * actions and ask for a frame; a drag (with what it started: an add or an insert) is one
 * undo gesture, and a press that does not move leaves no undo step.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {(message: string) => void} deps.notify shows a refused edit (limits)
 */
export function attachPointerTool(canvas, { store, derived, toCanvas, notify }) {
  const { actions } = store;
  /** @type {{ id: number, index: number, dx: number, dy: number } | null} */
  let drag = null;

  /** @param {PointerEvent} e */
  const radiusOf = (e) => HIT_RADIUS[/** @type {'mouse' | 'pen' | 'touch'} */ (e.pointerType)] ?? HIT_RADIUS.mouse;

  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 || drag) return;
    canvas.focus({ preventScroll: true });
    const p = toCanvas(e);
    const { doc, selected } = store.getState();
    const radius = radiusOf(e);
    const hit = hitPoint(doc.points, p.x, p.y, radius, selected);
    try {
      actions.beginGesture();
      let index = hit;
      let grab = { dx: 0, dy: 0 };
      if (hit >= 0) {
        actions.select(hit);
        grab = { dx: doc.points[hit].x - p.x, dy: doc.points[hit].y - p.y };
      } else {
        const near = nearestOnCurve(derived(), p.x, p.y);
        if (near && near.distance <= radius) {
          index = near.segment + 1;
          actions.insertPoint(index, near.x, near.y);
          grab = { dx: near.x - p.x, dy: near.y - p.y };
        } else {
          actions.addPoint(p.x, p.y);
          index = store.getState().doc.points.length - 1;
        }
      }
      drag = { id: e.pointerId, index, ...grab };
      canvas.setPointerCapture(e.pointerId);
    } catch (err) {
      actions.endGesture();
      notify(/** @type {Error} */ (err).message);
    }
  });

  canvas.addEventListener('pointermove', (e) => {
    const p = toCanvas(e);
    if (drag && e.pointerId === drag.id) {
      const start = performance.now();
      try {
        actions.movePoint(drag.index, p.x + drag.dx, p.y + drag.dy);
      } catch (err) {
        notify(/** @type {Error} */ (err).message);
      }
      performance.measure('cps:drag-input', { start, end: performance.now() });
      return;
    }
    if (drag || e.pointerType === 'touch') return;
    const near = nearestOnCurve(derived(), p.x, p.y);
    actions.hover(near && near.distance <= 12 ? near.segment : -1);
  });

  /** @param {PointerEvent} e */
  const end = (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    actions.endGesture();
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('pointerleave', () => {
    if (!drag) actions.hover(-1);
  });

  /** Deletes the point under a double-click or a right-click. @param {MouseEvent} e */
  const removeAt = (e) => {
    const p = toCanvas(e);
    const { doc, selected } = store.getState();
    const hit = hitPoint(doc.points, p.x, p.y, HIT_RADIUS.mouse, selected);
    if (hit >= 0) actions.deletePoint(hit);
    return hit >= 0;
  };
  canvas.addEventListener('dblclick', (e) => {
    removeAt(e);
  });
  canvas.addEventListener('contextmenu', (e) => {
    if (removeAt(e)) e.preventDefault();
  });
}
