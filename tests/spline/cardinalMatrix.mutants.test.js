// Tests added after mutation testing (npm run mutate): the two-tension matrix of a segment whose
// ends have their own τ, and the check of the second tension.
import { describe, expect, it } from 'vitest';
import { cardinalMatrix } from '../../src/spline/index.js';

describe('cardinalMatrix(τ₀, τ₁)', () => {
  it('puts s₀ = (1 − τ₀)/2 on p_k’s tangent and s₁ = (1 − τ₁)/2 on p_{k+1}’s', () => {
    const s0 = 0.4; // τ₀ = 0.2
    const s1 = 0.1; // τ₁ = 0.8
    // prettier-ignore
    const expected = [
      -s0, 2 - s1, s0 - 2, s1,
      2 * s0, s1 - 3, 3 - 2 * s0, -s1,
      -s0, 0, s0, 0,
      0, 1, 0, 0,
    ];
    cardinalMatrix(0.2, 0.8).forEach((v, i) => expect(v).toBeCloseTo(expected[i], 15));
  });

  it('gives the tangents s₀·(p₂ − p₀) at u = 0 and s₁·(p₃ − p₁) at u = 1', () => {
    const m = cardinalMatrix(0.2, 0.8);
    const G = [1, 4, 9, 16];
    const [a, b, c] = [0, 1, 2].map((r) => m[4 * r] * G[0] + m[4 * r + 1] * G[1] + m[4 * r + 2] * G[2] + m[4 * r + 3] * G[3]);
    expect(c).toBeCloseTo(0.4 * (G[2] - G[0]), 12);
    expect(3 * a + 2 * b + c).toBeCloseTo(0.1 * (G[3] - G[1]), 12);
  });

  it('is M_C when both tensions are equal, and writes into `out` when given one', () => {
    expect(cardinalMatrix(0.3, 0.3)).toEqual(cardinalMatrix(0.3));
    const out = new Array(16).fill(NaN);
    expect(cardinalMatrix(0.2, 0.8, out)).toBe(out);
    expect(out).toEqual(cardinalMatrix(0.2, 0.8));
  });

  it('refuses a non-finite or non-number end tension, naming it', () => {
    expect(() => cardinalMatrix(0, NaN)).toThrow(TypeError);
    expect(() => cardinalMatrix(0, Infinity)).toThrow('tensionEnd must be a finite number, got Infinity');
    expect(() => cardinalMatrix(0, /** @type {any} */ ('0.5'))).toThrow('tensionEnd must be a finite number, got 0.5');
    expect(() => cardinalMatrix(/** @type {any} */ ('0.5'))).toThrow('tension must be a finite number, got 0.5');
  });
});
