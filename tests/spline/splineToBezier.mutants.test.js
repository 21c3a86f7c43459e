// Tests added after mutation testing (npm run mutate): coefficientsToBezier's `out` contract.
import { describe, expect, it } from 'vitest';
import { buildSpline, coefficientsToBezier } from '../../src/spline/index.js';

const spline = buildSpline(
  [
    { x: 0, y: 0 },
    { x: 50, y: 80 },
    { x: 120, y: 10 },
    { x: 200, y: 60 },
  ],
  { tension: 0.3 },
);
const size = 8 * spline.segments;

describe('coefficientsToBezier into out', () => {
  it('writes into out and returns it when it holds 8·segments numbers or more', () => {
    const reference = coefficientsToBezier(spline);
    expect(reference.length).toBe(size);
    const exact = new Float64Array(size);
    expect(coefficientsToBezier(spline, exact)).toBe(exact);
    expect(exact).toEqual(reference);
    const larger = new Float64Array(size + 8).fill(-1);
    expect(coefficientsToBezier(spline, larger)).toBe(larger);
    expect(larger.subarray(0, size)).toEqual(reference);
    // nothing is written past the last segment
    expect([...larger.subarray(size)]).toEqual(new Array(8).fill(-1));
  });

  it('returns a new array of 8·segments numbers when out is too short, leaving out alone', () => {
    const short = new Float64Array(size - 1).fill(-1);
    const result = coefficientsToBezier(spline, short);
    expect(result).not.toBe(short);
    expect(result).toEqual(coefficientsToBezier(spline));
    expect(short.every((v) => v === -1)).toBe(true);
  });
});
