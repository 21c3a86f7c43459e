import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { fitKnots } from '../../src/spline/fitKnots.js';
import { createPath } from '../../src/spline/index.js';

/** Points along a parametric curve, [x, y, …]. */
const along = (count, f) => Array.from({ length: count }, (_, i) => f(i / (count - 1))).flat();
const circle = (r, count) => along(count, (t) => [200 + r * Math.cos(2 * Math.PI * t), 200 + r * Math.sin(2 * Math.PI * t)]);

/** The two-way distance between the input polyline and the fitted curve, measured by brute force, globally. */
function hausdorff(xy, fit, options) {
  const path = createPath(fit.points, options);
  const curve = [];
  for (let i = 0; i <= 4000; i++) {
    const p = path.pointAt((path.length * i) / 4000);
    curve.push(p.x, p.y);
  }
  const toLine = (x, y, line, closedLine) => {
    let best = Infinity;
    const n = line.length / 2;
    for (let i = 0; i < (closedLine ? n : n - 1); i++) {
      const j = (i + 1) % n;
      const [ax, ay, bx, by] = [line[2 * i], line[2 * i + 1], line[2 * j], line[2 * j + 1]];
      const dx = bx - ax;
      const dy = by - ay;
      const l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
      best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
    }
    return best;
  };
  let worst = 0;
  for (let i = 0; i < xy.length; i += 2) worst = Math.max(worst, toLine(xy[i], xy[i + 1], curve, false));
  for (let i = 0; i < curve.length; i += 2) worst = Math.max(worst, toLine(curve[i], curve[i + 1], xy, options.closed));
  return worst;
}

describe('fitKnots', () => {
  it('makes a straight stroke two knots, exactly', () => {
    const fit = fitKnots(along(50, (t) => [10 + 300 * t, 20 + 100 * t]));
    expect(fit.points).toEqual([
      { x: 10, y: 20 },
      { x: 310, y: 120 },
    ]);
    expect(fit.maxDeviation).toBeLessThan(0.2);
  });

  it('makes a circle of radius 100 a closed curve of a few knots, within 1 px both ways', () => {
    const xy = circle(100, 721);
    const options = { closed: true, tension: 0 };
    const fit = fitKnots(xy, { ...options, tolerance: 1 });
    expect(fit.points.length).toBeLessThanOrEqual(10);
    expect(fit.points.length).toBeGreaterThanOrEqual(4);
    expect(fit.maxDeviation).toBeLessThanOrEqual(1);
    expect(hausdorff(xy, fit, options)).toBeLessThanOrEqual(fit.maxDeviation);
    // A looser tolerance takes fewer knots.
    expect(fitKnots(xy, { ...options, tolerance: 5 }).points.length).toBeLessThan(fit.points.length);
  });

  it('fits in the Kochanek–Bartels family with the curve’s c and b, measured on that curve', () => {
    const xy = circle(100, 721);
    const options = { closed: true, curve: 'kochanek-bartels', tension: 0, continuity: 0.4, bias: -0.3 };
    const fit = fitKnots(xy, { ...options, tolerance: 1 });
    expect(fit.maxDeviation).toBeLessThanOrEqual(1);
    expect(hausdorff(xy, fit, options)).toBeLessThanOrEqual(fit.maxDeviation);
    // c and b enter the fit: bending away from a circle, they need more knots than the Cardinal's 8.
    expect(fitKnots(xy, { closed: true, tension: 0, tolerance: 1 }).points.length).toBe(8);
    expect(fit.points.length).toBeGreaterThan(12);
  });

  it('follows a noisy freehand stroke within the tolerance with far fewer knots than samples', () => {
    let seed = 7;
    const noise = () => ((seed = (seed * 16807) % 2147483647) / 2147483647 - 0.5) * 0.8;
    const xy = along(400, (t) => [50 + 500 * t + noise(), 200 + 80 * Math.sin(6 * t) + noise()]);
    const fit = fitKnots(xy, { tolerance: 2 });
    expect(fit.points.length).toBeLessThan(20);
    expect(fit.maxDeviation).toBeLessThanOrEqual(2);
    expect(hausdorff(xy, fit, {})).toBeLessThanOrEqual(fit.maxDeviation);
  });

  it('reports an upper bound of the deviation it measures, and keeps within the tolerance (property)', () => {
    // Smooth inputs: a spline through random points no two closer than 60 px, sampled densely.
    const spaced = (pts) => pts.every((p, i) => i === 0 || Math.hypot(p[0] - pts[i - 1][0], p[1] - pts[i - 1][1]) >= 60);
    fc.assert(
      fc.property(
        fc
          .array(fc.tuple(fc.integer({ min: 0, max: 600 }), fc.integer({ min: 0, max: 400 })), { minLength: 3, maxLength: 5 })
          .filter(spaced),
        fc.constantFrom(0, 0.5),
        fc.constantFrom(1, 3),
        (knots, tension, tolerance) => {
          const source = createPath(
            knots.map(([x, y]) => ({ x, y })),
            { tension, ends: 'reflect' },
          );
          const xy = [];
          // Dense enough that the input's own chords are well within the tolerance of its curve.
          for (let i = 0; i <= 500; i++) {
            const p = source.pointAt((source.length * i) / 500);
            xy.push(p.x, p.y);
          }
          const fit = fitKnots(xy, { tension, tolerance });
          const measured = hausdorff(xy, fit, { tension });
          expect(measured).toBeLessThanOrEqual(fit.maxDeviation + 1e-6);
          expect(fit.maxDeviation).toBeLessThanOrEqual(tolerance);
          // Far fewer knots than the input has points.
          expect(fit.points.length).toBeLessThan(60);
        },
      ),
      { numRuns: 8, seed: 42, endOnFailure: true },
    );
  }, 120000);

  it('reports an upper bound on scribbles that cross and double back on themselves (property)', () => {
    // Where the input runs back over itself, the nearest piece is not where the search looked
    // last: the bound must hold there too.
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 0, max: 200 }), fc.integer({ min: 0, max: 200 })), { minLength: 4, maxLength: 12 }),
        fc.integer({ min: 1, max: 1000 }),
        fc.constantFrom(0, 0.5),
        fc.constantFrom(1, 3),
        (corners, seed, tension, tolerance) => {
          let s = seed;
          const noise = () => ((s = (s * 16807) % 2147483647) / 2147483647 - 0.5) * 1;
          const xy = [];
          for (let i = 1; i < corners.length; i++) {
            const [[x0, y0], [x1, y1]] = [corners[i - 1], corners[i]];
            const steps = Math.max(1, Math.ceil(Math.hypot(x1 - x0, y1 - y0) / 2));
            for (let j = i === 1 ? 0 : 1; j <= steps; j++)
              xy.push(x0 + ((x1 - x0) * j) / steps + noise(), y0 + ((y1 - y0) * j) / steps + noise());
          }
          const fit = fitKnots(xy, { tension, tolerance });
          expect(hausdorff(xy, fit, { tension })).toBeLessThanOrEqual(fit.maxDeviation + 1e-6);
        },
      ),
      { numRuns: 12, seed: 7, endOnFailure: true },
    );
  }, 120000);

  it('refuses a tolerance that is not a positive number and a point that is not finite', () => {
    expect(() => fitKnots([0, 0, 1, 1], { tolerance: 0 })).toThrow('tolerance must be a positive number of px, got 0');
    expect(() => fitKnots([0, 0, NaN, 1])).toThrow('point 1 is not finite');
    expect(fitKnots([5, 5]).points).toEqual([{ x: 5, y: 5 }]);
  });
});
