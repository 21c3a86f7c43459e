import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildSpline, createPath, pointOnSegment, tangentOnSegment } from '../../src/spline/index.js';
import { optionsArb, pointsArb, scaleOf, spreadPointsArb } from './helpers.js';

/** Length of a dense polyline on the exact curve: a reference independent of the quadrature. */
function denseLength(pts, opts, steps = 100000) {
  const { coeffs, segments } = buildSpline(pts, opts);
  let total = 0;
  for (let k = 0; k < segments; k++) {
    let prev = pointOnSegment(coeffs, k, 0);
    for (let i = 1; i <= steps; i++) {
      const p = pointOnSegment(coeffs, k, i / steps);
      total += Math.hypot(p.x - prev.x, p.y - prev.y);
      prev = p;
    }
  }
  return total;
}

const road = [
  { x: 60, y: 300 },
  { x: 200, y: 120 },
  { x: 360, y: 320 },
  { x: 520, y: 110 },
  { x: 700, y: 280 },
  { x: 760, y: 120 },
];
const zigzag = [
  { x: 0, y: 0 },
  { x: 100, y: 200 },
  { x: 120, y: 0 },
  { x: 220, y: 200 },
  { x: 240, y: 0 },
];

describe('createPath', () => {
  it.each([
    ['road', road, {}],
    ['road at τ = 0 closed', road, { tension: 0, closed: true }],
    ['road at τ = 1 (zero tangents at every joint)', road, { tension: 1 }],
    ['zig-zag with cusps at τ = −0.5', zigzag, { tension: -0.5 }],
    ['zig-zag centripetal reflect', zigzag, { tension: 0, alpha: 0.5, ends: 'reflect' }],
  ])('measures the %s within 1e-6 of a dense reference, whatever the grain', (_, pts, opts) => {
    const reference = denseLength(pts, opts);
    for (const grain of [1, 20, 100]) {
      const { length } = createPath(pts, { ...opts, grain });
      expect(Math.abs(length - reference) / reference).toBeLessThanOrEqual(1e-6);
    }
  });

  it('starts and ends on the end points, and clamps outside [0, length]', () => {
    const path = createPath(road);
    expect(path.pointAt(0)).toMatchObject({ x: 60, y: 300, segment: 0, u: 0 });
    const end = path.pointAt(path.length);
    expect(end.x).toBeCloseTo(760, 9);
    expect(end.y).toBeCloseTo(120, 9);
    expect(end).toMatchObject({ segment: 4, u: 1 });
    expect(path.pointAt(-5)).toEqual(path.pointAt(0));
    expect(path.pointAt(path.length + 5)).toEqual(end);
  });

  it('returns the point at the asked distance: distanceAt inverts pointAt', () => {
    const path = createPath(road, { tension: 0.2 });
    for (let i = 0; i <= 50; i++) {
      const d = (path.length * i) / 50;
      const p = path.pointAt(d);
      expect(path.distanceAt(p.segment, p.u)).toBeCloseTo(d, 6);
      const q = pointOnSegment(path.spline.coeffs, p.segment, p.u);
      expect(p.x).toBeCloseTo(q.x, 9);
      expect(p.y).toBeCloseTo(q.y, 9);
    }
  });

  it('reports the heading as atan2 of the analytic tangent', () => {
    const path = createPath(road);
    for (const d of [10, 100, 333, 700]) {
      const p = path.pointAt(d);
      const t = tangentOnSegment(path.spline.coeffs, p.segment, p.u);
      expect(p.angle).toBeCloseTo(Math.atan2(t.y, t.x), 12);
    }
  });

  it('reuses an `out` object', () => {
    const path = createPath(road);
    const out = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
    expect(path.pointAt(50, out)).toBe(out);
  });

  it('handles 0, 1 and 2 points without NaN', () => {
    expect(createPath([]).length).toBe(0);
    expect(createPath([]).pointAt(3)).toEqual({ x: 0, y: 0, angle: 0, segment: 0, u: 0 });
    expect(createPath([[4, 5]]).pointAt(0)).toMatchObject({ x: 4, y: 5, angle: 0 });
    const two = createPath([
      [0, 0],
      [30, 40],
    ]);
    expect(two.length).toBeCloseTo(50, 9);
    expect(two.pointAt(25).x).toBeCloseTo(15, 6);
    expect(two.pointAt(25).angle).toBeCloseTo(Math.atan2(40, 30), 12);
  });

  it('falls back to the nearest real direction where the tangent vanishes', () => {
    // τ = 1 with duplicated ends: zero tangent at every control point.
    const path = createPath(
      [
        [0, 0],
        [100, 0],
        [100, 100],
      ],
      { tension: 1 },
    );
    expect(path.pointAt(0).angle).toBeCloseTo(0, 12);
    expect(path.pointAt(99.999).angle).toBeCloseTo(0, 9); // arriving at the corner (100, 0) heading +x
    expect(path.pointAt(100.001).angle).toBeCloseTo(Math.PI / 2, 9); // leaving it heading +y
    expect(path.pointAt(path.length).angle).toBeCloseTo(Math.PI / 2, 12);
    // coincident points: a zero-length segment in the middle
    const dup = createPath([
      [0, 0],
      [50, 0],
      [50, 0],
      [50, 80],
    ]);
    const mid = dup.pointAt(dup.distanceAt(1, 0.5));
    expect(Number.isFinite(mid.angle)).toBe(true);
    // everything on one spot
    expect(
      createPath(
        [
          [3, 3],
          [3, 3],
          [3, 3],
        ],
        { closed: true },
      ).pointAt(0).angle,
    ).toBe(0);
  });

  it('is at least the sum of the chords between control points (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 8), optionsArb, (pts, opts) => {
        const path = createPath(pts, opts);
        const n = pts.length;
        const closed = opts.closed && n >= 3;
        let chords = 0;
        for (let i = 0; i < (closed ? n : n - 1); i++) {
          const a = pts[i];
          const b = pts[(i + 1) % n];
          chords += Math.hypot(b.x - a.x, b.y - a.y);
        }
        expect(path.length).toBeGreaterThanOrEqual(chords * (1 - 1e-9) - 1e-9);
      }),
    );
  });

  it('moves forward monotonically with distance and never gives NaN (property)', () => {
    fc.assert(
      fc.property(spreadPointsArb(2, 7, 1), optionsArb, (pts, opts) => {
        const path = createPath(pts, opts);
        let prev = -1;
        for (let i = 0; i <= 40; i++) {
          const p = path.pointAt((path.length * i) / 40);
          expect([p.x, p.y, p.angle, p.u].every(Number.isFinite)).toBe(true);
          const position = p.segment + p.u;
          expect(position).toBeGreaterThanOrEqual(prev - 1e-12);
          prev = position;
        }
      }),
    );
  });

  it('is finite for any finite input, coincident points included (property)', () => {
    fc.assert(
      fc.property(pointsArb(0, 8), optionsArb, fc.double({ min: -10, max: 1e4, noNaN: true }), (pts, opts, d) => {
        const path = createPath(pts, opts);
        expect(Number.isFinite(path.length)).toBe(true);
        const p = path.pointAt(d);
        expect([p.x, p.y, p.angle, p.u, p.segment].every(Number.isFinite)).toBe(true);
        expect(p.u).toBeGreaterThanOrEqual(0);
        expect(p.u).toBeLessThanOrEqual(1);
        expect(Number.isInteger(p.segment)).toBe(true);
        // The point found for distance d is where the curve is d along (clamped to the path).
        if (path.length > 0) {
          const target = Math.min(Math.max(d, 0), path.length);
          expect(Math.abs(path.distanceAt(p.segment, p.u) - target)).toBeLessThanOrEqual(1e-6 * Math.max(1, scaleOf(pts)));
        }
      }),
    );
  });

  it('rejects a NaN distance', () => {
    expect(() => createPath(road).pointAt(NaN)).toThrow('distance must be a number, got NaN');
  });
});

