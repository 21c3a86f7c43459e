import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore, MERGE_WINDOW } from '../../src/state/store.js';

function setup(
  points = [
    { x: 0, y: 0 },
    { x: 100, y: 0 },
    { x: 200, y: 50 },
  ],
) {
  let clock = 0;
  const store = createStore({ doc: makeDoc(points), now: () => clock });
  const changes = [];
  store.subscribe((_, change) => changes.push(change));
  return { store, a: store.actions, tick: (ms) => (clock += ms), changes };
}

describe('store actions', () => {
  it('adds, inserts, moves and deletes points, immutably', () => {
    const { store, a } = setup();
    const before = store.getState().doc;
    a.addPoint(300, 10);
    expect(store.getState().doc.points).toHaveLength(4);
    expect(store.getState().selected).toBe(3);
    a.insertPoint(1, 50, 50);
    expect(store.getState().doc.points[1]).toEqual({ x: 50, y: 50 });
    a.movePoint(0, 5, 6);
    expect(store.getState().doc.points[0]).toEqual({ x: 5, y: 6 });
    a.deletePoint(1);
    expect(store.getState().doc.points.map((p) => p.x)).toEqual([5, 100, 200, 300]);
    expect(before.points).toHaveLength(3);
    expect(Object.isFrozen(store.getState().doc.points)).toBe(true);
  });

  it('reports a move as a local change and everything else as a document change', () => {
    const { a, changes } = setup();
    a.movePoint(1, 1, 1);
    a.addPoint(3, 3);
    expect(changes).toEqual([{ kind: 'move', index: 1 }, { kind: 'doc' }]);
  });

  it('undoes and redoes every edit, and a new edit clears redo', () => {
    const { store, a } = setup();
    a.addPoint(1, 1);
    a.setOption('tension', 0.2);
    a.clear();
    expect(store.getState().doc.points).toHaveLength(0);
    a.undo();
    expect(store.getState().doc.points).toHaveLength(4);
    a.undo();
    expect(store.getState().doc.tension).toBe(0.5);
    a.redo();
    expect(store.getState().doc.tension).toBe(0.2);
    expect(store.canRedo()).toBe(true);
    a.addPoint(9, 9);
    expect(store.canRedo()).toBe(false);
  });

  it('makes one drag one undo step, and a press without movement none', () => {
    const { store, a } = setup();
    a.beginGesture();
    for (let i = 1; i <= 20; i++) a.movePoint(1, 100 + i, i);
    a.endGesture();
    a.beginGesture();
    a.select(2);
    a.endGesture();
    expect(store.getState().doc.points[1]).toEqual({ x: 120, y: 20 });
    expect(a.undo()).toBe(true);
    expect(store.getState().doc.points[1]).toEqual({ x: 100, y: 0 });
    expect(a.undo()).toBe(false);
  });

  it('makes an add followed by its drag one step', () => {
    const { store, a } = setup();
    a.beginGesture();
    a.addPoint(10, 10);
    a.movePoint(3, 20, 20);
    a.endGesture();
    a.undo();
    expect(store.getState().doc.points).toHaveLength(3);
  });

  it('merges a burst of nudges or slider moves into one step, not separate bursts', () => {
    const { store, a, tick } = setup();
    for (let i = 0; i < 5; i++) {
      a.movePoint(0, i + 1, 0, 'nudge:0');
      tick(100);
    }
    tick(MERGE_WINDOW + 1);
    a.movePoint(0, 50, 0, 'nudge:0');
    for (const v of [0.1, 0.2, 0.3]) {
      tick(16);
      a.setOption('tension', v);
    }
    a.undo();
    expect(store.getState().doc.tension).toBe(0.5);
    a.undo();
    expect(store.getState().doc.points[0].x).toBe(5);
    a.undo();
    expect(store.getState().doc.points[0].x).toBe(0);
  });

  it('rejects bad input with a clear error and changes nothing', () => {
    const { store, a } = setup();
    const before = store.getState();
    expect(() => a.addPoint(NaN, 0)).toThrow('x must be a finite number, got NaN');
    expect(() => a.movePoint(7, 0, 0)).toThrow('point index must be an integer in [0, 2], got 7');
    expect(() => a.setOption('grain', 0)).toThrow('grain must be in [1, 100], got 0');
    expect(() => a.setOption('tension', 2)).toThrow('tension must be in [0, 1], got 2');
    expect(() => a.loadDoc({ points: [{ x: 1, y: 'a' }] })).toThrow('points[0].y is not a finite number');
    expect(store.getState()).toBe(before);
    expect(store.canUndo()).toBe(false);
  });

  it('keeps the selection on the same point when an earlier one is deleted', () => {
    const { store, a } = setup();
    a.select(2);
    a.deletePoint(0);
    expect(store.getState().selected).toBe(1);
    a.deletePoint(1);
    expect(store.getState().selected).toBe(0);
  });

  it('does not record view changes or selection as edits', () => {
    const { store, a } = setup();
    a.setView({ showSamples: true });
    a.select(1);
    a.hover(0);
    expect(store.canUndo()).toBe(false);
    expect(store.getState().view.showSamples).toBe(true);
  });
});

