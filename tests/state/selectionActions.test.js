import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';

const five = () =>
  createStore({
    doc: makeDoc([
      { x: 0, y: 0 },
      { x: 10, y: 0 },
      { x: 20, y: 5, tension: 0.8 },
      { x: 30, y: 0 },
      { x: 40, y: 0 },
    ]),
  });

describe('selecting several points', () => {
  it('Shift+click adds and removes; the last one added is the one the panel shows', () => {
    const store = five();
    const a = store.actions;
    a.select(1);
    a.toggleSelect(3);
    expect(store.getState()).toMatchObject({ selection: [1, 3], selected: 3 });
    a.toggleSelect(0);
    expect(store.getState()).toMatchObject({ selection: [0, 1, 3], selected: 0 });
    a.toggleSelect(0);
    expect(store.getState()).toMatchObject({ selection: [1, 3], selected: 3 });
    a.toggleSelect(3);
    a.toggleSelect(1);
    expect(store.getState()).toMatchObject({ selection: [], selected: -1 });
    a.toggleSelect(9);
    expect(store.getState().selection).toEqual([]);
  });

  it('a box adds to the selection; Ctrl+A selects all; selecting one point or none resets it', () => {
    const store = five();
    const a = store.actions;
    a.select(4);
    a.selectMany([0, 1, 7], true);
    expect(store.getState()).toMatchObject({ selection: [0, 1, 4], selected: 4 });
    a.selectAll();
    expect(store.getState().selection).toEqual([0, 1, 2, 3, 4]);
    a.select(4);
    expect(store.getState().selection).toEqual([4]);
    a.select(-1);
    expect(store.getState()).toMatchObject({ selection: [], selected: -1 });
    expect(store.canUndo()).toBe(false);
  });

  it('moves them all as one step, keeping their own values; nudges merge', () => {
    const store = five();
    const a = store.actions;
    a.selectMany([1, 2]);
    a.moveSelection([
      { x: 11, y: 1 },
      { x: 21, y: 6 },
    ]);
    expect(store.getState().doc.points.slice(1, 3)).toEqual([
      { x: 11, y: 1 },
      { x: 21, y: 6, tension: 0.8 },
    ]);
    a.moveSelection(
      [
        { x: 12, y: 1 },
        { x: 22, y: 6 },
      ],
      'nudge',
    );
    a.moveSelection(
      [
        { x: 13, y: 1 },
        { x: 23, y: 6 },
      ],
      'nudge',
    );
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 11, y: 1 });
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 10, y: 0 });
    expect(store.getState().selection).toEqual([1, 2]);
  });

  it('a move out of range is refused and changes nothing', () => {
    const store = five();
    store.actions.selectMany([0, 1]);
    const before = store.getState();
    expect(() =>
      store.actions.moveSelection([
        { x: 0, y: 0 },
        { x: 2e6, y: 0 },
      ]),
    ).toThrow('outside ±1000000');
    expect(store.getState()).toBe(before);
  });

  it('deletes them all as one step', () => {
    const store = five();
    const a = store.actions;
    a.selectMany([1, 3]);
    a.deleteSelection();
    expect(store.getState().doc.points.map((p) => p.x)).toEqual([0, 20, 40]);
    expect(store.getState()).toMatchObject({ selected: 1, selection: [1] });
    a.undo();
    expect(store.getState().doc.points).toHaveLength(5);
  });

  it('pastes points after the selection, selects them, as one step, and refuses what a file would not hold', () => {
    const store = five();
    const a = store.actions;
    a.select(1);
    a.insertPoints(2, [
      { x: 100, y: 100 },
      { x: 110, y: 90, tension: 0.2 },
    ]);
    const s = store.getState();
    expect(s.doc.points.map((p) => p.x)).toEqual([0, 10, 100, 110, 20, 30, 40]);
    expect(s.doc.points[3]).toEqual({ x: 110, y: 90, tension: 0.2 });
    expect(s).toMatchObject({ selection: [2, 3], selected: 3 });
    a.undo();
    expect(store.getState().doc.points).toHaveLength(5);
    expect(() => a.insertPoints(0, [{ x: 1, y: 'a' }])).toThrow('points[0].y is not a finite number');
    expect(() => a.insertPoints(9, [{ x: 1, y: 1 }])).toThrow('bad index 9');
    expect(store.getState().doc.points).toHaveLength(5);
  });

  it('an undo that removes selected points drops them from the selection', () => {
    const store = five();
    store.actions.insertPoints(5, [{ x: 50, y: 0 }]);
    expect(store.getState().selection).toEqual([5]);
    store.actions.undo();
    expect(store.getState()).toMatchObject({ selection: [], selected: -1 });
  });
});
