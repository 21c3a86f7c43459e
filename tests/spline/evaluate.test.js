import { describe, expect, it } from 'vitest';
import { curvatureOnSegment, pointOnSegment, secondDerivativeOnSegment, tangentOnSegment } from '../../src/spline/index.js';

// One segment written as coefficients: x(u) = u, y(u) = u² (a parabola), and y(u) = u³.
const parabola = Float64Array.from([0, 0, 1, 0, 0, 1, 0, 0]);
const cubic = Float64Array.from([0, 0, 1, 0, 1, 0, 0, 0]);

describe('evaluate', () => {
  it('evaluates P, P′ and P″ by Horner', () => {
    expect(pointOnSegment(cubic, 0, 0.5)).toEqual({ x: 0.5, y: 0.125 });
    expect(tangentOnSegment(cubic, 0, 0.5)).toEqual({ x: 1, y: 0.75 });
    expect(secondDerivativeOnSegment(cubic, 0, 0.5)).toEqual({ x: 0, y: 3 });
  });

  it('gives the curvature of y = x², 2 / (1 + 4x²)^{3/2}', () => {
    for (const u of [0, 0.25, 0.5, 1]) {
      expect(curvatureOnSegment(parabola, 0, u)).toBeCloseTo(2 / (1 + 4 * u * u) ** 1.5, 12);
    }
  });

  it('gives 0, not NaN, where the tangent vanishes', () => {
    expect(curvatureOnSegment(new Float64Array(8), 0, 0.5)).toBe(0);
  });
});
