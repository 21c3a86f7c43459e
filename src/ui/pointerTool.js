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
 * @param {() => { width: number, height: number }} deps.bounds the canvas's size, CSS px
 * @param {(error: unknown) => void} deps.notify shows a refused edit (limits)
 * @returns {{ dragging: () => boolean, cancelDrag: () => void }} cancelDrag: the drag's edit is undone
 */
export function attachPointerTool(canvas, { store, derived, toCanvas, bounds, notify }) {
  const { actions } = store;
  /** @type {{ id: number, index: number, dx: number, dy: number } | null} */
  let drag = null;
  /** Touch pointers on the canvas: a second one makes the gesture a pinch, not an edit. */
  const touches = new Set();
  /** The point the last press added, so that the double-click it begins does not delete it. */
  let added = { index: -1, time: -Infinity };

  /** @param {PointerEvent} e */
  const radiusOf = (e) => HIT_RADIUS[/** @type {'mouse' | 'pen' | 'touch'} */ (e.pointerType)] ?? HIT_RADIUS.mouse;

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
    try {
      actions.beginGesture();
      const aim = target(store, derived, p, radiusOf(e));
      const { index, grab } = press(store, aim, p);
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
      // Kept on the canvas: a point dropped under the panel (pointer capture follows the pointer
      // off the canvas) could not be seen or grabbed again, and there is no panning yet.
      // The size is the view's, measured on resize: reading clientWidth here would force a layout.
      const { width, height } = bounds();
      const x = Math.min(Math.max(p.x + drag.dx, 0), width);
      const y = Math.min(Math.max(p.y + drag.dy, 0), height);
      try {
        actions.movePoint(drag.index, x, y);
      } catch (err) {
        notify(err);
      }
      performance.measure('cps:drag-input', { start, end: performance.now() });
      return;
    }
    if (drag || e.pointerType === 'touch') return;
    const aim = target(store, derived, p, radiusOf(e));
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

  attachRemoveTool(
    canvas,
    store,
    toCanvas,
    (index, time) => index >= 0 && index === added.index && time - added.time < DOUBLE_CLICK_MS,
  );

  return { dragging: () => drag !== null, cancelDrag };
}

/**
 * Double-click or right-click on a point deletes it. A double-click on empty canvas adds one
 * point (its first click's), as one step: it does not also delete the point it has just made.
 * @param {HTMLCanvasElement} canvas
 * @param {import('../state/store.js').Store} store
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} toCanvas
 * @param {(index: number, time: number) => boolean} justAdded whether point `index` was added by
 *   the press that began this double-click (event time `time`, ms)
 */
function attachRemoveTool(canvas, store, toCanvas, justAdded) {
  /** @param {MouseEvent} e */
  const hitAt = (e) => {
    const p = toCanvas(e);
    const { doc, selected } = store.getState();
    return hitPoint(doc.points, p.x, p.y, HIT_RADIUS.mouse, selected);
  };
  canvas.addEventListener('dblclick', (e) => {
    const hit = hitAt(e);
    if (hit >= 0 && !justAdded(hit, e.timeStamp)) store.actions.deletePoint(hit);
  });
  canvas.addEventListener('contextmenu', (e) => {
    const hit = hitAt(e);
    if (hit < 0) return;
    store.actions.deletePoint(hit);
    e.preventDefault();
  });
}

/** @typedef {{ kind: 'point', index: number } | { kind: 'insert', near: NonNullable<ReturnType<typeof nearestOnCurve>> } | { kind: 'append' }} Aim */

/**
 * What a press at p would do: grab a point, insert into a segment, or append. The same radius
 * decides the hover highlight, so what is highlighted is what a click does.
 * @param {import('../state/store.js').Store} store
 * @param {() => import('../state/derive.js').Derived} derived
 * @param {{x: number, y: number}} p canvas CSS px @param {number} radius CSS px
 * @returns {Aim}
 */
function target(store, derived, p, radius) {
  const { doc, selected } = store.getState();
  const hit = hitPoint(doc.points, p.x, p.y, radius, selected);
  if (hit >= 0) return { kind: 'point', index: hit };
  const near = nearestOnCurve(derived(), p.x, p.y);
  if (near && near.distance <= radius) return { kind: 'insert', near };
  return { kind: 'append' };
}

/**
 * Does what a press aims at, inside the gesture already begun: selects, inserts or appends.
 * @param {import('../state/store.js').Store} store @param {Aim} aim @param {{x: number, y: number}} p
 * @returns {{ index: number, grab: { dx: number, dy: number } }} the point the drag moves, and
 *   where the pointer holds it
 */
function press(store, aim, p) {
  const { actions } = store;
  if (aim.kind === 'point') {
    const q = store.getState().doc.points[aim.index];
    actions.select(aim.index);
    return { index: aim.index, grab: { dx: q.x - p.x, dy: q.y - p.y } };
  }
  if (aim.kind === 'insert') {
    actions.insertPoint(aim.near.segment + 1, aim.near.x, aim.near.y);
    return { index: aim.near.segment + 1, grab: { dx: aim.near.x - p.x, dy: aim.near.y - p.y } };
  }
  actions.addPoint(p.x, p.y);
  return { index: store.getState().doc.points.length - 1, grab: { dx: 0, dy: 0 } };
}
