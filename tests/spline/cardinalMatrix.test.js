import { describe, expect, it } from 'vitest';
import { cardinalMatrix } from '../../src/spline/index.js';

describe('cardinalMatrix', () => {
  it('is the Catmull-Rom matrix (s = 1/2) at τ = 0', () => {
    // prettier-ignore
    expect(cardinalMatrix(0)).toEqual([
      -0.5, 1.5, -1.5, 0.5,
      1, -2.5, 2, -0.5,
      -0.5, 0, 0.5, 0,
      0, 1, 0, 0,
    ]);
  });

  it('has s = 1/4 at τ = 0.5', () => {
    // prettier-ignore
    expect(cardinalMatrix(0.5)).toEqual([
      -0.25, 1.75, -1.75, 0.25,
      0.5, -2.75, 2.5, -0.25,
      -0.25, 0, 0.25, 0,
      0, 1, 0, 0,
    ]);
  });

  it('has zero tangents (s = 0) at τ = 1: the Hermite basis of straight chords', () => {
    // prettier-ignore
    expect(cardinalMatrix(1).map((v) => v + 0)).toEqual([
      0, 2, -2, 0,
      0, -3, 3, 0,
      0, 0, 0, 0,
      0, 1, 0, 0,
    ]);
  });

  it('rows sum to [0, 0, 0, 1] for any τ, so P(u) reproduces a constant', () => {
    for (const t of [-3, -0.5, 0, 0.3, 1, 2.5]) {
      const m = cardinalMatrix(t);
      const sums = [0, 1, 2, 3].map((r) => m[4 * r] + m[4 * r + 1] + m[4 * r + 2] + m[4 * r + 3]);
      expect(sums.map((v) => (Math.abs(v) < 1e-12 ? 0 : v))).toEqual([0, 0, 0, 1]);
      expect(m.every(Number.isFinite)).toBe(true);
    }
  });

  it('rejects a non-finite tension with a message naming it', () => {
    expect(() => cardinalMatrix(Infinity)).toThrow('tension must be a finite number, got Infinity');
    expect(() => cardinalMatrix(NaN)).toThrow(TypeError);
  });
});
