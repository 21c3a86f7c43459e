// Tests added after mutation testing (npm run mutate): computeCoefficients' block contract
// (first, last, base, out), which sampling in blocks and local updates rely on, on all three
// paths: uniform, uniform with per-knot τ, and non-uniform.
import { describe, expect, it } from 'vitest';
import { computeCoefficients, readKnots, readPoints, resolveOptions, STRIDE } from '../../src/spline/index.js';

const pts = Array.from({ length: 9 }, (_, i) => ({
  x: i * 30 + (i % 2) * 7,
  y: 50 * Math.cos(i),
  ...(i === 4 ? { tension: 0.9 } : {}),
}));
const xy = readPoints(pts);
const cases = [
  ['uniform', { tension: 0.3 }, undefined],
  ['uniform with a per-knot τ', { tension: 0.3 }, readKnots(pts)],
  ['centripetal', { tension: 0.3, alpha: 0.5, ends: 'reflect' }, readKnots(pts)],
  ['chordal, closed', { tension: 0.1, alpha: 1, closed: true }, undefined],
];

describe.each(cases)('computeCoefficients, %s', (_, options, knots) => {
  const opts = resolveOptions(options);
  const full = computeCoefficients(xy, opts, undefined, 0, Infinity, 0, knots);
  const segments = full.length / STRIDE;

  it('computes segments first … last only, leaving the rest of out as it was', () => {
    const out = new Float64Array(full.length).fill(-7);
    expect(computeCoefficients(xy, opts, out, 3, 5, 0, knots)).toBe(out);
    for (let k = 0; k < segments; k++) {
      const row = [...out.subarray(STRIDE * k, STRIDE * (k + 1))];
      expect(row).toEqual(k >= 3 && k <= 5 ? [...full.subarray(STRIDE * k, STRIDE * (k + 1))] : new Array(STRIDE).fill(-7));
    }
  });

  it('stores segment `base` at offset 0, so a block fits a small buffer', () => {
    const block = computeCoefficients(xy, opts, undefined, 4, 6, 4, knots);
    expect(block.length).toBe(3 * STRIDE);
    expect(block).toEqual(full.subarray(4 * STRIDE, 7 * STRIDE));
    const small = new Float64Array(3 * STRIDE);
    expect(computeCoefficients(xy, opts, small, 4, 6, 4, knots)).toBe(small);
    expect(small).toEqual(block);
  });

  it('stops at the last segment however large `last` is, and allocates when out is short', () => {
    const short = new Float64Array(STRIDE);
    const result = computeCoefficients(xy, opts, short, 0, 99, 0, knots);
    expect(result).not.toBe(short);
    expect(result).toEqual(full);
  });
});
