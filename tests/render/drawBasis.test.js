import { describe, expect, it } from 'vitest';
import { blendingWeights } from '../../src/render/drawBasis.js';
import { B_SPLINE_MATRIX, cardinalMatrix } from '../../src/spline/index.js';

describe('blendingWeights', () => {
  it('sum to 1 at every u (a curve moved with its points moves as a whole), for every matrix shown', () => {
    for (const m of [cardinalMatrix(0), cardinalMatrix(0.5), cardinalMatrix(1), cardinalMatrix(0.2, 0.9), B_SPLINE_MATRIX]) {
      for (let i = 0; i <= 10; i++) expect(blendingWeights(m, i / 10).reduce((a, b) => a + b)).toBeCloseTo(1, 12);
    }
  });

  it('give the Cardinal its points at the joints and Catmull-Rom its −1/16, 9/16 at the middle', () => {
    expect(blendingWeights(cardinalMatrix(0.5), 0)).toEqual([0, 1, 0, 0]);
    expect(blendingWeights(cardinalMatrix(0.5), 1)).toEqual([0, 0, 1, 0]);
    const middle = blendingWeights(cardinalMatrix(0), 0.5);
    [-1 / 16, 9 / 16, 9 / 16, -1 / 16].forEach((w, j) => expect(middle[j]).toBeCloseTo(w, 12));
  });

  it('are never negative for the B-spline (its convex hull), and 1/6, 4/6, 1/6 at a joint', () => {
    for (let i = 0; i <= 20; i++)
      for (const w of blendingWeights(B_SPLINE_MATRIX, i / 20)) expect(w).toBeGreaterThanOrEqual(-1e-15);
    [1 / 6, 4 / 6, 1 / 6, 0].forEach((w, j) => expect(blendingWeights(B_SPLINE_MATRIX, 0)[j]).toBeCloseTo(w, 12));
  });
});
