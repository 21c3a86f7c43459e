import { gridStep } from '../view/grid.js';
import { snapPoint } from '../view/snap.js';

/** Snapping reaches this far on screen (CSS px), at every zoom. */
export const SNAP_PX = 8;

/**
 * Snapping while a point is added or dragged, when the "Snap" setting is on: into line with other
 * points (the guides show it), to the grid when the grid is shown, and — for a point being added
 * — to 15° steps of direction from the previous point (see snapPoint for the precedence). A held
 * Ctrl or Cmd suspends it, as in Figma. What it returns is what is stored.
 * @param {import('../state/store.js').Store} store
 * @param {{ current: () => { zoom: number } }} camera
 */
export function createSnapping(store, camera) {
  return {
    /**
     * Where a point goes.
     * @param {{x: number, y: number}} p world units, where the pointer puts it
     * @param {number} index the point (−1: one about to be appended)
     * @param {boolean} adding it is being added (its direction from the previous point snaps)
     * @param {boolean} suspended Ctrl or Cmd is held
     * @param {ReadonlySet<number>} [moving] points that move with it (not lined up with); index alone by default
     * @returns {{x: number, y: number}} world units
     */
    place(p, index, adding, suspended, moving) {
      const { view, doc } = store.getState();
      if (!view.snap || suspended) {
        store.actions.showGuides([]);
        return p;
      }
      const { points } = doc;
      const previous = index < 0 ? points.length - 1 : index - 1;
      const zoom = camera.current().zoom;
      const snapped = snapPoint(p, {
        grid: view.showGrid ? gridStep(zoom) : null,
        from: adding && previous >= 0 ? points[previous] : null,
        others: points,
        skip: moving ?? new Set([index]),
        reach: SNAP_PX / zoom,
      });
      store.actions.showGuides(snapped.guides);
      return { x: snapped.x, y: snapped.y };
    },
    /** The drag ended: no guides. */
    clear: () => store.actions.showGuides([]),
  };
}
