import { describe, expect, it } from 'vitest';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { hitPoint, nearestOnCurve } from '../../src/ui/hitTest.js';

describe('hitPoint', () => {
  const pts = [
    { x: 0, y: 0 },
    { x: 10, y: 0 },
    { x: 100, y: 100 },
  ];
  it('finds the nearest point within the radius', () => {
    expect(hitPoint(pts, 7, 1, 9)).toBe(1);
    expect(hitPoint(pts, 50, 50, 9)).toBe(-1);
    expect(hitPoint(pts, 90, 90, 22)).toBe(2);
  });
  it('lets the selected point win a tie', () => {
    expect(hitPoint(pts, 5, 0, 9, 0)).toBe(0);
    expect(hitPoint(pts, 5, 0, 9, -1)).toBe(1);
  });
});

describe('nearestOnCurve', () => {
  it('finds the exact nearest point of a straight segment', () => {
    const state = {
      doc: makeDoc([
        { x: 0, y: 0 },
        { x: 100, y: 0 },
      ]),
      view: DEFAULT_VIEW,
      selected: -1,
      hoverSegment: -1,
    };
    const near = nearestOnCurve(createDeriver()(/** @type {any} */ (state)), 37, 12);
    expect(near?.segment).toBe(0);
    expect(near?.x).toBeCloseTo(37, 6);
    expect(near?.y).toBeCloseTo(0, 9);
    expect(near?.distance).toBeCloseTo(12, 6);
  });
  it('is null without segments', () => {
    const state = { doc: makeDoc([{ x: 0, y: 0 }]), view: DEFAULT_VIEW, selected: -1, hoverSegment: -1 };
    expect(nearestOnCurve(createDeriver()(/** @type {any} */ (state)), 1, 1)).toBeNull();
  });
});
