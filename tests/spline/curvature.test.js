import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createPath } from '../../src/spline/createPath.js';
import { curvatureOf } from '../../src/spline/curvature.js';
import { ROAD } from './helpers.js';

/** dθ/ds by central differences of the heading along the path. */
function finiteDifference(path, d, h = 1e-3) {
  let da = path.pointAt(d + h).angle - path.pointAt(d - h).angle;
  if (da > Math.PI) da -= 2 * Math.PI;
  if (da < -Math.PI) da += 2 * Math.PI;
  return da / (2 * h);
}

describe('curvatureAt', () => {
  it('is dθ/ds: agrees with finite differences of the heading along the road', () => {
    const path = createPath(ROAD);
    for (let i = 1; i < 50; i++) {
      const d = (path.length * i) / 50;
      const k = path.curvatureAt(d);
      expect(Math.abs(k - finiteDifference(path, d))).toBeLessThan(1e-4 * (1 + Math.abs(k)));
    }
  });

  it('agrees on random paths too, wherever the path is smooth', () => {
    const coord = fc.integer({ min: 0, max: 600 });
    fc.assert(
      fc.property(
        fc.array(fc.record({ x: coord, y: coord }), { minLength: 3, maxLength: 6 }),
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        (pts, f) => {
          const path = createPath(pts);
          if (!(path.length > 10)) return;
          const d = f * path.length;
          const k = path.curvatureAt(d);
          const fd = finiteDifference(path, d, 1e-4);
          // Near a knot the heading's second derivative jumps: compare only where the difference is smooth.
          if (Math.abs(finiteDifference(path, d, 2e-4) - fd) > 1e-3 * (1 + Math.abs(fd))) return;
          expect(Math.abs(k - fd)).toBeLessThan(1e-3 * (1 + Math.abs(k)));
        },
      ),
      { numRuns: 60 },
    );
  });

  it('is signed: positive where the curve turns clockwise on screen (y down)', () => {
    // Right, then down: a clockwise turn on screen.
    const cw = createPath([
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 100 },
    ]);
    expect(cw.curvatureAt(cw.length / 2)).toBeGreaterThan(0);
    const ccw = createPath([
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: -100 },
    ]);
    expect(ccw.curvatureAt(ccw.length / 2)).toBeLessThan(0);
    // A straight line does not bend.
    expect(
      createPath([
        { x: 0, y: 0 },
        { x: 50, y: 50 },
        { x: 100, y: 100 },
      ]).curvatureAt(40),
    ).toBeCloseTo(0, 12);
  });

  it('is finite everywhere, also where |P′| vanishes, and 0 without a segment', () => {
    const cusp = createPath([
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 0 },
      { x: 200, y: 80 },
    ]);
    const at = cusp.distanceAt(1, 0);
    for (const d of [0, at - 1e-9, at, at + 1e-9, cusp.length]) expect(Number.isFinite(cusp.curvatureAt(d))).toBe(true);
    // A segment squeezed to a point has no direction at all: no curvature, and the path says 0.
    const spot = createPath([
      { x: 5, y: 5 },
      { x: 5, y: 5 },
    ]);
    expect(curvatureOf(spot.spline.coeffs, 0, 0.5, 0)).toBeNull();
    expect(spot.curvatureAt(0)).toBe(0);
    expect(createPath([{ x: 3, y: 4 }]).curvatureAt(0)).toBe(0);
  });
});
