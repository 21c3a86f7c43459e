import { describe, expect, it } from 'vitest';
import { buildSpline, headingAt } from '../../src/spline/index.js';

describe('headingAt', () => {
  it('is atan2 of the tangent, y-down angles', () => {
    const s = buildSpline([
      [0, 0],
      [0, 100],
    ]);
    expect(headingAt(s.coeffs, s.segments, s.closed, 0, 0.5)).toBeCloseTo(Math.PI / 2, 12);
    const back = buildSpline([
      [0, 0],
      [-100, 0],
    ]);
    expect(Math.abs(headingAt(back.coeffs, back.segments, back.closed, 0, 0.5))).toBeCloseTo(Math.PI, 12);
  });

  it('uses the travel direction at a zero-tangent end (τ = 1), not 0 or NaN', () => {
    const s = buildSpline(
      [
        [0, 0],
        [0, 100],
        [100, 100],
      ],
      { tension: 1 },
    );
    expect(headingAt(s.coeffs, s.segments, s.closed, 0, 0)).toBeCloseTo(Math.PI / 2, 12);
    expect(headingAt(s.coeffs, s.segments, s.closed, 0, 1)).toBeCloseTo(Math.PI / 2, 12);
    expect(headingAt(s.coeffs, s.segments, s.closed, 1, 0)).toBeCloseTo(0, 12);
    // Within rounding of such an end the tangent is noise too: arriving, the car still faces on.
    for (const u of [1 - 2 ** -52, 1 - 1e-12])
      expect(headingAt(s.coeffs, s.segments, s.closed, 0, u)).toBeCloseTo(Math.PI / 2, 6);
    for (const u of [2 ** -52, 1e-12]) expect(headingAt(s.coeffs, s.segments, s.closed, 1, u)).toBeCloseTo(0, 6);
  });

  it('borrows from the nearest segment with extent when a segment is a single point', () => {
    const s = buildSpline(
      [
        [0, 0],
        [50, 0],
        [50, 0],
        [50, 0],
        [50, -80],
      ],
      { tension: 1 },
    );
    // segments 1 and 2 are points; the next real segment heads −y, the previous +x
    expect(headingAt(s.coeffs, s.segments, s.closed, 2, 0.5)).toBeCloseTo(-Math.PI / 2, 12);
    expect(headingAt(s.coeffs, s.segments, s.closed, 1, 0.5)).toBeCloseTo(0, 12);
  });

  it('is 0 when every point is on one spot', () => {
    const s = buildSpline([
      [5, 5],
      [5, 5],
      [5, 5],
    ]);
    expect(headingAt(s.coeffs, s.segments, s.closed, 1, 0.3)).toBe(0);
  });
});
