import { createAutoScroll } from './autoScroll.js';
import { createSnapping } from './snapping.js';
import { HIT_RADIUS, hitPoint, nearestOnCurve } from './hitTest.js';

/** A second click on the point the first click of a double-click added comes within this (ms). */
const DOUBLE_CLICK_MS = 600;

/**
 * Mouse, touch and pen editing on the canvas, with Pointer Events. Handlers only call store
 * actions and ask for a frame; a drag (with what it started: an add or an insert) is one
 * undo gesture, and a press that does not move leaves no undo step. One radius decides both
 * what is highlighted under the pointer and what a press there does, so the highlight never
 * promises an insert that a click would not make. Everything is aimed in world units through
 * the camera, with the radius on screen (a handle is as easy to grab at every zoom).
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {() => { width: number, height: number }} deps.bounds the canvas's size, CSS px
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {{ takes: (e: PointerEvent) => boolean }} deps.gestures presses that pan or zoom, not edit
 * @param {(error: unknown) => void} deps.notify shows a refused edit (limits)
 * @param {Pick<Window, 'requestAnimationFrame' | 'cancelAnimationFrame'>} deps.win for the auto-scroll
 * @returns {{ dragging: () => boolean, cancelDrag: () => void }} cancelDrag: the drag's edit is undone
 */
export function attachPointerTool(canvas, { store, derived, toCanvas, bounds, camera, gestures, notify, win }) {
  const { actions } = store;
  /** @type {{ id: number, index: number, adding: boolean, dx: number, dy: number } | null} */
  let drag = null;
  const snapping = createSnapping(store, camera);
  /** Ctrl or Cmd held at the last pointer event: snapping is suspended. */
  let free = false;
  const scroll = createAutoScroll({ win, size: bounds, pan: camera.panBy, dragTo });
  /** Touch pointers on the canvas: a second one makes the gesture a pinch, not an edit. */
  const touches = new Set();
  /** The point the last press added, so that the double-click it begins does not delete it. */
  let added = { index: -1, time: -Infinity };

  /** @param {PointerEvent} e */
  const radiusOf = (e) => worldRadius(e.pointerType, camera);

  /** Moves the dragged point to where the pointer holds it, at a canvas point. @param {{x: number, y: number}} at */
  function dragTo(at) {
    if (!drag) return;
    const w = camera.toWorld(at);
    const p = snapping.place({ x: w.x + drag.dx, y: w.y + drag.dy }, drag.index, drag.adding, free);
    try {
      actions.movePoint(drag.index, p.x, p.y);
    } catch (err) {
      notify(err);
    }
  }

  canvas.addEventListener('pointerdown', (e) => {
    if (secondTouch(touches, e)) {
      cancelDrag();
      return;
    }
    if (e.button !== 0 || drag || gestures.takes(e)) return;
    canvas.focus({ preventScroll: true });
    free = e.ctrlKey || e.metaKey;
    const place = (/** @type {{x: number, y: number}} */ p) => snapping.place(p, -1, true, free);
    const pressed = begin(store, derived, camera.toWorld(toCanvas(e)), radiusOf(e), notify, place);
    if (!pressed) return;
    const { aim, index, grab } = pressed;
    if (aim.kind !== 'point') added = { index, time: e.timeStamp };
    drag = { id: e.pointerId, index, adding: aim.kind === 'append', ...grab };
    capture(canvas, e.pointerId);
  });

  canvas.addEventListener('pointermove', (e) => {
    const s = toCanvas(e);
    if (drag && e.pointerId === drag.id) {
      const start = performance.now();
      free = e.ctrlKey || e.metaKey;
      // Pointer capture follows the pointer off the canvas (under the panel, off the window): the
      // point stays at the edge and the view scrolls along, so it is never dropped out of reach.
      scroll.follow(s);
      performance.measure('cps:drag-input', { start, end: performance.now() });
      return;
    }
    if (drag || e.pointerType === 'touch' || gestures.takes(e)) return;
    const aim = target(store, derived, camera.toWorld(s), radiusOf(e));
    actions.hover(aim.kind === 'insert' ? aim.near.segment : -1);
  });

  /** A pinch or a lost pointer: the drag's edit is undone and leaves no step. */
  function cancelDrag() {
    if (!drag) return;
    if (canvas.hasPointerCapture(drag.id)) canvas.releasePointerCapture(drag.id);
    drag = null;
    scroll.stop();
    snapping.clear();
    added = { index: -1, time: -Infinity };
    actions.cancelGesture();
  }

  /** @param {PointerEvent} e */
  const end = (e) => {
    touches.delete(e.pointerId);
    if (!drag || e.pointerId !== drag.id) return;
    drag = null;
    scroll.stop();
    snapping.clear();
    actions.endGesture();
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
  };
  for (const type of /** @type {const} */ (['pointerup', 'pointercancel', 'lostpointercapture']))
    canvas.addEventListener(type, end);
  canvas.addEventListener('pointerleave', () => {
    if (!drag) actions.hover(-1);
  });

  attachRemoveTool(
    canvas,
    store,
    (e) => ({ at: camera.toWorld(toCanvas(e)), radius: worldRadius('mouse', camera) }),
    (index, time) => index >= 0 && index === added.index && time - added.time < DOUBLE_CLICK_MS,
  );

  return { dragging: () => drag !== null, cancelDrag };
}

