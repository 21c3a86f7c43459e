import { HIT_RADIUS, hitPoint, nearestOnCurve } from './hitTest.js';

/** A second click on the point the first click of a double-click added comes within this (ms). */
const DOUBLE_CLICK_MS = 600;

/**
 * Mouse, touch and pen editing on the canvas, with Pointer Events. Handlers only call store
 * actions and ask for a frame; a drag (with what it started: an add or an insert) is one
 * undo gesture, and a press that does not move leaves no undo step. One radius decides both
 * what is highlighted under the pointer and what a press there does, so the highlight never
 * promises an insert that a click would not make.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {(error: unknown) => void} deps.notify shows a refused edit (limits)
 * @returns {{ dragging: () => boolean }}
 */
export function attachPointerTool(canvas, { store, derived, toCanvas, notify }) {
  const { actions } = store;
  /** @type {{ id: number, index: number, dx: number, dy: number } | null} */
  let drag = null;
  /** Touch pointers on the canvas: a second one makes the gesture a pinch, not an edit. */
  const touches = new Set();
  /** The point the last press added, so that the double-click it begins does not delete it. */
  let added = { index: -1, time: -Infinity };

  /** @param {PointerEvent} e */
  const radiusOf = (e) => HIT_RADIUS[/** @type {'mouse' | 'pen' | 'touch'} */ (e.pointerType)] ?? HIT_RADIUS.mouse;

  /**
   * What a press at p would do: grab a point, insert into a segment, or append.
   * @param {{x: number, y: number}} p @param {number} radius
   * @returns {{ kind: 'point', index: number } | { kind: 'insert', near: NonNullable<ReturnType<typeof nearestOnCurve>> }
   *   | { kind: 'append' }}
   */
  function target(p, radius) {
    const { doc, selected } = store.getState();
    const hit = hitPoint(doc.points, p.x, p.y, radius, selected);
    if (hit >= 0) return { kind: 'point', index: hit };
    const near = nearestOnCurve(derived(), p.x, p.y);
    if (near && near.distance <= radius) return { kind: 'insert', near };
    return { kind: 'append' };
  }

  canvas.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'touch') {
      touches.add(e.pointerId);
      if (touches.size > 1) {
        cancelDrag();
        return;
      }
    }
    if (e.button !== 0 || drag) return;
    canvas.focus({ preventScroll: true });
    const p = toCanvas(e);
    const { doc } = store.getState();
    try {
      actions.beginGesture();
      const aim = target(p, radiusOf(e));
      let index, grab;
      if (aim.kind === 'point') {
        index = aim.index;
        actions.select(index);
        grab = { dx: doc.points[index].x - p.x, dy: doc.points[index].y - p.y };
      } else if (aim.kind === 'insert') {
        index = aim.near.segment + 1;
        actions.insertPoint(index, aim.near.x, aim.near.y);
        grab = { dx: aim.near.x - p.x, dy: aim.near.y - p.y };
      } else {
        actions.addPoint(p.x, p.y);
        index = store.getState().doc.points.length - 1;
        grab = { dx: 0, dy: 0 };
      }
      if (aim.kind !== 'point') added = { index, time: e.timeStamp };
      drag = { id: e.pointerId, index, ...grab };
    } catch (err) {
      actions.endGesture();
      notify(err);
      return;
    }
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // No capture (the pointer is already gone): the drag still ends on this pointer's up,
      // cancel or lost capture, so it cannot stay stuck.
    }
  });

  canvas.addEventListener('pointermove', (e) => {
    const p = toCanvas(e);
    if (drag && e.pointerId === drag.id) {
      const start = performance.now();
      try {
        actions.movePoint(drag.index, p.x + drag.dx, p.y + drag.dy);
      } catch (err) {
        notify(err);
      }
      performance.measure('cps:drag-input', { start, end: performance.now() });
      return;
    }
    if (drag || e.pointerType === 'touch') return;
    const aim = target(p, radiusOf(e));
    actions.hover(aim.kind === 'insert' ? aim.near.segment : -1);
  });

  /** A pinch or a lost pointer: the drag's edit is undone and leaves no step. */
  function cancelDrag() {
    if (!drag) return;
    if (canvas.hasPointerCapture(drag.id)) canvas.releasePointerCapture(drag.id);
    drag = null;
    added = { index: -1, time: -Infinity };
    actions.cancelGesture();
  }

  /** @param {PointerEvent} e */
  const end = (e) => {
    touches.delete(e.pointerId);
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    actions.endGesture();
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('lostpointercapture', end);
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
    // A double-click on empty canvas adds one point (its first click's), as one step: it
    // does not also delete the point it has just made.
    const p = toCanvas(e);
    const hit = hitPoint(store.getState().doc.points, p.x, p.y, HIT_RADIUS.mouse, store.getState().selected);
    if (hit >= 0 && hit === added.index && e.timeStamp - added.time < DOUBLE_CLICK_MS) return;
    removeAt(e);
  });
  canvas.addEventListener('contextmenu', (e) => {
    if (removeAt(e)) e.preventDefault();
  });

  return { dragging: () => drag !== null };
}
