/**
 * How a drag moves points: the grabbed point follows the pointer (snapped), and when it belongs
 * to a selection of several, the others move by the same amount from where they started. The
 * whole drag is one gesture, so one undo step.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {{ toWorld: (s: {x: number, y: number}) => {x: number, y: number} }} deps.camera
 * @param {ReturnType<typeof import('./snapping.js').createSnapping>} deps.snapping
 * @param {(error: unknown) => void} deps.notify says why a move was refused (the point stays)
 * @param {import('./pointerAim.js').Pressed} pressed
 * @param {boolean} adding the press appended the point (its direction snaps)
 */
export function createPointDrag({ store, camera, snapping, notify }, pressed, adding) {
  const { index, grab, group } = pressed;
  const { selection, doc } = store.getState();
  const members = group ? selection : [index];
  const starts = members.map((i) => ({ x: doc.points[i].x, y: doc.points[i].y }));
  // A moving point is nothing to line up with.
  const moving = new Set(members);
  const k = members.indexOf(index);
  return {
    index,
    /**
     * Moves to where the pointer holds the point.
     * @param {{x: number, y: number}} at canvas CSS px @param {boolean} free Ctrl/Cmd: no snapping
     */
    to(at, free) {
      const w = camera.toWorld(at);
      const p = snapping.place({ x: w.x + grab.dx, y: w.y + grab.dy }, index, adding, free, moving);
      const dx = p.x - starts[k].x;
      const dy = p.y - starts[k].y;
      try {
        if (group) store.actions.moveSelection(starts.map((s) => ({ x: s.x + dx, y: s.y + dy })));
        else store.actions.movePoint(index, p.x, p.y);
      } catch (err) {
        notify(err);
      }
    },
  };
}
