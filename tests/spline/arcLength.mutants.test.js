// Tests added after mutation testing (npm run mutate): the quadrature rule on its own, where
// the adaptive refinement cannot hide a wrong node, and the depth bound of the refinement.
import { describe, expect, it } from 'vitest';
import { adaptiveLength, gaussLength } from '../../src/spline/arcLength.js';

/** One segment, x(u) = a·u³ + b·u² + c·u + d, y(u) = 0. */
const alongX = (a, b, c, d = 0) => Float64Array.from([a, b, c, d, 0, 0, 0, 0]);

describe('gaussLength', () => {
  it('is exact for a speed that is a polynomial of degree ≤ 9, on any sub-interval', () => {
    // x = u³ moves monotonically: speed 3u², length b³ − a³. Off-centre intervals make the
    // speed's odd part non-zero, which only correct, symmetric nodes integrate away.
    for (const [a, b] of [
      [0, 1],
      [0.1, 0.7],
      [0.55, 0.6],
    ]) {
      expect(gaussLength(alongX(1, 0, 0), 0, a, b)).toBeCloseTo(b ** 3 - a ** 3, 14);
    }
    // x = 2u³ + u² + u: speed 6u² + 2u + 1 > 0, length [2u³ + u² + u] from a to b.
    const x = (u) => 2 * u ** 3 + u ** 2 + u;
    expect(gaussLength(alongX(2, 1, 1), 0, 0.2, 0.9)).toBeCloseTo(x(0.9) - x(0.2), 14);
  });

  it('reads the segment at its offset', () => {
    const two = Float64Array.from([...alongX(0, 0, 5), ...alongX(1, 0, 0)]);
    expect(gaussLength(two, 0, 0, 1)).toBeCloseTo(5, 14);
    expect(gaussLength(two, 8, 0, 1)).toBeCloseTo(1, 14);
  });
});

describe('adaptiveLength', () => {
  it('resolves a kink of the speed that plain Gauss–Legendre misses', () => {
    // x = (u − 0.3)²: the speed 2|u − 0.3| has a kink at 0.3; the length is 0.3² + 0.7².
    const kink = alongX(0, 1, -0.6, 0.09);
    const exact = 0.3 ** 2 + 0.7 ** 2;
    expect(Math.abs(gaussLength(kink, 0, 0, 1) - exact)).toBeGreaterThan(1e-3);
    for (const tol of [1e-6, 1e-9]) expect(Math.abs(adaptiveLength(kink, 0, 0, 1, tol) - exact)).toBeLessThanOrEqual(tol);
  });

  it('stops at its depth bound when the halves can never agree (the speed overflows to Infinity)', () => {
    // Infinity − Infinity is NaN, so no tolerance is ever met: only the depth bound ends it.
    const huge = alongX(1e308, 0, 1e308);
    expect(adaptiveLength(huge, 0, 0, 1, 1e-6)).toBe(Infinity);
  });
});
