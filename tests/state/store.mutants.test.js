// Tests added after mutation testing (npm run mutate): the store's point and document actions
// (docActions.js) and its history (history.js) through the store: refusals by code and
// parameters, the edges of indices, coordinates and the merge window, what the selection
// becomes, and which calls are no edit at all.
import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { LIMITS } from '../../src/state/limits.js';
import { createStore, MERGE_WINDOW } from '../../src/state/store.js';
import { valueOf } from '../../src/state/userError.js';

function setup(
  points = [
    { x: 0, y: 0 },
    { x: 100, y: 0 },
    { x: 200, y: 50 },
  ],
) {
  let clock = 0;
  const store = createStore({ doc: makeDoc(points), now: () => clock });
  /** @type {any[]} */
  const changes = [];
  store.subscribe((_, change) => changes.push(change));
  return { store, a: store.actions, tick: (/** @type {number} */ ms) => (clock += ms), changes };
}
/** @param {() => unknown} fn */
function refusal(fn) {
  try {
    fn();
  } catch (e) {
    return { code: /** @type {any} */ (e).code, params: { .../** @type {any} */ (e).params } };
  }
  return 'no error';
}

describe('point indices', () => {
  it.each([
    ['movePoint', (a, i) => a.movePoint(i, 1, 1), 2],
    ['deletePoint', (a, i) => a.deletePoint(i), 2],
    ['setPointOption', (a, i) => a.setPointOption(i, 'tension', 0.5), 2],
    ['insertPoint', (a, i) => a.insertPoint(i, 1, 1), 3],
  ])('%s takes 0 … %i and refuses anything else, changing nothing', (_, act, max) => {
    for (const index of [-1, max + 1, 0.5, NaN]) {
      const { store, a, changes } = setup();
      const before = store.getState();
      expect(refusal(() => act(a, index))).toEqual({ code: 'point.badIndex', params: { max, index: valueOf(index) } });
      expect(store.getState()).toBe(before);
      expect(changes).toEqual([]);
    }
    for (const index of [0, max]) expect(refusal(() => act(setup().a, index))).toBe('no error');
  });

  it('inserts at the end position as an append, selecting the new point', () => {
    const { store, a } = setup();
    a.insertPoint(3, 300, 0);
    expect(store.getState().doc.points.map((p) => p.x)).toEqual([0, 100, 200, 300]);
    expect(store.getState().selected).toBe(3);
    a.insertPoint(0, -100, 0);
    expect(store.getState().doc.points[0]).toEqual({ x: -100, y: 0 });
    expect(store.getState().selected).toBe(0);
  });
});

describe('point coordinates', () => {
  it('refuses a non-finite x or y, naming it', () => {
    expect(refusal(() => setup().a.addPoint(0, NaN))).toEqual({
      code: 'coord.notFinite',
      params: { where: 'y', got: valueOf(NaN) },
    });
    expect(refusal(() => setup().a.movePoint(0, '5', 0))).toEqual({
      code: 'coord.notFinite',
      params: { where: 'x', got: valueOf('5') },
    });
  });

  it('takes ±maxCoordinate and refuses beyond it', () => {
    const max = LIMITS.maxCoordinate;
    const { store, a } = setup();
    a.addPoint(max, -max);
    expect(store.getState().doc.points[3]).toEqual({ x: max, y: -max });
    expect(refusal(() => a.movePoint(0, 0, max + 1))).toEqual({
      code: 'coord.outOfRange',
      params: { where: 'y', value: max + 1, limit: max },
    });
  });

  it('says the point limit is reached, with the limit', () => {
    const full = Array.from({ length: LIMITS.maxPoints }, (_, i) => ({ x: i % 1000, y: Math.floor(i / 1000) }));
    const store = createStore({ doc: makeDoc(full, { grain: 1 }) });
    expect(refusal(() => store.actions.addPoint(1, 1))).toEqual({
      code: 'points.limitReached',
      params: { limit: LIMITS.maxPoints },
    });
    expect(refusal(() => store.actions.insertPoint(0, 1, 1))).toEqual({
      code: 'points.limitReached',
      params: { limit: LIMITS.maxPoints },
    });
  });
});

describe('no edit at all', () => {
  it('moving a point onto itself, setting an option or a point’s τ to its value, clearing nothing', () => {
    const { store, a, changes } = setup();
    a.movePoint(1, 100, 0);
    a.setOption('tension', store.getState().doc.tension);
    a.setPointOption(1, 'tension', undefined);
    a.setPointOption(2, 'tension', 0.3);
    const steps = changes.length;
    a.setPointOption(2, 'tension', 0.3);
    expect(changes).toHaveLength(steps);
    expect(changes).toEqual([{ kind: 'knot', index: 2, key: 'tension' }]);
    const empty = setup([]);
    empty.a.clear();
    expect(empty.changes).toEqual([]);
    expect(empty.store.canUndo()).toBe(false);
  });

  it('selecting the selected point or hovering the hovered segment again', () => {
    const { a, changes } = setup();
    a.select(1);
    a.select(1);
    a.hover(0);
    a.hover(0);
    a.select(7);
    expect(changes).toEqual([{ kind: 'ui' }, { kind: 'ui' }, { kind: 'ui' }]);
  });
});

