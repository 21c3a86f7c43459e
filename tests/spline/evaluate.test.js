import { describe, expect, it } from 'vitest';
import { ddxAt, ddyAt, dxAt, dyAt, speedAt, xAt, yAt } from '../../src/spline/evaluate.js';
import {
  buildSpline,
  curvatureOnSegment,
  pointOnSegment,
  secondDerivativeOnSegment,
  STRIDE,
  tangentOnSegment,
} from '../../src/spline/index.js';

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

  // x(u) = 2u³ − 3u² + 4u + 5 and y(u) = −u³ + 0.5u² − 2u + 1, stored as the second segment of
  // three (offset STRIDE), between two segments of NaN that a wrong offset would pick up.
  // At these u every term is a short dyadic fraction, so each value below is exact in binary.
  const known = Float64Array.from([...Array(8).fill(NaN), 2, -3, 4, 5, -1, 0.5, -2, 1, ...Array(8).fill(NaN)]);
  const table = [
    // u, x, y, x′ = 6u² − 6u + 4, y′ = −3u² + u − 2, x″ = 12u − 6, y″ = −6u + 1
    [0, 5, 1, 4, -2, -6, 1],
    [0.5, 6.5, 0, 2.5, -2.25, 0, -2],
    [1, 8, -1.5, 4, -4, 6, -5],
    [0.25, 5.84375, 0.515625, 2.875, -1.9375, -3, -0.5],
  ];

  it.each(table)('evaluates a hand-computed cubic at u = %s, addressed by offset', (u, x, y, x1, y1, x2, y2) => {
    const o = STRIDE;
    expect([xAt(known, o, u), yAt(known, o, u)]).toEqual([x, y]);
    expect([dxAt(known, o, u), dyAt(known, o, u)]).toEqual([x1, y1]);
    expect([ddxAt(known, o, u), ddyAt(known, o, u)]).toEqual([x2, y2]);
    expect(speedAt(known, o, u)).toBe(Math.sqrt(x1 * x1 + y1 * y1));
  });

  it('agrees bit for bit with pointOnSegment, tangentOnSegment and secondDerivativeOnSegment', () => {
    const { coeffs, segments } = buildSpline(
      [
        { x: 10, y: 20 },
        { x: 310.5, y: -40.25 },
        { x: 95.125, y: 400 },
        { x: -60, y: 133.3 },
        { x: 500, y: 12 },
      ],
      { tension: 0.3, closed: true },
    );
    for (let k = 0; k < segments; k++) {
      const o = STRIDE * k;
      for (const u of [0, 0.1, 1 / 3, 0.5, 0.77, 1]) {
        expect(pointOnSegment(coeffs, k, u)).toEqual({ x: xAt(coeffs, o, u), y: yAt(coeffs, o, u) });
        expect(tangentOnSegment(coeffs, k, u)).toEqual({ x: dxAt(coeffs, o, u), y: dyAt(coeffs, o, u) });
        expect(secondDerivativeOnSegment(coeffs, k, u)).toEqual({ x: ddxAt(coeffs, o, u), y: ddyAt(coeffs, o, u) });
        const t = tangentOnSegment(coeffs, k, u);
        expect(speedAt(coeffs, o, u)).toBe(Math.sqrt(t.x * t.x + t.y * t.y));
      }
    }
  });

  it('reads as the Horner form ((a·u + b)·u + c)·u + d, in that order', () => {
    // Operation order decides the last bit; tests elsewhere compare samples exactly.
    const c = Float64Array.from([0.1, 0.2, 0.3, 0.4, 1e16, 3, -1e16, 0.7]);
    for (const u of [0.3, 0.7, 0.9]) {
      expect(xAt(c, 0, u)).toBe(((0.1 * u + 0.2) * u + 0.3) * u + 0.4);
      expect(yAt(c, 0, u)).toBe(((1e16 * u + 3) * u - 1e16) * u + 0.7);
      expect(dxAt(c, 0, u)).toBe((3 * 0.1 * u + 2 * 0.2) * u + 0.3);
      expect(ddyAt(c, 0, u)).toBe(6 * 1e16 * u + 2 * 3);
    }
  });
});
