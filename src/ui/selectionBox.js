/**
 * A selection box: Shift+drag on empty canvas draws it, and the points inside it join the
 * selection when the pointer is released. It is shown through the store (state.box), in world
 * units, so it stays on the same points while the view scrolls.
 * @param {import('../state/store.js').Store} store
 * @param {{ toWorld: (s: {x: number, y: number}) => {x: number, y: number} }} camera
 * @param {{x: number, y: number}} from canvas CSS px where it began
 */
export function createSelectionBox(store, camera, from) {
  const start = camera.toWorld(from);
  /** @param {{x: number, y: number}} at canvas CSS px */
  const boxTo = (at) => {
    const p = camera.toWorld(at);
    return {
      minX: Math.min(start.x, p.x),
      minY: Math.min(start.y, p.y),
      maxX: Math.max(start.x, p.x),
      maxY: Math.max(start.y, p.y),
    };
  };
  return {
    /** @param {{x: number, y: number}} at canvas CSS px */
    to(at) {
      store.actions.showBox(boxTo(at));
    },
    /** Selects what is inside (adding to the selection). @param {{x: number, y: number}} at canvas CSS px */
    finish(at) {
      const b = boxTo(at);
      const inside = [];
      const { points } = store.getState().doc;
      for (let i = 0; i < points.length; i++) {
        const p = points[i];
        if (p.x >= b.minX && p.x <= b.maxX && p.y >= b.minY && p.y <= b.maxY) inside.push(i);
      }
      store.actions.showBox(null);
      if (inside.length > 0) store.actions.selectMany(inside, true);
    },
    cancel() {
      store.actions.showBox(null);
    },
  };
}
