// Tests added after mutation testing (npm run mutate): the phantom end points in y as well as x
// (the existing tests' end chords were horizontal, so the y formula was never checked).
import { describe, expect, it } from 'vitest';
import { segmentGeometry } from '../../src/spline/index.js';

// p0 … p3, with end chords that are not horizontal: p1 − p0 = (3, 4), p3 − p2 = (−3, 7).
const xy = Float64Array.from([0, 0, 3, 4, 10, -2, 7, 5]);
const g = () => new Float64Array(8);

describe('segmentGeometry, phantom ends', () => {
  it("reflects p₀ through p₁ for 'reflect': p₋₁ = 2p₀ − p₁ in both coordinates", () => {
    const out = g();
    expect(segmentGeometry(xy, 0, false, 'reflect', out) & 1).toBe(1);
    expect([...out]).toEqual([-3, -4, 0, 0, 3, 4, 10, -2]);
  });

  it("reflects the last point through the one before for 'reflect': pₙ = 2pₙ₋₁ − pₙ₋₂", () => {
    const out = g();
    expect(segmentGeometry(xy, 2, false, 'reflect', out) & 8).toBe(8);
    expect([...out]).toEqual([3, 4, 10, -2, 7, 5, 4, 12]);
  });

  it("duplicates the end points for 'duplicate', the lab's rule", () => {
    const first = g();
    const last = g();
    segmentGeometry(xy, 0, false, 'duplicate', first);
    segmentGeometry(xy, 2, false, 'duplicate', last);
    expect([...first]).toEqual([0, 0, 0, 0, 3, 4, 10, -2]);
    expect([...last]).toEqual([3, 4, 10, -2, 7, 5, 7, 5]);
  });

  it('has no phantom on a closed curve: the neighbours wrap around', () => {
    const out = g();
    expect(segmentGeometry(xy, 0, true, 'reflect', out)).toBe(0);
    expect([...out]).toEqual([7, 5, 0, 0, 3, 4, 10, -2]);
    expect(segmentGeometry(xy, 3, true, 'reflect', out)).toBe(0);
    expect([...out]).toEqual([10, -2, 7, 5, 0, 0, 3, 4]);
  });
});
