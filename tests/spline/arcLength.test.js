import { describe, expect, it } from 'vitest';
import { adaptiveLength, gaussLength } from '../../src/spline/arcLength.js';

describe('arcLength', () => {
  it('is exact for a straight segment', () => {
    const line = Float64Array.from([0, 0, 3, 1, 0, 0, 4, 2]); // (1 + 3u, 2 + 4u)
    expect(gaussLength(line, 0, 0, 1)).toBeCloseTo(5, 14);
    expect(gaussLength(line, 0, 0.2, 0.7)).toBeCloseTo(2.5, 14);
  });

  it('measures the parabola y = x² on [0, 1] to 1e-12', () => {
    const parabola = Float64Array.from([0, 0, 1, 0, 0, 1, 0, 0]);
    const exact = Math.sqrt(5) / 2 + Math.asinh(2) / 4;
    expect(adaptiveLength(parabola, 0, 0, 1, 1e-13)).toBeCloseTo(exact, 12);
  });

  it('resolves a cusp, where the speed has a kink', () => {
    // x = (u − ½)², y = 0: goes left then back right; length ¼ + ¼.
    const cusp = Float64Array.from([0, 1, -1, 0.25, 0, 0, 0, 0]);
    expect(gaussLength(cusp, 0, 0, 1)).not.toBeCloseTo(0.5, 6);
    expect(adaptiveLength(cusp, 0, 0, 1, 1e-10)).toBeCloseTo(0.5, 9);
  });
});
