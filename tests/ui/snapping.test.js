import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { createSnapping, SNAP_PX } from '../../src/ui/snapping.js';
import { gridStep } from '../../src/view/grid.js';

// The wiring between a drag and the snap maths: what the store's view turns on, the reach in
// screen px at the camera's zoom, and the guides the renderer is handed and later cleared.

const POINTS = [
  { x: 200, y: 200 },
  { x: 420, y: 260 },
  { x: 600, y: 420 },
];

/** @param {number} zoom @param {Record<string, unknown>} view */
const setup = (zoom = 1, view = { snap: true }) => {
  const store = createStore({ doc: makeDoc(POINTS) });
  store.actions.setView(view);
  const snapping = createSnapping(store, { current: () => ({ zoom }) });
  return { store, snapping };
};

describe('createSnapping', () => {
  it('lines a dragged point up with another point’s y and hands the renderer that guide', () => {
    const { store, snapping } = setup();
    const placed = snapping.place({ x: 500, y: 263 }, 2, false, false);
    expect(placed).toEqual({ x: 500, y: 260 });
    const [guide] = store.getState().guides;
    expect(store.getState().guides).toHaveLength(1);
    expect(guide).toMatchObject({ axis: 'y', value: 260, from: POINTS[1], to: { x: 500, y: 260 } });
    snapping.clear();
    expect(store.getState().guides).toEqual([]);
  });

  it('reaches SNAP_PX on screen at every zoom: 8 px is 2 units at zoom 4, 80 units at 0.1', () => {
    const near = setup(4).snapping.place({ x: 500, y: 260 + (SNAP_PX - 0.5) / 4 }, 2, false, false);
    expect(near.y).toBe(260);
    const past = setup(4).snapping.place({ x: 500, y: 260 + (SNAP_PX + 0.5) / 4 }, 2, false, false);
    expect(past.y).toBeCloseTo(260 + (SNAP_PX + 0.5) / 4, 12);
    const wide = setup(0.1).snapping.place({ x: 500, y: 260 + (SNAP_PX - 0.5) / 0.1 }, 2, false, false);
    expect(wide.y).toBe(260);
  });

  it('snaps a dragged point to the grid of the zoom only while the grid is shown', () => {
    const zoom = 2;
    const step = gridStep(zoom);
    const p = { x: 513.3, y: 333.3 };
    const hidden = setup(zoom).snapping.place(p, 2, false, false);
    expect(hidden).toEqual(p);
    const shown = setup(zoom, { snap: true, showGrid: true }).snapping.place(p, 2, false, false);
    expect(shown).toEqual({ x: Math.round(p.x / step) * step, y: Math.round(p.y / step) * step });
  });

  it('rounds a point being added to 15° from the last point when within reach, its ray the guide', () => {
    const { store, snapping } = setup();
    const added = snapping.place({ x: 800, y: 425 }, -1, true, false);
    expect(Math.atan2(added.y - 420, added.x - 600)).toBeCloseTo(0, 12);
    expect(added.x).toBeCloseTo(600 + Math.hypot(200, 5), 9);
    expect(store.getState().guides).toEqual([{ axis: 'angle', value: 0, from: POINTS[2], to: added }]);
    // 25 px off the ray at zoom 1: beyond the reach, the point goes where the pointer is.
    expect(snapping.place({ x: 800, y: 445 }, -1, true, false)).toEqual({ x: 800, y: 445 });
  });

  it('does nothing, and clears the guides, while Ctrl is held or snapping is off', () => {
    const { store, snapping } = setup();
    snapping.place({ x: 500, y: 263 }, 2, false, false);
    expect(store.getState().guides).toHaveLength(1);
    expect(snapping.place({ x: 500, y: 263 }, 2, false, true)).toEqual({ x: 500, y: 263 });
    expect(store.getState().guides).toEqual([]);
    const off = setup(1, { snap: false });
    expect(off.snapping.place({ x: 500, y: 263 }, 2, false, false)).toEqual({ x: 500, y: 263 });
  });

  it('never lines points up with the ones that move with them', () => {
    const { snapping } = setup();
    // p₁ and p₂ move together: p₂ is 2 units off p₁'s y, which must not pull it.
    const placed = snapping.place({ x: 500, y: 262 }, 2, false, false, new Set([1, 2]));
    expect(placed).toEqual({ x: 500, y: 262 });
  });
});
