// Tests added after mutation testing (npm run mutate): derive must not take a "move" or "knot"
// change at its word. Whatever else differs between the two documents (an option, the number
// of points, another point, the compare overlay) means a rebuild, equal to a fresh one.
import { describe, expect, it } from 'vitest';
import { sampleSpline } from '../../src/spline/index.js';
import { COMPARE_TENSIONS, createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';

const points = Array.from({ length: 7 }, (_, i) => Object.freeze({ x: i * 60, y: (i % 3) * 40 }));
const base = makeDoc(points);
const state = (doc, view = DEFAULT_VIEW) => ({ doc, view, selected: -1, hoverSegment: -1, car: /** @type {any} */ (null) });
/** base with point `index` moved, and `patch` applied to the document */
const movedWith = (index, patch = {}, pts = base.points) =>
  Object.freeze({
    ...base,
    ...patch,
    points: Object.freeze(pts.map((p, i) => (i === index ? Object.freeze({ ...p, x: p.x + 7, y: p.y - 3 }) : p))),
  });

/** Derives `first`, then `next` announced as `change`; checks `next` is what a fresh derive gives. */
function afterChange(first, next, change, firstView = DEFAULT_VIEW, nextView = firstView) {
  const derive = createDeriver();
  derive(state(first, firstView));
  const d = derive(state(next, nextView), change);
  expect(d.doc).toBe(next);
  expect(d.samples).toEqual(sampleSpline(next.points, next));
  expect(d.path.length).toBeCloseTo(createDeriver()(state(next)).path.length, 9);
  return d;
}

describe('derive rebuilds when a "move" does not explain the difference', () => {
  it.each([
    ['tension', 0.1],
    ['grain', 7],
    ['closed', true],
    ['ends', 'reflect'],
    ['alpha', 0.5],
  ])('%s changed too', (key, value) => {
    expect(afterChange(base, movedWith(3, { [key]: value }), { kind: 'move', index: 3 }).changed).toBeNull();
  });

  it('a point added or removed, or another point moved', () => {
    const more = Object.freeze({ ...base, points: Object.freeze([...movedWith(2).points, Object.freeze({ x: 500, y: 9 })]) });
    expect(afterChange(base, more, { kind: 'move', index: 2 }).changed).toBeNull();
    const fewer = Object.freeze({ ...base, points: Object.freeze(movedWith(2).points.slice(0, -1)) });
    expect(afterChange(base, fewer, { kind: 'move', index: 2 }).changed).toBeNull();
    const two = movedWith(5, {}, movedWith(2).points);
    expect(afterChange(base, two, { kind: 'move', index: 2 }).changed).toBeNull();
  });

  it('an index past the points', () => {
    expect(afterChange(base, movedWith(6), { kind: 'move', index: 7 }).changed).toBeNull();
    // the same points in a new document: nothing to move at 7, so a rebuild, not a crash
    const same = Object.freeze({ ...base, points: Object.freeze([...base.points]) });
    expect(afterChange(base, same, { kind: 'move', index: 7 }).changed).toBeNull();
    expect(afterChange(base, same, { kind: 'knot', index: 7, key: 'tension' }).changed).toBeNull();
  });

  it('the compare overlay switched on at the same time, which then has its ghosts', () => {
    const d = afterChange(base, movedWith(3), { kind: 'move', index: 3 }, DEFAULT_VIEW, { ...DEFAULT_VIEW, compare: true });
    expect(d.changed).toBeNull();
    expect(d.ghosts?.map((g) => g.tension)).toEqual([...COMPARE_TENSIONS]);
  });

  it('while a move alone is updated locally', () => {
    expect(afterChange(base, movedWith(3), { kind: 'move', index: 3 }).changed).toEqual([1, 2, 3, 4]);
  });
});

describe('derive with the compare overlay on from the start', () => {
  it('updates a move locally, ghosts included', () => {
    const view = { ...DEFAULT_VIEW, compare: true };
    const d = afterChange(base, movedWith(3), { kind: 'move', index: 3 }, view);
    expect(d.changed).toEqual([1, 2, 3, 4]);
    expect(d.ghosts?.[0].samples).toEqual(sampleSpline(movedWith(3).points, { ...base, tension: 0 }));
  });
});

describe('the compare tensions', () => {
  it('are τ = 0, 0.25, 0.5, 0.75 and 1: Catmull-Rom to straight chords in even steps', () => {
    expect(COMPARE_TENSIONS).toEqual([0, 0.25, 0.5, 0.75, 1]);
  });
});
