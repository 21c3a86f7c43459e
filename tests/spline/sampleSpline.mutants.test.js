// Tests added after mutation testing (npm run mutate): curves of more segments than one block
// of coefficients (128), the sample counts at 0 and 1 point, and the `out` buffer contract.
import { describe, expect, it } from 'vitest';
import { buildSpline, pointOnSegment, sampleBuilt, sampleCount, sampleSpline } from '../../src/spline/index.js';

/** A wavy open polyline of n points. @param {number} n */
const wave = (n) => Array.from({ length: n }, (_, i) => ({ x: i * 7, y: 40 * Math.sin(i * 0.7) + (i % 3) * 5 }));

describe('sampleSpline beyond one block of segments', () => {
  it.each([
    [300, { grain: 3 }],
    [260, { grain: 2, closed: true, tension: 0.2 }],
    [200, { grain: 4, alpha: 0.5, ends: 'reflect' }],
  ])('%i points %j: every sample is P(j/grain) of its segment', (n, options) => {
    const pts = wave(n);
    const spline = buildSpline(pts, options);
    const samples = sampleSpline(pts, options);
    expect(spline.segments).toBeGreaterThan(128);
    expect(samples).toEqual(sampleBuilt(spline));
    const { grain } = spline.options;
    for (const k of [0, 127, 128, 129, spline.segments - 1]) {
      for (const j of [0, 1, grain - 1]) {
        const p = pointOnSegment(spline.coeffs, k, j / grain);
        const i = k * grain + j;
        expect(samples[2 * i]).toBeCloseTo(p.x, 9);
        expect(samples[2 * i + 1]).toBeCloseTo(p.y, 9);
      }
    }
  });
});

describe('sampleCount', () => {
  it('is 0 for no point, 1 for one, segments·grain + 1 otherwise', () => {
    expect(sampleCount(0)).toBe(0);
    expect(sampleCount(0, { closed: true })).toBe(0);
    expect(sampleCount(1, { grain: 7 })).toBe(1);
    expect(sampleCount(2, { grain: 7 })).toBe(8);
    expect(sampleCount(2, { grain: 7, closed: true })).toBe(8);
    expect(sampleCount(3, { grain: 7, closed: true })).toBe(22);
  });

  it('matches what sampleSpline returns for 0 and 1 point', () => {
    expect(sampleSpline([]).length).toBe(0);
    expect([...sampleSpline([{ x: 3, y: -4 }], { grain: 9 })]).toEqual([3, -4]);
    expect([...sampleBuilt(buildSpline([{ x: 3, y: -4 }]))]).toEqual([3, -4]);
  });
});

describe('the out buffer', () => {
  const pts = wave(5);
  const size = 2 * sampleCount(5, { grain: 4 });

  it('is returned itself when it has exactly the samples’ size', () => {
    const out = new Float64Array(size);
    expect(sampleSpline(pts, { grain: 4 }, out)).toBe(out);
    expect(sampleBuilt(buildSpline(pts, { grain: 4 }), out)).toBe(out);
  });

  it('is used through a view of its start when larger, and replaced when shorter', () => {
    const larger = new Float64Array(size + 6).fill(-1);
    const view = sampleSpline(pts, { grain: 4 }, larger);
    expect(view.buffer).toBe(larger.buffer);
    expect(view.length).toBe(size);
    expect([...larger.subarray(size)]).toEqual([-1, -1, -1, -1, -1, -1]);
    const shorter = new Float64Array(size - 2);
    const fresh = sampleSpline(pts, { grain: 4 }, shorter);
    expect(fresh.buffer).not.toBe(shorter.buffer);
    expect(fresh).toEqual(view);
  });
});
