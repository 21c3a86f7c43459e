// Tests added after mutation testing (npm run mutate): the second derivative and the curvature
// on segments whose every coefficient is non-zero, so that a sign or coefficient slip shows.
import { describe, expect, it } from 'vitest';
import {
  curvatureOnSegment,
  ddxAt,
  ddyAt,
  dxAt,
  dyAt,
  pointOnSegment,
  secondDerivativeOnSegment,
  tangentOnSegment,
  xAt,
  yAt,
} from '../../src/spline/index.js';

// Two segments: x(u) = 2u³ − 3u² + 5u + 7, y(u) = −u³ + 4u² − 2u + 1, then x = u³ + u² + u + 1, y = 3u³ − 2u² − u + 4.
const coeffs = Float64Array.from([2, -3, 5, 7, -1, 4, -2, 1, 1, 1, 1, 1, 3, -2, -1, 4]);
const poly = {
  x: [(u) => 2 * u ** 3 - 3 * u ** 2 + 5 * u + 7, (u) => u ** 3 + u ** 2 + u + 1],
  y: [(u) => -(u ** 3) + 4 * u ** 2 - 2 * u + 1, (u) => 3 * u ** 3 - 2 * u ** 2 - u + 4],
};
const d2 = { x: [(u) => 12 * u - 6, (u) => 6 * u + 2], y: [(u) => -6 * u + 8, (u) => 18 * u - 4] };

describe('evaluate, on full cubics', () => {
  it('gives P″(u) = 6a·u + 2b for x and y, segment by segment', () => {
    for (const k of [0, 1]) {
      for (const u of [0, 0.3, 1]) {
        expect(secondDerivativeOnSegment(coeffs, k, u)).toEqual({ x: d2.x[k](u), y: d2.y[k](u) });
        expect(ddxAt(coeffs, 8 * k, u)).toBe(d2.x[k](u));
        expect(ddyAt(coeffs, 8 * k, u)).toBe(d2.y[k](u));
      }
    }
  });

  it('has derivatives that are the derivatives of the values (central differences)', () => {
    const h = 1e-5;
    for (const k of [0, 1]) {
      const o = 8 * k;
      for (const u of [0.2, 0.5, 0.9]) {
        expect(pointOnSegment(coeffs, k, u).x).toBeCloseTo(poly.x[k](u), 12);
        expect(pointOnSegment(coeffs, k, u).y).toBeCloseTo(poly.y[k](u), 12);
        expect(dxAt(coeffs, o, u)).toBeCloseTo((xAt(coeffs, o, u + h) - xAt(coeffs, o, u - h)) / (2 * h), 6);
        expect(dyAt(coeffs, o, u)).toBeCloseTo((yAt(coeffs, o, u + h) - yAt(coeffs, o, u - h)) / (2 * h), 6);
        const t = tangentOnSegment(coeffs, k, u);
        expect(ddxAt(coeffs, o, u)).toBeCloseTo((dxAt(coeffs, o, u + h) - dxAt(coeffs, o, u - h)) / (2 * h), 6);
        expect(ddyAt(coeffs, o, u)).toBeCloseTo((dyAt(coeffs, o, u + h) - dyAt(coeffs, o, u - h)) / (2 * h), 6);
        expect(t).toEqual({ x: dxAt(coeffs, o, u), y: dyAt(coeffs, o, u) });
      }
    }
  });

  it('gives the signed curvature (x′y″ − y′x″)/|P′|³, negative when the curve turns clockwise', () => {
    // x = u², y = u: d1 = (2u, 1), d2 = (2, 0), so κ = −2 / (4u² + 1)^{3/2}, which needs the x″ term.
    const sideways = Float64Array.from([0, 1, 0, 0, 0, 0, 1, 0]);
    for (const u of [0, 0.5, 1]) {
      expect(curvatureOnSegment(sideways, 0, u)).toBeCloseTo(-2 / (4 * u * u + 1) ** 1.5, 12);
    }
    // The full cubics against the formula written out from the polynomials above.
    for (const k of [0, 1]) {
      for (const u of [0.1, 0.6]) {
        const x1 = dxAt(coeffs, 8 * k, u);
        const y1 = dyAt(coeffs, 8 * k, u);
        const expected = (x1 * d2.y[k](u) - y1 * d2.x[k](u)) / Math.hypot(x1, y1) ** 3;
        expect(curvatureOnSegment(coeffs, k, u)).toBeCloseTo(expected, 12);
      }
    }
  });
});
