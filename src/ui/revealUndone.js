import { pointBounds } from '../view/camera.js';

/**
 * After Undo or Redo, the points it changed are brought into view when they are not on screen:
 * an edit made far away (a point dragged along an auto-scroll, then the view moved on) would
 * otherwise come undone where no one sees it, and the key would seem to do nothing. The view
 * moves only as far as it must (ViewCamera.reveal), after the store's listeners have run.
 * @param {import('../state/store.js').Store} store
 * @param {{ reveal: (box: import('../view/camera.js').Bounds) => void }} camera
 * @returns {() => void} stops watching
 */
export function revealUndone(store, camera) {
  let doc = store.getState().doc;
  return store.subscribe((state, change) => {
    const before = doc;
    doc = state.doc;
    if (!('via' in change)) return;
    const box = changedBounds(before.points, state.doc.points);
    if (box) queueMicrotask(() => camera.reveal(box));
  });
}

/**
 * The box of the points one list has and the other has not (an edit replaces the points it
 * changes and keeps the others as they are): where an undo or a redo changed the path.
 * @param {ReadonlyArray<{x: number, y: number}>} a @param {ReadonlyArray<{x: number, y: number}>} b
 * @returns {import('../view/camera.js').Bounds | null} world units; null when they hold the same points
 */
export function changedBounds(a, b) {
  const inA = new Set(a);
  const inB = new Set(b);
  const changed = [...b.filter((p) => !inA.has(p)), ...a.filter((p) => !inB.has(p))];
  return pointBounds(changed);
}
