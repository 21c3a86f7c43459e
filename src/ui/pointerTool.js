import { createAutoScroll } from './autoScroll.js';
import { hitPoint } from './hitTest.js';
import { begin, target, worldRadius } from './pointerAim.js';
import { createPointDrag } from './pointDrag.js';
import { createSelectionBox } from './selectionBox.js';
import { createSnapping } from './snapping.js';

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
 * @param {{ takes: (e: PointerEvent) => boolean, hand: () => boolean, busy: () => boolean }} deps.gestures
 *   presses that pan or zoom, not edit; whether the hand is on; whether a pan or pinch is under way
 * @param {(error: unknown) => void} deps.notify shows a refused edit (limits)
 * @param {Pick<Window, 'requestAnimationFrame' | 'cancelAnimationFrame'>} deps.win for the auto-scroll
 * @returns {{ dragging: () => boolean, cancelDrag: () => void }} cancelDrag: the drag's edit is undone
 */
export function attachPointerTool(canvas, { store, derived, toCanvas, bounds, camera, gestures, notify, win }) {
  const { actions } = store;
  /** @type {{ id: number, move?: ReturnType<typeof createPointDrag>, box?: ReturnType<typeof createSelectionBox> } | null} */
  let drag = null;
  const snapping = createSnapping(store, camera);
  /** Ctrl or Cmd held at the last pointer event: snapping is suspended. */
  let free = false;
  /** Where the dragging pointer last was (canvas CSS px): a modifier pressed mid-drag re-places the point there. */
  let last = { x: 0, y: 0 };
  const scroll = createAutoScroll({ win, size: bounds, camera, dragTo, covers: camera.covers });
  /** Touch pointers on the canvas: a second one makes the gesture a pinch, not an edit. */
  const touches = new Set();
  /** The point the last press added, so that the double-click it begins does not delete it. */
  let added = { index: -1, time: -Infinity };

  /** Moves what the drag holds to a canvas point (the box's corner, or the points). @param {{x: number, y: number}} at */
  function dragTo(at) {
    if (drag?.box) drag.box.to(at);
    else drag?.move?.to(at, free);
  }

  canvas.addEventListener('pointerdown', (e) => {
    if (secondTouch(touches, e)) {
      cancelDrag();
      return;
    }
    if (e.button !== 0 || drag || gestures.takes(e)) return;
    canvas.focus({ preventScroll: true });
    free = freeOf(e);
    const s = toCanvas(e);
    const p = camera.toWorld(s);
    const aim = target(store, derived, p, worldRadius(e.pointerType, camera));
    capture(canvas, e.pointerId);
    if (e.shiftKey && aim.kind !== 'point') {
      // Shift+drag on empty canvas (or the curve): a selection box, never an edit.
      scroll.begin(false);
      drag = { id: e.pointerId, box: createSelectionBox(store, camera, s) };
      return;
    }
    scroll.begin(true);
    const place = (/** @type {{x: number, y: number}} */ q) => snapping.place(q, -1, true, free);
    const pressed = begin(store, aim, p, { toggle: e.shiftKey, notify, place });
    if (!pressed) return;
    if (aim.kind !== 'point') added = { index: pressed.index, time: e.timeStamp };
    const move = createPointDrag({ store, camera, snapping, notify }, pressed, aim.kind === 'append');
    drag = { id: e.pointerId, move };
  });

  canvas.addEventListener('pointermove', (e) => {
    const s = toCanvas(e);
    if (drag && e.pointerId === drag.id) {
      free = freeOf(e);
      last = s;
      // Pointer capture follows the pointer off the canvas (under the panel, off the window): the
      // point stays at the edge and the view scrolls along, so it is never dropped out of reach.
      scroll.follow(s);
    }
  });
  onModifier(canvas.ownerDocument, (e) => {
    if (!drag?.move) return;
    free = freeOf(e);
    scroll.follow(last);
  });
  // With the hand on, or while the view pans or pinches, nothing on the canvas is an edit.
  const idle = () => !drag && !gestures.hand() && !gestures.busy();
  attachHover(canvas, { store, derived, camera, toCanvas, idle });

  /**
   * Ends the drag: a box selects what it holds, an edit ends as one step; cancelled (a pinch, a
   * lost pointer, Escape), the box selects nothing and the edit is undone, leaving no step.
   * @param {boolean} cancelled @param {{x: number, y: number}} at canvas CSS px where it ended
   */
  function stop(cancelled, at) {
    const ended = drag;
    if (!ended) return;
    drag = null;
    scroll.stop();
    snapping.clear();
    if (canvas.hasPointerCapture(ended.id)) canvas.releasePointerCapture(ended.id);
    if (ended.box) cancelled ? ended.box.cancel() : ended.box.finish(at);
    else if (cancelled) actions.cancelGesture();
    else actions.endGesture();
    // Cancelled, the points go back where they were, and the view by what the drag scrolled it,
    // so they are seen there.
    if (cancelled && ended.move) scroll.undo();
  }
  const cancelDrag = () => {
    if (drag) added = { index: -1, time: -Infinity };
    stop(true, { x: 0, y: 0 });
  };
  /** @param {PointerEvent} e */
  const end = (e) => {
    // A finger stays down when only its capture is lost (cancelDrag releases it for a pinch).
    if (e.type !== 'lostpointercapture') touches.delete(e.pointerId);
    if (drag && e.pointerId === drag.id) stop(false, toCanvas(e));
  };
  for (const type of /** @type {const} */ (['pointerup', 'pointercancel', 'lostpointercapture']))
    canvas.addEventListener(type, end);

  const aimOf = (/** @type {MouseEvent} */ e) =>
    idle() ? { at: camera.toWorld(toCanvas(e)), radius: worldRadius('mouse', camera) } : null;
  attachRemoveTool(canvas, store, aimOf, (i, time) => i >= 0 && i === added.index && time - added.time < DOUBLE_CLICK_MS);

  return { dragging: () => drag !== null, cancelDrag };
}

