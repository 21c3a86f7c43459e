import { describe, expect, it, vi } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { changedBounds, revealUndone } from '../../src/ui/revealUndone.js';

const POINTS = [
  { x: 0, y: 0 },
  { x: 100, y: 50 },
  { x: 200, y: 0 },
];

describe('changedBounds', () => {
  it('boxes the points one list has and the other has not, both ways', () => {
    const a = POINTS;
    const moved = { x: 900, y: -40 };
    const b = [a[0], moved, a[2]];
    expect(changedBounds(a, b)).toEqual({ minX: 100, minY: -40, maxX: 900, maxY: 50 });
    expect(changedBounds(a, [a[0], a[2]])).toEqual({ minX: 100, minY: 50, maxX: 100, maxY: 50 });
    expect(changedBounds(a, a)).toBeNull();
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
    expect(reveal).toHaveBeenLastCalledWith({ minX: 100, minY: 50, maxX: 5000, maxY: 3000 });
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
