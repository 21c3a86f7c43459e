import { describe, expect, it } from 'vitest';
import { drawOwnValues, segmentMeetsBox } from '../../src/render/drawOwnValues.js';
import { THEME } from '../../src/render/theme.js';
import { fakeContext, named } from './fakeContext.js';

const lens = { zoom: 1, ox: 0, oy: 0 };
const rows = [{ key: 'continuity', symbol: 'c' }];
const r = THEME.pointRadius + THEME.ownValue.ringGap;
/** Where the label of the one marked point was drawn (its top-left, CSS px). */
const labelAt = (points, layout) => {
  const ctx = fakeContext();
  drawOwnValues(/** @type {any} */ (ctx), points, rows, lens, layout);
  const [, , x, y] = named(ctx.calls, 'fillText')[0];
  return { x, y };
};
// "c −1.00": 7 characters, 42 px in the fake context; the box is 14 px high.
const WIDTH = 42;

describe('drawOwnValues', () => {
  it('keeps the label below right of its point where no chord to a neighbour crosses it', () => {
    // A valley: both chords go up, away from the corner below.
    const points = [
      { x: 0, y: 0 },
      { x: 100, y: 100, continuity: -1 },
      { x: 200, y: 0 },
    ];
    expect(labelAt(points)).toEqual({ x: 100 + r - 2, y: 100 + r - 2 });
  });

  it('moves it above left at a peak, where the chord down to the right runs through that corner', () => {
    const points = [
      { x: 0, y: 200 },
      { x: 100, y: 100, continuity: -1 },
      { x: 200, y: 200 },
    ];
    expect(labelAt(points)).toEqual({ x: 100 - r + 2 - WIDTH, y: 100 - r + 2 - 14 });
  });

  it('leaves the corners other labels use, and wraps round a closed path for the neighbours', () => {
    // The last point of a closed path: its neighbours are p₁ (below left) and p₀ (below right).
    const points = [
      { x: 200, y: 300 },
      { x: 0, y: 300 },
      { x: 100, y: 100, continuity: -1 },
    ];
    expect(labelAt(points, { closed: true })).toEqual({ x: 100 - r + 2 - WIDTH, y: 100 - r + 2 - 14 });
    // Open, p₂ has only p₁ (below left): below right is free.
    expect(labelAt(points, { closed: false })).toEqual({ x: 100 + r - 2, y: 100 + r - 2 });
    // Above left and below right crossed or taken: what is left is above right.
    const peak = [
      { x: 0, y: 200 },
      { x: 100, y: 100, continuity: -1 },
      { x: 200, y: 200 },
    ];
    expect(labelAt(peak, { taken: ['below-left'] })).toEqual({ x: 100 - r + 2 - WIDTH, y: 100 - r + 2 - 14 });
    const steep = [
      { x: 0, y: 0 },
      { x: 100, y: 100, continuity: -1 },
      { x: 200, y: 200 },
    ];
    expect(labelAt(steep, { taken: ['above-right'] })).toEqual({ x: 100 - r + 2 - WIDTH, y: 100 + r - 2 });
  });
});

describe('segmentMeetsBox', () => {
  const box = { left: 0, top: 0, right: 10, bottom: 10 };
  it('finds segments that cross, touch or lie inside the box, and not those that pass by', () => {
    expect(segmentMeetsBox({ x: -5, y: 5 }, { x: 15, y: 5 }, box)).toBe(true);
    expect(segmentMeetsBox({ x: 2, y: 2 }, { x: 3, y: 3 }, box)).toBe(true);
    expect(segmentMeetsBox({ x: -5, y: -5 }, { x: 0, y: 0 }, box)).toBe(true);
    expect(segmentMeetsBox({ x: -5, y: 20 }, { x: 20, y: 12 }, box)).toBe(false);
    expect(segmentMeetsBox({ x: 11, y: -5 }, { x: 11, y: 15 }, box)).toBe(false);
    expect(segmentMeetsBox({ x: -1, y: 22 }, { x: 22, y: -1 }, box)).toBe(false);
    expect(segmentMeetsBox({ x: -1, y: 12 }, { x: 12, y: -1 }, box)).toBe(true);
  });
});
