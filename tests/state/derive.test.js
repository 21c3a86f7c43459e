import { describe, expect, it } from 'vitest';
import { buildSpline, createPath, sampleSpline, splineToBezier } from '../../src/spline/index.js';
import { createDeriver } from '../../src/state/derive.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';

const points = Array.from({ length: 9 }, (_, i) => ({ x: i * 60, y: (i % 3) * 40 }));

/**
 * A store and a deriver fed with every change, and `check()`: derives, and asserts that the
 * result is what a full recompute of the current document gives.
 */
function watched() {
  const store = createStore({ doc: makeDoc(points) });
  const derive = createDeriver();
  let change;
  store.subscribe((_, c) => (change = c));
  const check = () => {
    const d = derive(store.getState(), change);
    const { doc } = store.getState();
    expect(d.doc).toBe(doc);
    expect(d.samples).toEqual(sampleSpline(doc.points, doc));
    expect(d.spline.coeffs).toEqual(buildSpline(doc.points, doc).coeffs);
    expect(d.bezier).toEqual(splineToBezier(doc.points, doc));
    expect(d.path.length).toBeCloseTo(createPath(doc.points, doc).length, 6);
    return d;
  };
  return { store, check, lastChange: () => change };
}

describe('derive', () => {
  it('matches a full recompute after every kind of edit, moves updated locally', () => {
    const { store, check } = watched();
    check();
    store.actions.movePoint(4, 250, 90);
    expect(check().changed).toEqual([2, 3, 4, 5]);
    store.actions.setOption('closed', true);
    expect(check().changed).toBeNull();
    store.actions.movePoint(0, -10, -10);
    expect(check().changed).toEqual([0, 1, 7, 8]);
    store.actions.deletePoint(3);
    check();
    store.actions.undo();
    check();
  });

  it('updates locally when one point gets or loses its own τ, and moves keep it', () => {
    const { store, check, lastChange } = watched();
    check();
    store.actions.setPointOption(4, 'tension', 0.9);
    expect(lastChange()).toEqual({ kind: 'knot', index: 4, key: 'tension' });
    expect(check().changed).toEqual([3, 4]);
    store.actions.movePoint(4, 260, 10);
    expect(store.getState().doc.points[4]).toEqual({ x: 260, y: 10, tension: 0.9 });
    expect(check().changed).toEqual([2, 3, 4, 5]);
    store.actions.setOption('closed', true);
    check();
    store.actions.setPointOption(0, 'tension', 1);
    expect(check().changed).toEqual([0, 8]);
    store.actions.setPointOption(4, 'tension', undefined);
    expect(store.getState().doc.points[4]).toEqual({ x: 260, y: 10 });
    expect(check().changed).toEqual([3, 4]);
    store.actions.undo();
    expect(check().spline.knots.tension?.[4]).toBe(0.9);
  });

  it('updates a Kochanek–Bartels curve locally when a point gets its own c or b, number for number a rebuild', () => {
    const { store, check } = watched();
    store.actions.setOption('curve', 'kochanek-bartels');
    check();
    store.actions.setPointOption(4, 'continuity', -1);
    expect(check().changed).toEqual([3, 4]);
    store.actions.setPointOption(6, 'bias', 0.5);
    expect(check().changed).toEqual([5, 6]);
    store.actions.movePoint(5, 300, 70);
    expect(check().changed).toEqual([3, 4, 5, 6]);
    store.actions.setPointOption(4, 'continuity', undefined);
    expect(check().changed).toEqual([3, 4]);
  });

  it('rebuilds when the last change does not explain every difference (a move, then that point’s τ)', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derive = createDeriver();
    derive(store.getState());
    store.actions.movePoint(3, 400, -200);
    store.actions.setPointOption(3, 'tension', 0.2);
    const d = derive(store.getState(), { kind: 'knot', index: 3, key: 'tension' });
    expect(d.changed).toBeNull();
    expect(d.spline.coeffs).toEqual(buildSpline(store.getState().doc.points, store.getState().doc).coeffs);
    // …and a τ change, then a move of the same point, seen only as the move.
    store.actions.setPointOption(6, 'tension', 0.9);
    store.actions.movePoint(6, 10, 10);
    const e = derive(store.getState(), { kind: 'move', index: 6 });
    expect(e.changed).toBeNull();
    expect(e.samples).toEqual(sampleSpline(store.getState().doc.points, store.getState().doc));
  });

  it('rebuilds when states were skipped between two moves', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derive = createDeriver();
    derive(store.getState());
    store.actions.movePoint(1, 5, 5);
    store.actions.movePoint(6, 7, 7);
    const d = derive(store.getState(), { kind: 'move', index: 6 });
    expect(d.samples).toEqual(sampleSpline(store.getState().doc.points, store.getState().doc));
  });

  it('returns the same object while nothing changed, and ghosts when comparing', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derive = createDeriver();
    const a = derive(store.getState());
    expect(derive(store.getState())).toBe(a);
    expect(a.ghosts).toBeNull();
    store.actions.setView({ compare: true });
    const b = derive(store.getState());
    expect(b.ghosts?.map((g) => g.tension)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(b.ghosts?.[4].samples).toEqual(sampleSpline(points, { tension: 1 }));
  });
});

