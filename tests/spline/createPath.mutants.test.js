// Tests added after mutation testing (npm run mutate): pointAt's argument check, distanceAt at
// and beyond the ends and on a path without segments, and where the length table refines.
import { describe, expect, it } from 'vitest';
import { createPath } from '../../src/spline/index.js';

const road = [
  { x: 0, y: 0 },
  { x: 100, y: 40 },
  { x: 220, y: -30 },
  { x: 300, y: 60 },
];

describe('pointAt', () => {
  it.each([['120'], [undefined], [null], [NaN]])('refuses %j as a distance', (d) => {
    const path = createPath(road);
    expect(() => path.pointAt(/** @type {any} */ (d))).toThrow(TypeError);
  });

  it('gives the only point of a one-point path, at distance 0 along nothing', () => {
    const path = createPath([{ x: 7, y: -3 }]);
    expect(path.length).toBe(0);
    expect(path.pointAt(10)).toEqual({ x: 7, y: -3, angle: 0, segment: 0, u: 0 });
    expect(path.distanceAt(0, 0.5)).toBe(0);
  });
});

describe('distanceAt', () => {
  it('is 0 at the start, the length at the end, and clamps a segment or u outside the curve', () => {
    const path = createPath(road);
    const last = path.spline.segments - 1;
    expect(path.distanceAt(0, 0)).toBe(0);
    expect(path.distanceAt(last, 1)).toBeCloseTo(path.length, 9);
    expect(path.distanceAt(last + 5, 1)).toBeCloseTo(path.length, 9);
    expect(path.distanceAt(-2, 0.5)).toBe(path.distanceAt(0, 0.5));
    expect(path.distanceAt(1, 7)).toBe(path.distanceAt(1, 1));
    expect(path.distanceAt(1, -1)).toBe(path.distanceAt(1, 0));
  });

  it('meets itself at every joint: the end of segment k is the start of k + 1', () => {
    const path = createPath(road, { closed: true });
    for (let k = 0; k + 1 < path.spline.segments; k++) {
      expect(path.distanceAt(k, 1)).toBeCloseTo(path.distanceAt(k + 1, 0), 9);
    }
  });
});

describe('the length table', () => {
  it('needs no refinement on a circle or a straight line, and refines near the cusps of a zig-zag', () => {
    // Gauss–Legendre on the halves and on their quarters agree to far better than CHECK_TOL
    // (3e-7 of the segment) where the speed is smooth; a cusp's kink is where they disagree.
    const circle = Array.from({ length: 8 }, (_, i) => ({
      x: 100 * Math.cos((i * Math.PI) / 4),
      y: 100 * Math.sin((i * Math.PI) / 4),
    }));
    expect([...createPath(circle, { tension: 0, closed: true }).refined].every((r) => r === 0)).toBe(true);
    const line = [
      { x: 0, y: 0 },
      { x: 50, y: 0 },
      { x: 100, y: 0 },
    ];
    expect([...createPath(line).refined].every((r) => r === 0)).toBe(true);
    const zigzag = [
      { x: 0, y: 0 },
      { x: 100, y: 100 },
      { x: 0, y: 100 },
      { x: 100, y: 0 },
    ];
    expect([...createPath(zigzag, { tension: -0.5 }).refined].some((r) => r === 1)).toBe(true);
  });
});