describe('limits', () => {
  it('refuses a point past the limit with a message, changing nothing', async () => {
    const { LIMITS } = await import('../../src/state/limits.js');
    const full = Array.from({ length: LIMITS.maxPoints }, (_, i) => ({ x: i % 1000, y: Math.floor(i / 1000) }));
    const store = createStore({ doc: makeDoc(full, { grain: 1 }) });
    const before = store.getState();
    expect(() => store.actions.addPoint(1, 1)).toThrow(`the limit of ${LIMITS.maxPoints} points is reached`);
    expect(() => store.actions.insertPoint(3, 1, 1)).toThrow('points is reached');
    expect(store.getState()).toBe(before);
  });
});

describe('typed positions and the camera', () => {
  it('a typed coordinate is one step of its own, even right after a drag of that point', () => {
    const { store, a } = setup();
    a.movePoint(1, 110, 5);
    a.placePoint(1, 'x', 150);
    a.placePoint(1, 'y', -20.5);
    expect(store.getState().doc.points[1]).toEqual({ x: 150, y: -20.5 });
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 150, y: 5 });
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 110, y: 5 });
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 100, y: 0 });
  });

  it.each([
    [undefined, 'p1.x: the field holds no number'],
    [NaN, 'p1.x must be a number, got NaN'],
    ['12', 'p1.x must be a number, got "12"'],
    [2e6, 'x is 2000000, outside ±1000000'],
  ])('a typed %j is refused and the point stays', (value, message) => {
    const { store, a } = setup();
    const before = store.getState();
    expect(() => a.placePoint(1, 'x', value)).toThrow(message);
    expect(store.getState()).toBe(before);
    expect(store.canUndo()).toBe(false);
  });

  it('the camera moves without an undo step, says so as a camera change, and ignores a no-op', () => {
    const { store, a, changes } = setup();
    a.setCamera({ x: 1, y: 2, zoom: 3 });
    expect(store.getState().view.camera).toEqual({ x: 1, y: 2, zoom: 3 });
    expect(Object.isFrozen(store.getState().view.camera)).toBe(true);
    expect(changes.at(-1)).toEqual({ kind: 'camera' });
    const n = changes.length;
    a.setCamera({ x: 1, y: 2, zoom: 3 });
    expect(changes).toHaveLength(n);
    expect(store.canUndo()).toBe(false);
  });

  it('snap guides are shown and cleared as a UI change', () => {
    const { store, a, changes } = setup();
    const guide = { axis: /** @type {const} */ ('x'), value: 0, from: { x: 0, y: 0 }, to: { x: 0, y: 9 } };
    a.showGuides([guide]);
    expect(store.getState().guides).toEqual([guide]);
    a.showGuides([]);
    expect(store.getState().guides).toEqual([]);
    const n = changes.length;
    a.showGuides([]);
    expect(changes).toHaveLength(n);
    expect(changes.every((c) => c.kind === 'ui')).toBe(true);
  });
});
