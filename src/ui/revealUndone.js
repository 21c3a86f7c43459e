/**
 * After Undo or Redo, the points it changed are brought into view when they are not on screen:
 * an edit made far away (a point dragged along an auto-scroll, then the view moved on) would
 * otherwise come undone where no one sees it, and the key would seem to do nothing. The view
 * moves only as far as it must (ViewCamera.reveal), after the store's listeners have run; points
 * already in view leave it alone.
 * @param {import('../state/store.js').Store} store
 * @param {{ reveal: (points: ReadonlyArray<{x: number, y: number}>) => void }} camera
 * @returns {() => void} stops watching
 */
export function revealUndone(store, camera) {
  let doc = store.getState().doc;
  return store.subscribe((state, change) => {
    const before = doc;
    doc = state.doc;
    if (!('via' in change)) return;
    const changed = changedPoints(before.points, state.doc.points);
    if (changed.length > 0) queueMicrotask(() => camera.reveal(changed));
  });
}

/**
 * Where an undo or a redo changed the path: the points the new list has and the old one has
 * not (an edit replaces the points it changes and keeps the others as they are); when it only
 * took points away, the places they left.
 * @param {ReadonlyArray<{x: number, y: number}>} before @param {ReadonlyArray<{x: number, y: number}>} after
 * @returns {{x: number, y: number}[]} world units; none when they hold the same points
 */
export function changedPoints(before, after) {
  const old = new Set(before);
  const added = after.filter((p) => !old.has(p));
  if (added.length > 0) return added;
  const kept = new Set(after);
  return before.filter((p) => !kept.has(p));
}