describe('options', () => {
  it('refuses an unknown option, and a per-point value of one that is not per point', () => {
    expect(refusal(() => setup().a.setOption('speed', 3))).toEqual({ code: 'option.unknown', params: { key: valueOf('speed') } });
    expect(refusal(() => setup().a.setPointOption(0, 'warp', 3))).toEqual({
      code: 'option.unknown',
      params: { key: valueOf('warp') },
    });
    // A point's own speed (the 'keys' timing) is per point, and checked like its τ.
    expect(refusal(() => setup().a.setPointOption(0, 'speed', 3))).toEqual({
      code: 'number.outOfRange',
      params: { name: 'points[0].speed', label: 'timing.knotSpeed', min: 10, max: 1000, value: 3 },
    });
    expect(refusal(() => setup().a.setPointOption(0, 'grain', 3))).toEqual({
      code: 'option.notPerKnot',
      params: { name: 'grain', label: 'grain.label' },
    });
  });

  it('gives a point its own τ and takes it away, keeping it through a move', () => {
    const { store, a } = setup();
    a.setPointOption(1, 'tension', 0.9);
    a.movePoint(1, 110, 5);
    expect(store.getState().doc.points[1]).toEqual({ x: 110, y: 5, tension: 0.9 });
    a.setPointOption(1, 'tension', undefined);
    expect(store.getState().doc.points[1]).toEqual({ x: 110, y: 5 });
    expect(refusal(() => a.setPointOption(1, 'tension', 1.5)).code).toBe('number.outOfRange');
  });
});

describe('the selection after an edit', () => {
  it('follows a deletion: the next point when the selected one goes, the same point otherwise', () => {
    const { store, a } = setup();
    a.select(1);
    a.deletePoint(2);
    expect(store.getState().selected).toBe(1);
    a.deletePoint(1);
    expect(store.getState().selected).toBe(0);
    const other = setup();
    other.a.select(0);
    other.a.deletePoint(0);
    expect(other.store.getState().selected).toBe(0);
  });

  it('stays none when none was selected, and is none after clear and loadDoc', () => {
    const { store, a } = setup();
    a.deletePoint(0);
    expect(store.getState().selected).toBe(-1);
    a.select(1);
    // a document with a point 1 too: the selection does not carry over to another document
    a.loadDoc({
      points: [
        { x: 1, y: 1 },
        { x: 2, y: 2 },
        { x: 3, y: 3 },
      ],
    });
    expect(store.getState().selected).toBe(-1);
    a.addPoint(5, 5);
    a.clear();
    expect(store.getState().selected).toBe(-1);
  });
});

describe('history', () => {
  it('merges edits of one key exactly MERGE_WINDOW apart, and not one ms more', () => {
    const { store, a, tick } = setup();
    a.setOption('tension', 0.1);
    tick(MERGE_WINDOW);
    a.setOption('tension', 0.2);
    tick(MERGE_WINDOW + 1);
    a.setOption('tension', 0.3);
    a.undo();
    expect(store.getState().doc.tension).toBe(0.2);
    a.undo();
    expect(store.getState().doc.tension).toBe(0.5);
  });

  it('does not merge across another key', () => {
    const { store, a, tick } = setup();
    a.setOption('tension', 0.1);
    tick(10);
    a.setOption('grain', 30);
    tick(10);
    a.setOption('tension', 0.2);
    a.undo();
    expect(store.getState().doc).toMatchObject({ tension: 0.1, grain: 30 });
  });

  it('keeps the first start when a gesture is begun twice, and says when one is under way', () => {
    const { store, a } = setup();
    expect(a.inGesture()).toBe(false);
    a.beginGesture();
    expect(a.inGesture()).toBe(true);
    a.movePoint(1, 120, 0);
    a.beginGesture();
    a.movePoint(1, 140, 0);
    a.endGesture();
    expect(a.inGesture()).toBe(false);
    a.undo();
    expect(store.getState().doc.points[1]).toEqual({ x: 100, y: 0 });
    expect(a.undo()).toBe(false);
  });

  it('cancels a gesture back to its start, leaving no step', () => {
    const { store, a } = setup();
    a.beginGesture();
    a.movePoint(1, 150, 20);
    expect(store.canUndo()).toBe(true);
    a.cancelGesture();
    expect(store.getState().doc.points[1]).toEqual({ x: 100, y: 0 });
    expect(store.canUndo()).toBe(false);
  });
});