/**
 * The insert highlight: the segment a click would insert into, under a mouse or pen at rest.
 * @param {HTMLCanvasElement} canvas
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(e: {clientX: number, clientY: number}) => {x: number, y: number}} deps.toCanvas
 * @param {() => boolean} deps.idle no drag, pan or pinch is under way, and the hand is off
 */
function attachHover(canvas, { store, derived, camera, toCanvas, idle }) {
  canvas.addEventListener('pointermove', (e) => {
    if (e.pointerType === 'touch' || !idle()) return;
    const aim = target(store, derived, camera.toWorld(toCanvas(e)), worldRadius(e.pointerType, camera));
    if (aim.kind === 'insert') store.actions.hover(aim.near.segment, aim.near.u);
    else store.actions.hover(-1);
  });
  canvas.addEventListener('pointerleave', () => store.actions.hover(-1));
}

/**
 * Ctrl or Cmd pressed or let go (the pointer need not move for snapping to stop or start).
 * @param {Document} page @param {(e: KeyboardEvent) => void} changed
 */
function onModifier(page, changed) {
  for (const type of /** @type {const} */ (['keydown', 'keyup'])) {
    page.addEventListener(type, (e) => {
      if (e.key === 'Control' || e.key === 'Meta') changed(e);
    });
  }
}

/** Ctrl or Cmd suspends snapping; on a Mac only Cmd, where Ctrl+click is the context menu. */
const MAC = typeof navigator !== 'undefined' && /Mac|iPhone|iPad/.test(navigator.platform);
/** @param {MouseEvent | KeyboardEvent} e */
const freeOf = (e) => e.metaKey || (e.ctrlKey && !MAC);

/**
 * Counts a touch down; true when it is the second finger on the canvas (a pinch begins).
 * @param {Set<number>} touches ids of the touches down @param {PointerEvent} e
 */
function secondTouch(touches, e) {
  if (e.pointerType !== 'touch') return false;
  touches.add(e.pointerId);
  return touches.size > 1;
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
 * @param {(e: MouseEvent) => { at: {x: number, y: number}, radius: number } | null} aimOf where a
 *   click is and how near it must be, world units; null while clicks do not edit (the hand is on)
 * @param {(index: number, time: number) => boolean} justAdded whether point `index` was added by
 *   the press that began this double-click (event time `time`, ms)
 */
function attachRemoveTool(canvas, store, aimOf, justAdded) {
  /** @param {MouseEvent} e */
  const hitAt = (e) => {
    const aim = aimOf(e);
    if (!aim) return -1;
    const { at, radius } = aim;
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