describe('derive, the curve-family views', () => {
  it('draws the other families on the same points, says which are this very curve, and counts what a drag changed', () => {
    const store = createStore({ doc: makeDoc(points, { curve: 'kochanek-bartels' }) });
    const derive = createDeriver();
    store.actions.setView({ compareFamilies: true });
    let change;
    store.subscribe((_, c) => (change = c));
    const a = derive(store.getState());
    expect(a.familyGhosts?.map((g) => [g.curve, g.same])).toEqual([
      ['cardinal', 'kochanek-bartels'],
      ['b-spline', null],
      ['natural', null],
    ]);
    expect(a.familyGhosts?.[1].samples).toEqual(sampleSpline(points, { curve: 'b-spline' }));
    const start = store.getState().doc;
    store.actions.beginGesture();
    store.actions.movePoint(4, 250, 90, 'drag');
    const b = derive(store.getState(), change);
    expect(b.changedSince(start)).toEqual([2, 3, 4, 5]);
    store.actions.setOption('curve', 'natural');
    const c = derive(store.getState(), change);
    expect(c.changedSince(start)).toEqual([0, 1, 2, 3, 4, 5, 6, 7]);
    // Under the natural spline the Cardinal and Kochanek–Bartels (c = b = 0) ghosts are one curve: the second says so.
    expect(c.familyGhosts?.map((g) => [g.curve, g.same])).toEqual([
      ['cardinal', null],
      ['kochanek-bartels', 'cardinal'],
      ['b-spline', null],
    ]);
  });

  it('makes the comb, the joints, |P′(u)| and the equal-length ticks on first use, from this document', () => {
    const store = createStore({ doc: makeDoc(points, { tension: 1, grain: 6 }) });
    const d = createDeriver()(store.getState());
    expect(d.comb()).toBe(d.comb());
    // τ = 1: straight chords; the points climb in threes, so p₁, p₄, p₇ lie on a line and only the others turn.
    expect(d.joints().map((j) => j.joint)).toEqual([2, 3, 5, 6]);
    expect(d.paramSpeed().length).toBe(8 * 7);
    const { equalU, equalS: even, every } = d.paramTicks();
    expect([even.length, equalU.length, every]).toEqual([2 * (8 * 6 + 1), 2 * (8 * 6 + 1), 1]);
    equalU.forEach((v, i) => expect(v).toBeCloseTo(d.samples[i], 9));
    // Equal steps of arc length: every chord between neighbours the same (the path is straight pieces, τ = 1).
    const step = d.path.length / 48;
    expect(Math.hypot(even[2] - even[0], even[3] - even[1])).toBeCloseTo(step, 6);
  });

  it('keeps a long path’s views within their budget: a tooth at each end of a segment, a tick every few samples', () => {
    const many = Array.from({ length: 20000 }, (_, i) => ({ x: i * 3, y: (i % 7) * 11 }));
    const d = createDeriver()(createStore({ doc: makeDoc(many) }).getState());
    expect(d.comb().perSegment).toBe(1);
    expect(d.paramSpeed().length).toBe(2 * 19999);
    const { equalU, every } = d.paramTicks();
    expect(every).toBe(20);
    // Every 20th grain sample (grain 20): one a segment, at its start.
    expect([equalU[2], equalU[3]]).toEqual([many[1].x, many[1].y]);
  });

  it('keeps the curve and its views through an edit that changes no geometry, and rebuilds only the ghosts when an overlay toggles', () => {
    const store = createStore({ doc: makeDoc(points, { timing: { ...makeDoc(points).timing, kind: 'keys' } }) });
    const derive = createDeriver();
    let change;
    store.subscribe((_, c) => (change = c));
    const a = derive(store.getState());
    const comb = a.comb();
    store.actions.setPointOption(2, 'speed', 300);
    const b = derive(store.getState(), change);
    expect(b.doc).not.toBe(a.doc);
    expect(b.path).toBe(a.path);
    expect(b.comb()).toBe(comb);
    expect(b.timing()).not.toBe(a.timing());
    store.actions.setView({ compareFamilies: true });
    const c = derive(store.getState(), change);
    expect(c.path).toBe(a.path);
    expect(c.familyGhosts?.map((g) => g.curve)).toEqual(['kochanek-bartels', 'b-spline', 'natural']);
    store.actions.setView({ compareFamilies: false });
    expect(derive(store.getState(), change).familyGhosts).toBeNull();
  });

  it('measures a drag that began by adding its point from the first document with that point', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derive = createDeriver();
    let change;
    store.subscribe((_, c) => (change = c));
    derive(store.getState());
    const start = store.getState().doc;
    store.actions.beginGesture();
    store.actions.insertPoint(3, 150, 60);
    expect(derive(store.getState(), change).changedSince(start)).toEqual([]);
    store.actions.movePoint(3, 160, 90, 'drag');
    expect(derive(store.getState(), change).changedSince(start)).toEqual([1, 2, 3, 4]);
  });

  it('measures a second drag from its own start, not the first one’s', () => {
    const store = createStore({ doc: makeDoc(points) });
    const derive = createDeriver();
    let change;
    store.subscribe((_, c) => (change = c));
    derive(store.getState());
    const first = store.getState().doc;
    store.actions.beginGesture();
    store.actions.movePoint(1, 70, 10, 'drag');
    store.actions.endGesture();
    const second = store.getState().doc;
    store.actions.beginGesture();
    store.actions.movePoint(7, 400, 90, 'drag');
    const d = derive(store.getState(), change);
    expect(d.changedSince(first)).toEqual([0, 1, 2, 5, 6, 7]);
    expect(d.changedSince(second)).toEqual([5, 6, 7]);
  });
});
