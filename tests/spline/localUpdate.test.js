import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  affectedSegments,
  buildSpline,
  createPath,
  createPathFromSpline,
  moveSplinePoint,
  sampleBuilt,
  sampleSpline,
  updatePath,
  updateSamples,
} from '../../src/spline/index.js';
import { coord, optionsArb, pointsArb } from './helpers.js';

describe('local control', () => {
  it('names the four segments k − 2 … k + 1 a point influences', () => {
    expect(affectedSegments(5, 9, false)).toEqual([3, 4, 5, 6]);
    expect(affectedSegments(0, 9, false)).toEqual([0, 1]);
    expect(affectedSegments(1, 9, false)).toEqual([0, 1, 2]);
    expect(affectedSegments(9, 9, false)).toEqual([7, 8]);
    expect(affectedSegments(0, 10, true)).toEqual([0, 1, 8, 9]);
    expect(affectedSegments(1, 3, true)).toEqual([0, 1, 2]);
    // a family that reaches every segment (a global one) gets each segment once, and ends
    expect(affectedSegments(2, 5, false, Infinity, Infinity)).toEqual([0, 1, 2, 3, 4]);
    expect(affectedSegments(4, 5, true, Infinity, Infinity)).toEqual([0, 1, 2, 3, 4]);
  });

  it('changes only those segments: moving a point leaves all other samples as they were', () => {
    const pts = Array.from({ length: 12 }, (_, i) => ({ x: i * 50, y: (i % 2) * 80 }));
    const before = sampleSpline(pts, { grain: 10 });
    const moved = pts.map((p, i) => (i === 6 ? { x: 310, y: -40 } : p));
    const after = sampleSpline(moved, { grain: 10 });
    for (let i = 0; i < before.length / 2; i++) {
      const segment = Math.min(Math.floor(i / 10), 10);
      const changed = before[2 * i] !== after[2 * i] || before[2 * i + 1] !== after[2 * i + 1];
      if (changed) expect(affectedSegments(6, 11, false)).toContain(segment === 10 && i % 10 === 0 ? 9 : segment);
    }
  });

  it('an in-place update equals a full recompute: spline, samples and path (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 10), optionsArb, fc.nat(), coord, coord, (pts, opts, pick, x, y) => {
        const index = pick % pts.length;
        const spline = buildSpline(pts, opts);
        const samples = sampleBuilt(spline);
        const path = createPathFromSpline(spline);

        const changed = moveSplinePoint(spline, index, x, y);
        updateSamples(samples, spline, changed);
        updatePath(path, changed);

        const moved = pts.map((p, i) => (i === index ? { x, y } : p));
        const full = buildSpline(moved, opts);
        expect(spline.coeffs).toEqual(full.coeffs);
        expect(samples).toEqual(sampleSpline(moved, opts));
        const fresh = createPath(moved, opts);
        expect(path.length).toBeCloseTo(fresh.length, 6);
        for (let i = 0; i < path.table.length; i++) expect(path.table[i]).toBeCloseTo(fresh.table[i], 6);
        const d = path.length * 0.37;
        expect(path.pointAt(d).x).toBeCloseTo(fresh.pointAt(d).x, 5);
      }),
    );
  });

  it('rejects a bad index or coordinate and changes nothing', () => {
    const spline = buildSpline([
      [0, 0],
      [1, 1],
      [2, 0],
    ]);
    const copy = spline.coeffs.slice();
    expect(() => moveSplinePoint(spline, 3, 0, 0)).toThrow('index must be an integer in [0, 2], got 3');
    expect(() => moveSplinePoint(spline, 1, NaN, 0)).toThrow('x is NaN');
    expect(spline.coeffs).toEqual(copy);
  });
});
