import { describe, expect, it } from 'vitest';
import { importPath } from '../../src/export/importPath.js';
import { pathPolyline } from '../../src/export/pathPolyline.js';
import { createPath, fitKnots, splineToSvgPath } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';

const work = makeDoc([
  { x: 0, y: 0 },
  { x: 1, y: 1 },
]);

/** The farthest any point of the fitted curve is from a reference polyline, brute force. */
function strayFrom(points, options, reference) {
  const path = createPath(points, options);
  let worst = 0;
  for (let i = 0; i <= 800; i++) {
    const p = path.pointAt((path.length * i) / 800);
    let best = Infinity;
    for (let j = 0; j + 3 < reference.length; j += 2) {
      const [ax, ay, bx, by] = [reference[j], reference[j + 1], reference[j + 2], reference[j + 3]];
      const dx = bx - ax;
      const dy = by - ay;
      const l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.min(1, Math.max(0, ((p.x - ax) * dx + (p.y - ay) * dy) / l2)) : 0;
      best = Math.min(best, Math.hypot(p.x - ax - t * dx, p.y - ay - t * dy));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

describe('importPath', { timeout: 30000 }, () => {
  it('makes a circle of two arcs a closed curve of few knots, within the tolerance of the true circle', () => {
    const fit = importPath(work, 'M 100 200 A 100 100 0 1 0 300 200 A 100 100 0 1 0 100 200 Z');
    expect(fit.closed).toBe(true);
    expect(fit.knots).toBeLessThanOrEqual(20);
    expect(fit.maxDeviation).toBeLessThanOrEqual(1);
    const path = createPath(fit.points, { tension: 0.5, closed: true });
    for (let i = 0; i < 1000; i++) {
      const p = path.pointAt((path.length * i) / 1000);
      expect(Math.abs(Math.hypot(p.x - 200, p.y - 200) - 100)).toBeLessThanOrEqual(1);
    }
  });

  it('reads quadratic, shorthand and relative commands, open', () => {
    const d = 'm 10 10 q 50 -40 100 0 t 100 0 h 50 v 40 l -30 30';
    const fit = importPath(work, d, { tolerance: 0.5 });
    expect(fit.closed).toBe(false);
    expect(fit.points[0]).toEqual({ x: 10, y: 10 });
    expect(fit.points.at(-1)).toEqual({ x: 230, y: 80 });
    // Against the path itself, finely: the fitted curve strays no further than it reports.
    const reference = pathPolyline(d, 0.1).xy;
    expect(strayFrom(fit.points, { tension: 0.5 }, reference)).toBeLessThanOrEqual(fit.maxDeviation + 0.01);
    expect(fit.maxDeviation).toBeLessThanOrEqual(0.5);
  });

  it('brings back a path the app exported as its own knots', () => {
    const points = [
      { x: 60, y: 300 },
      { x: 220, y: 110 },
      { x: 380, y: 320 },
      { x: 560, y: 120 },
      { x: 720, y: 300 },
    ];
    const d = splineToSvgPath(points, { tension: 0.5 });
    const fit = importPath(makeDoc(points), d);
    expect(fit.maxDeviation).toBeLessThanOrEqual(1);
    expect(fit.points).toEqual(points);
    expect(strayFrom(fit.points, { tension: 0.5 }, pathPolyline(d, 0.2).xy)).toBeLessThanOrEqual(1.01);
  });

  it('holds a closed polygon within the tolerance along its closing line too, wherever it starts', () => {
    for (const d of ['M 0 0 L 200 0 L 200 200 L 0 200 Z', 'M 100 0 L 200 0 L 200 200 L 0 200 L 0 0 Z']) {
      const fit = importPath(work, d);
      expect(fit.closed).toBe(true);
      expect(fit.maxDeviation).toBeLessThanOrEqual(1);
      // The left side (x = 0) is the closing line of the first: the curve keeps to it.
      const path = createPath(fit.points, { tension: 0.5, closed: true });
      for (let i = 0; i < 400; i++) {
        const p = path.pointAt((path.length * i) / 400);
        if (p.y > 20 && p.y < 180 && p.x < 100) expect(Math.abs(p.x)).toBeLessThanOrEqual(1);
      }
    }
  });

  it('fits in the work’s family when it is local, and as a Cardinal for the global natural spline', () => {
    const d = 'M 10 80 Q 52.5 10, 95 80 T 180 80 T 265 80';
    const reference = pathPolyline(d, 0.1).xy;
    const bSpline = importPath({ ...work, curve: 'b-spline' }, d);
    expect(bSpline.curve).toBe('b-spline');
    // Measured on the B-spline itself, which passes near its knots, not through them.
    expect(strayFrom(bSpline.points, { curve: 'b-spline', tension: 0.5 }, reference)).toBeLessThanOrEqual(
      bSpline.maxDeviation + 0.01,
    );
    expect(bSpline.maxDeviation).toBeLessThanOrEqual(1);
    expect(importPath({ ...work, curve: 'natural' }, d).curve).toBe('cardinal');
    expect(() => fitKnots([0, 0, 10, 10, 20, 0], { curve: 'natural' })).toThrow(RangeError);
  });

  it('counts what follows a Z as another subpath, and takes only the first', () => {
    const fit = importPath(work, 'M 0 0 L 100 0 L 100 100 Z L 300 300');
    expect(fit.subpaths).toBe(2);
    for (const p of fit.points) expect(p.x).toBeLessThanOrEqual(100);
  });

  it('refuses bad data, saying what and where, and a tolerance out of range', () => {
    const refused = (d, options) => {
      try {
        importPath(work, d, options);
      } catch (e) {
        return { code: e.code, vars: e.params, message: e.message };
      }
      return null;
    };
    expect(refused('M 10 10 L 20 X 30')).toMatchObject({ code: 'import.badNumber', vars: { at: 14 } });
    expect(refused('M 10 10 L 20 30 X 30')).toMatchObject({ code: 'import.badCommand', vars: { at: 17, command: 'X' } });
    expect(refused('M 10 10 L 20 30 X 30')?.message).toBe('the path cannot be read at character 17: bad command X');
    expect(refused('M 10 10 L')).toMatchObject({ code: 'import.missingNumber', vars: { at: 10 } });
    expect(refused('M 10 10 L 20 #')).toMatchObject({ code: 'import.badNumber', vars: { at: 14 } });
    // svgpath reads a lone '.' as NaN rather than refusing it.
    expect(refused('M 10 10 L 20 .')).toMatchObject({ code: 'import.unreadNumber' });
    expect(refused('M 10 10 A 5 5 0 2 0 20 20')).toMatchObject({ code: 'import.arcFlag', vars: { at: 17 } });
    expect(refused('L 10 10')).toMatchObject({ code: 'import.startM' });
    expect(refused('hello')).toMatchObject({ code: 'import.startM' });
    expect(refused('M 10 10 L 2e6 0')).toMatchObject({ code: 'import.farCoordinate', vars: { value: '2000000', limit: 1e6 } });
    expect(refused('M 10 10 L 1e400 0')).toMatchObject({ code: 'import.farCoordinate', vars: { value: 'Infinity' } });
    // A long path at a fine tolerance: refused before a point is made, and the fit's limit said.
    const long = `M 0 0 ${'H 900000 H 0 '.repeat(60)}`;
    expect(refused(long, { tolerance: 0.05 })).toMatchObject({
      code: 'import.tooLarge',
      vars: { limit: 1000000 },
    });
    expect(refused('')).toMatchObject({ code: 'import.notPath' });
    expect(refused(42)).toMatchObject({ code: 'import.notPath' });
    expect(refused('M0 0 L 10 10', { tolerance: 0 })).toMatchObject({ code: 'number.outOfRange', vars: { name: 'tolerance' } });
  });
});