/**
 * Counts a touch down; true when it is the second finger on the canvas (a pinch begins).
 * @param {Set<number>} touches ids of the touches down @param {PointerEvent} e
 */
function secondTouch(touches, e) {
  if (e.pointerType !== 'touch') return false;
  touches.add(e.pointerId);
  return touches.size > 1;
}

/**
 * Begins a press's gesture and does what it aims at; a refused edit ends the gesture and says why.
 * @param {import('../state/store.js').Store} store @param {() => import('../state/derive.js').Derived} derived
 * @param {{x: number, y: number}} p world units @param {number} radius world units
 * @param {(error: unknown) => void} notify
 * @param {(p: {x: number, y: number}) => {x: number, y: number}} place where an appended point goes (snapping)
 * @returns {{ aim: Aim, index: number, grab: { dx: number, dy: number } } | null}
 */
function begin(store, derived, p, radius, notify, place) {
  try {
    store.actions.beginGesture();
    const aim = target(store, derived, p, radius);
    return { aim, ...press(store, aim, aim.kind === 'append' ? place(p) : p) };
  } catch (err) {
    store.actions.endGesture();
    notify(err);
    return null;
  }
}

/**
 * The hit radius of a kind of pointer in world units: the same on screen at every zoom.
 * @param {string} pointerType mouse | pen | touch @param {{ current: () => { zoom: number } }} camera
 */
function worldRadius(pointerType, camera) {
  return (HIT_RADIUS[/** @type {'mouse' | 'pen' | 'touch'} */ (pointerType)] ?? HIT_RADIUS.mouse) / camera.current().zoom;
}

/** @param {HTMLCanvasElement} canvas @param {number} id */
function capture(canvas, id) {
  try {
    canvas.setPointerCapture(id);
  } catch {
    // No capture (the pointer is already gone): the drag still ends on this pointer's up,
    // cancel or lost capture, so it cannot stay stuck.
  }
}

/**
 * Double-click or right-click on a point deletes it. A double-click on empty canvas adds one
 * point (its first click's), as one step: it does not also delete the point it has just made.
 * @param {HTMLCanvasElement} canvas
 * @param {import('../state/store.js').Store} store
 * @param {(e: MouseEvent) => { at: {x: number, y: number}, radius: number }} aimOf where a click is
 *   and how near it must be, world units
 * @param {(index: number, time: number) => boolean} justAdded whether point `index` was added by
 *   the press that began this double-click (event time `time`, ms)
 */
function attachRemoveTool(canvas, store, aimOf, justAdded) {
  /** @param {MouseEvent} e */
  const hitAt = (e) => {
    const { at, radius } = aimOf(e);
    const { doc, selected } = store.getState();
    return hitPoint(doc.points, at.x, at.y, radius, selected);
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
 * @param {{x: number, y: number}} p world units @param {number} radius world units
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
