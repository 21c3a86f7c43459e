import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildSpline, pointOnSegment, splineToBezier } from '../../src/spline/index.js';
import { optionsArb, pointsArb, scaleOf } from './helpers.js';

/** @param {Float64Array} b @param {number} k @param {number} t */
function bezierAt(b, k, t) {
  const o = 8 * k;
  const s = 1 - t;
  const w = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
  return {
    x: w[0] * b[o] + w[1] * b[o + 2] + w[2] * b[o + 4] + w[3] * b[o + 6],
    y: w[0] * b[o + 1] + w[1] * b[o + 3] + w[2] * b[o + 5] + w[3] * b[o + 7],
  };
}

describe('splineToBezier', () => {
  it('uses b₁ = p_k + m_k/3 and b₂ = p_{k+1} − m_{k+1}/3', () => {
    const pts = [
      [0, 0],
      [30, 0],
      [60, 30],
      [90, 30],
    ];
    const s = 0.25; // τ = 0.5
    const b = splineToBezier(pts, { tension: 0.5 });
    expect(b.length).toBe(24);
    // segment 1: m_1 = s·(p2 − p0) = (15, 7.5), m_2 = s·(p3 − p1) = (15, 7.5)
    expect(Array.from(b.subarray(8, 16))).toEqual([
      30,
      0,
      30 + (s * 60) / 3,
      (s * 30) / 3,
      60 - (s * 60) / 3,
      30 - (s * 30) / 3,
      60,
      30,
    ]);
  });

  it('is empty for fewer than 2 points and has n segments when closed', () => {
    expect(splineToBezier([]).length).toBe(0);
    expect(splineToBezier([[1, 1]]).length).toBe(0);
    expect(
      splineToBezier(
        [
          [0, 0],
          [1, 0],
          [0, 1],
        ],
        { closed: true },
      ).length,
    ).toBe(24);
  });

  it('draws exactly the evaluated curve, to 1e-9 (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 8), optionsArb, fc.double({ min: 0, max: 1, noNaN: true }), (pts, opts, t) => {
        const spline = buildSpline(pts, opts);
        const b = splineToBezier(pts, opts);
        const tol = 1e-9 * scaleOf(pts);
        for (let k = 0; k < spline.segments; k++) {
          const p = pointOnSegment(spline.coeffs, k, t);
          const q = bezierAt(b, k, t);
          expect(Math.abs(p.x - q.x)).toBeLessThanOrEqual(tol);
          expect(Math.abs(p.y - q.y)).toBeLessThanOrEqual(tol);
        }
      }),
    );
  });
});
