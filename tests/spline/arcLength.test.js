import { describe, expect, it } from 'vitest';
import { adaptiveLength, gaussLength, partLength, smoothOn } from '../../src/spline/arcLength.js';
import { buildSpline } from '../../src/spline/buildSpline.js';
import { speedRoots } from '../../src/spline/speedRoots.js';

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

describe('partLength: the roots of P′ say where the kinks are', () => {
  /** Uniform random points: a cusp or a loop in most segments. */
  const spline = () => {
    let seed = 99;
    const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const pts = Array.from({ length: 400 }, () => ({ x: rnd() * 1000, y: rnd() * 1000 }));
    return buildSpline(pts, { tension: 0.5 });
  };

  it('measures every quarter and part of a quarter to 1e-6 of its length, however sharp the turn', () => {
    const { coeffs, segments } = spline();
    const roots = new Float64Array(5);
    let worst = 0;
    let refined = 0;
    for (let k = 0; k < segments; k++) {
      const o = 8 * k;
      const count = speedRoots(coeffs, o, roots);
      for (const [a, b] of [
        [0, 0.25],
        [0.25, 0.5],
        [0.5, 0.75],
        [0.75, 1],
        [0.1, 0.37],
        [0.5, 0.5 + 1e-6],
      ]) {
        const exact = adaptiveLength(coeffs, o, a, b, 1e-15 * (1 + gaussLength(coeffs, o, a, b)));
        worst = Math.max(worst, Math.abs(partLength(coeffs, o, a, b, roots, count) - exact) / exact);
        if (!smoothOn(roots, count, a, b)) refined++;
      }
    }
    expect(worst).toBeLessThan(1e-6);
    // the rule is chosen where it matters: most pieces here have a root near
    expect(refined).toBeGreaterThan(400);
  });

  it('integrates a kink exactly: a cusp at u = 0.3, and turns from w = 0.1 to 1e-12 wide', () => {
    const roots = new Float64Array(5);
    // x′ = 3(u − 0.3)(u − 0.9), y′ = 6(u − 0.3)·s: P′ = (u − 0.3)·(3(u − 0.9), 6s), no turn but a cusp.
    const cusp = Float64Array.from([1, -1.8, 0.81, 0, 0, 3, -1.8, 0]);
    const count = speedRoots(cusp, 0, roots);
    const exact = adaptiveLength(cusp, 0, 0, 1, 1e-14);
    // on the whole segment at once (createPath measures quarters, closer still)
    expect(Math.abs(partLength(cusp, 0, 0, 1, roots, count) - exact) / exact).toBeLessThan(1e-7);
    // One Gauss–Legendre rule misses the kink by far more.
    expect(Math.abs(gaussLength(cusp, 0, 0, 1) - exact) / exact).toBeGreaterThan(1e-4);
    for (const w of [0.1, 1e-3, 1e-6, 1e-9, 1e-12]) {
      // P′ = (u − z₁)(u − z₂) read as x′ + i·y′, z₁ = 0.4 + i·w (the turn), z₂ = 0.9 − 2i (far).
      const r = 0.4;
      const turn = Float64Array.from([1 / 3, -(r + 0.9) / 2, 0.9 * r + 2 * w, 0, 0, -(w - 2) / 2, 0.9 * w - 2 * r, 0]);
      const n = speedRoots(turn, 0, roots);
      // The reference splits at the turn, where the kink's factor is nearly straight on each side.
      const reference = adaptiveLength(turn, 0, 0, r, 1e-15) + adaptiveLength(turn, 0, r, 1, 1e-15);
      let quarters = 0;
      for (let j = 0; j < 4; j++) quarters += partLength(turn, 0, j / 4, (j + 1) / 4, roots, n);
      expect(Math.abs(quarters - reference) / reference).toBeLessThan(1e-7);
      expect(Math.abs(gaussLength(turn, 0, 0.25, 0.5) - adaptiveLength(turn, 0, 0.25, 0.5, 1e-14))).toBeGreaterThan(
        w < 1e-2 ? 1e-7 : 0,
      );
    }
  });
});
