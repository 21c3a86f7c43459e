import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  computeCoefficients,
  readPoints,
  resolveOptions,
  segmentGeometry,
  STRIDE,
  tangentOnSegment,
} from '../../src/spline/index.js';
import { spreadPointsArb } from './helpers.js';

describe('computeCoefficients', () => {
  it('matches one segment worked by hand (τ = 0.5, s = 1/4)', () => {
    // p_{k−1} = (0,0), p_k = (1,0), p_{k+1} = (2,1), p_{k+2} = (3,1); segment 1 of 4 points.
    const xy = readPoints([
      [0, 0],
      [1, 0],
      [2, 1],
      [3, 1],
    ]);
    const c = computeCoefficients(xy, resolveOptions({ tension: 0.5 }));
    // x: a = −¼·0 + 1.75·1 − 1.75·2 + ¼·3 = −1, b = ½·0 − 2.75 + 5 − ¾ = 1.5, c = ¼·(2 − 0) = 0.5, d = 1
    // y: a = 0 + 0 − 1.75 + 0.25 = −1.5,       b = 0 + 0 + 2.5 − 0.25 = 2.25, c = 0.25,           d = 0
    expect(Array.from(c.subarray(STRIDE, 2 * STRIDE))).toEqual([-1, 1.5, 0.5, 1, -1.5, 2.25, 0.25, 0]);
  });

  it('gives the Cardinal end tangents s·(p_{k+1} − p_{k−1}) at α = 0', () => {
    const pts = [
      [0, 0],
      [40, 10],
      [90, -20],
      [130, 60],
      [200, 0],
    ];
    const xy = readPoints(pts);
    for (const tension of [0, 0.3, 1, -0.5]) {
      const s = (1 - tension) / 2;
      const c = computeCoefficients(xy, resolveOptions({ tension }));
      for (let k = 1; k <= 2; k++) {
        const t0 = tangentOnSegment(c, k, 0);
        expect(t0.x).toBeCloseTo(s * (pts[k + 1][0] - pts[k - 1][0]), 10);
        expect(t0.y).toBeCloseTo(s * (pts[k + 1][1] - pts[k - 1][1]), 10);
        const t1 = tangentOnSegment(c, k, 1);
        expect(t1.x).toBeCloseTo(s * (pts[k + 2][0] - pts[k][0]), 10);
      }
    }
  });

  it('is the uniform form when the non-uniform formula has equal knot intervals', () => {
    // α > 0 with every chord of length 1: all knot intervals are 1, so the curve is the uniform one.
    const pts = [
      [0, 0],
      [1, 0],
      [1, 1],
      [2, 1],
      [2, 2],
    ];
    const xy = readPoints(pts);
    const u = computeCoefficients(xy, resolveOptions({ tension: 0.3, alpha: 0 }));
    const c = computeCoefficients(xy, resolveOptions({ tension: 0.3, alpha: 0.5 }));
    // The duplicated end phantoms have zero-length chords, so compare interior segments only.
    for (let i = STRIDE; i < 3 * STRIDE; i++) expect(c[i]).toBeCloseTo(u[i], 12);
  });

  it('makes phantom end points as asked', () => {
    const xy = readPoints([
      [0, 0],
      [10, 0],
      [20, 5],
    ]);
    const g = new Float64Array(8);
    expect(segmentGeometry(xy, 0, false, 'duplicate', g)).toBe(1);
    expect(Array.from(g.subarray(0, 2))).toEqual([0, 0]);
    segmentGeometry(xy, 0, false, 'reflect', g);
    expect(Array.from(g.subarray(0, 2))).toEqual([-10, 0]);
    expect(segmentGeometry(xy, 1, false, 'reflect', g)).toBe(8);
    expect(Array.from(g.subarray(6, 8))).toEqual([30, 10]);
    expect(segmentGeometry(xy, 2, true, 'reflect', g)).toBe(0);
    expect(Array.from(g)).toEqual([10, 0, 20, 5, 0, 0, 10, 0]);
  });

  it('is C1 at the joints: uniform exactly, non-uniform in the knot parameter (property)', () => {
    fc.assert(
      fc.property(
        spreadPointsArb(3, 9, 1),
        fc.double({ min: -0.5, max: 1, noNaN: true }),
        fc.boolean(),
        fc.constantFrom(0, 0.5, 1),
        (pts, tension, closed, alpha) => {
          const n = pts.length;
          // a closed curve's closing chord must have extent too
          fc.pre(!closed || Math.hypot(pts[0].x - pts[n - 1].x, pts[0].y - pts[n - 1].y) >= 1);
          const xy = readPoints(pts);
          const c = computeCoefficients(xy, resolveOptions({ tension, closed, alpha }));
          const segments = closed ? n : n - 1;
          const scale = 1e-9 * Math.max(1, ...pts.map((p) => Math.abs(p.x) + Math.abs(p.y)));
          for (let k = 0; k + 1 < segments || (closed && k < segments); k++) {
            const next = (k + 1) % segments;
            const end = tangentOnSegment(c, k, 1);
            const start = tangentOnSegment(c, next, 0);
            // dP/dt = dP/du / Δt; Δt_k = |p_{k+1} − p_k|^α
            const pk = pts[k + 1 === n ? 0 : k + 1];
            const dtK = Math.hypot(pk.x - pts[k].x, pk.y - pts[k].y) ** alpha;
            const q = pts[(k + 2) % n];
            const dtNext = Math.hypot(q.x - pk.x, q.y - pk.y) ** alpha;
            expect(Math.abs(end.x / dtK - start.x / dtNext)).toBeLessThanOrEqual(scale * 10);
            expect(Math.abs(end.y / dtK - start.y / dtNext)).toBeLessThanOrEqual(scale * 10);
          }
        },
      ),
    );
  });
});
