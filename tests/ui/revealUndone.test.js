import { describe, expect, it, vi } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { changedPoints, revealUndone } from '../../src/ui/revealUndone.js';

const POINTS = [
  { x: 0, y: 0 },
  { x: 100, y: 50 },
  { x: 200, y: 0 },
];

describe('changedPoints', () => {
  it('are the points the new list has and the old has not; for a removal, the places left', () => {
    const a = POINTS;
    const moved = { x: 900, y: -40 };
    expect(changedPoints(a, [a[0], moved, a[2]])).toEqual([moved]);
    expect(changedPoints(a, [a[0], a[2]])).toEqual([a[1]]);
    expect(changedPoints(a, a)).toEqual([]);
  });
});

describe('revealUndone', () => {
  it('shows where an undo or a redo changed the points, after the listeners ran, and only then', async () => {
    const store = createStore({ doc: makeDoc(POINTS) });
    const reveal = vi.fn();
    revealUndone(store, { reveal });
    store.actions.movePoint(1, 5000, 3000);
    store.actions.setCamera({ x: 5000, y: 3000, zoom: 2 });
    await Promise.resolve();
    expect(reveal).not.toHaveBeenCalled();
    store.actions.undo();
    // Deferred: not inside the store's notification.
    expect(reveal).not.toHaveBeenCalled();
    await Promise.resolve();
    expect(reveal).toHaveBeenLastCalledWith([POINTS[1]]);
    store.actions.redo();
    await Promise.resolve();
    expect(reveal).toHaveBeenCalledTimes(2);
    // A setting changes no point: nothing to show.
    store.actions.setOption('tension', 0.2);
    store.actions.undo();
    await Promise.resolve();
    expect(reveal).toHaveBeenCalledTimes(2);
  });
});
