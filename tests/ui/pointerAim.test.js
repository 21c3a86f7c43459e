import { describe, expect, it } from 'vitest';
import { buildSpline, STRIDE } from '../../src/spline/index.js';
import { insertedAt } from '../../src/ui/pointerAim.js';

const points = [
  { x: 0, y: 0 },
  { x: 100, y: 200 },
  { x: 200, y: 0 },
  { x: 300, y: 200 },
  { x: 400, y: 0 },
];

/** P(u) of segment k. */
function pointOn(coeffs, k, u) {
  const c = coeffs.subarray(STRIDE * k, STRIDE * k + 8);
  return [((c[0] * u + c[1]) * u + c[2]) * u + c[3], ((c[4] * u + c[5]) * u + c[6]) * u + c[7]];
}

describe('insertedAt', () => {
  it('puts a point inserted on a B-spline where its new joint lands on the place clicked', () => {
    const [x, y] = pointOn(buildSpline(points, { curve: 'b-spline' }).coeffs, 1, 0.25);
    const q = insertedAt({ curve: 'b-spline', points }, { segment: 1, x, y });
    const after = [...points.slice(0, 2), q, ...points.slice(2)];
    const [jx, jy] = pointOn(buildSpline(after, { curve: 'b-spline' }).coeffs, 2, 0);
    expect(jx).toBeCloseTo(x, 9);
    expect(jy).toBeCloseTo(y, 9);
  });

  it('puts it on the place itself for a family through its points', () => {
    for (const curve of ['cardinal', 'natural']) {
      expect(insertedAt({ curve, points }, { segment: 1, x: 125, y: 122.9 })).toEqual({ x: 125, y: 122.9 });
    }
  });
});
