import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { speedRoots } from '../../src/spline/speedRoots.js';
import { speedAt } from '../../src/spline/evaluate.js';

/** lead · ∏ √((u − r)² + w²), from speedRoots' answer. */
function product(roots, count, u) {
  let v = roots[4];
  for (let k = 0; k < count; k++) v *= Math.hypot(u - roots[2 * k], roots[2 * k + 1]);
  return v;
}

describe('speedRoots', () => {
  it('factors the speed: |P′(u)| = lead · ∏ √((u − r)² + w²) (property)', () => {
    const c = fc.double({ min: -1000, max: 1000, noNaN: true });
    fc.assert(
      fc.property(fc.array(c, { minLength: 8, maxLength: 8 }), fc.double({ min: -1, max: 2, noNaN: true }), (cs, u) => {
        const coeffs = Float64Array.from(cs);
        const roots = new Float64Array(5);
        const count = speedRoots(coeffs, 0, roots);
        const speed = speedAt(coeffs, 0, u);
        const scale =
          3 * (Math.abs(cs[0]) + Math.abs(cs[4])) + 2 * (Math.abs(cs[1]) + Math.abs(cs[5])) + Math.abs(cs[2]) + Math.abs(cs[6]);
        expect(Math.abs(product(roots, count, u) - speed)).toBeLessThanOrEqual(4e-9 * scale + 1e-150); // speedAt squares: below 1e-154 it underflows
      }),
      { numRuns: 500 },
    );
  });

  it('finds a cusp where it is: P′ = 0 at u = 0.3 gives a root r = 0.3, w = 0', () => {
    // x = (u − 0.3)³ + … would be smooth; a cusp: x′ = 3(u − 0.3)(u − 0.9), y′ = 6(u − 0.3)
    // x = u³ − 1.8u² + 0.81u, y = 3u² − 1.8u
    const coeffs = Float64Array.from([1, -1.8, 0.81, 0, 0, 3, -1.8, 0]);
    const roots = new Float64Array(5);
    expect(speedRoots(coeffs, 0, roots)).toBe(2);
    const near = Math.abs(roots[0] - 0.3) < Math.abs(roots[2] - 0.3) ? 0 : 1;
    expect(roots[2 * near]).toBeCloseTo(0.3, 12);
    expect(roots[2 * near + 1]).toBeLessThan(1e-12);
  });

  it('a straight P′ (a parabola) has one root, a constant one (a line) none', () => {
    const roots = new Float64Array(5);
    // x = u², y = u: P′ = (2u, 1) = 1 + 2u·(1/i)…: |P′| = √(4u² + 1), a root at u = 0 ± i/2
    expect(speedRoots(Float64Array.from([0, 1, 0, 0, 0, 0, 1, 0]), 0, roots)).toBe(1);
    expect(roots[0]).toBeCloseTo(0, 14);
    expect(roots[1]).toBeCloseTo(0.5, 14);
    expect(roots[4]).toBeCloseTo(2, 14);
    expect(speedRoots(Float64Array.from([0, 0, 3, 1, 0, 0, 4, 2]), 0, roots)).toBe(0);
    expect(speedRoots(new Float64Array(8), 0, roots)).toBe(0);
  });
});
