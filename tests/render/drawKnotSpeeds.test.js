import { describe, expect, it } from 'vitest';
import { knotPlaces } from '../../src/render/drawKnotSpeeds.js';
import { buildSpline } from '../../src/spline/index.js';

const points = [
  { x: 0, y: 0 },
  { x: 100, y: 200, speed: 300 },
  { x: 200, y: 0 },
  { x: 300, y: 200 },
];

describe('knotPlaces', () => {
  it('labels a B-spline’s knot speeds at its joints, where the timing gives them, and the last at the end', () => {
    const places = knotPlaces(points, buildSpline(points, { curve: 'b-spline' }));
    // Joint 1: (p₀ + 4p₁ + p₂)/6.
    expect(places[1].x).toBeCloseTo(100, 9);
    expect(places[1].y).toBeCloseTo(800 / 6, 9);
    expect(places[1].speed).toBe(300);
    // Duplicate ends: the curve ends at (p₂ + 5p₃)/6.
    expect(places[3].x).toBeCloseTo(1700 / 6, 9);
    expect(places[3].y).toBeCloseTo(1000 / 6, 9);
  });

  it('labels them at the points for a family through its points', () => {
    for (const curve of ['cardinal', 'natural']) expect(knotPlaces(points, buildSpline(points, { curve }))).toBe(points);
  });
});