describe('refined quarters end where the table says', () => {
  it('distanceAt at a refined quarter’s end equals the table, and pointAt never stalls there', () => {
    // A closed path whose tight turns make createPath refine quarters; before lengths within a
    // quarter were scaled to its table length, segment 0 ended 0.007 px short of it.
    const path = createPath(
      [
        { x: 606, y: 501 },
        { x: 19, y: 580 },
        { x: 771, y: 706 },
      ],
      { closed: true },
    );
    let checked = 0;
    for (let i = 0; i < path.refined.length; i++) {
      if (!path.refined[i]) continue;
      checked++;
      const k = Math.floor(i / 4);
      const ub = ((i % 4) + 1) / 4;
      expect(Math.abs(path.distanceAt(k, ub) - path.table[i + 1])).toBeLessThan(1e-9 * path.length);
      // Just before the quarter's end the point still moves: no stretch where the car stands still.
      const end = path.table[i + 1];
      const a = path.pointAt(end - 1e-3);
      const b = path.pointAt(end - 1e-6);
      expect(Math.hypot(b.x - a.x, b.y - a.y)).toBeGreaterThan(0.5e-3);
    }
    expect(checked).toBeGreaterThan(0);
  });
});

describe('a cursor', () => {
  /** Uniform random points (cusps and loops) and a smooth walk. */
  const paths = () => {
    let seed = 4242;
    const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
    const random = Array.from({ length: 60 }, () => ({ x: rnd() * 800, y: rnd() * 600 }));
    let a = 0;
    let x = 0;
    let y = 0;
    const walk = Array.from({ length: 60 }, () => {
      a += (rnd() - 0.5) * 0.8;
      x += 30 * Math.cos(a);
      y += 30 * Math.sin(a);
      return { x, y };
    });
    return [createPath(random), createPath(walk), createPath(walk, { closed: true, tension: 1 })];
  };

  it('gives pointAt’s points for a car’s queries, forwards, backwards and jumping', () => {
    for (const path of paths()) {
      const cursor = path.cursor();
      const steps = [];
      for (let i = 0; i <= 3000; i++) steps.push((i / 3000) * path.length);
      for (let i = 3000; i >= 0; i -= 7) steps.push((i / 3000) * path.length);
      steps.push(path.length * 0.9, 0, path.length, path.length * 0.31, -5, path.length + 5);
      let worst = 0;
      for (const d of steps) {
        const a = cursor(d);
        const b = path.pointAt(d);
        worst = Math.max(worst, Math.hypot(a.x - b.x, a.y - b.y));
        expect(a.segment).toBe(b.segment);
      }
      // both solve to 1e-12 of a piece: they agree far below a pixel's billionth
      expect(worst).toBeLessThan(1e-8);
    }
  });

  it('and pointAt put a point at its distance: distanceAt of the answer is the question', () => {
    for (const path of paths()) {
      const cursor = path.cursor();
      let worst = 0;
      for (let i = 0; i <= 2000; i++) {
        const d = (i / 2000) * path.length;
        for (const p of [cursor(d), path.pointAt(d)]) worst = Math.max(worst, Math.abs(path.distanceAt(p.segment, p.u) - d));
      }
      expect(worst / path.length).toBeLessThan(1e-11);
    }
  });
});

describe('a piece far shorter than a pixel beside a cusp', () => {
  it('measures to a finite length, not NaN (the product rule’s 1/h⁵ would overflow)', () => {
    const path = createPath(
      [
        { x: 0, y: 0 },
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 100, y: 30 },
        { x: 200, y: 50 },
      ],
      { tension: 0 },
    );
    for (const u of [1e-100, 1e-60, 1e-20]) {
      const d = path.distanceAt(0, u);
      expect(Number.isFinite(d)).toBe(true);
      expect(d).toBeGreaterThanOrEqual(0);
      expect(d).toBeLessThan(1e-6);
    }
  });
});
