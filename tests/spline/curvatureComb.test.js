import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildSpline, createPath, curvatureComb, jointBreaks, parametricSpeed, STRIDE } from '../../src/spline/index.js';

const POINTS = [
  { x: 40, y: 300 },
  { x: 160, y: 80 },
  { x: 300, y: 260 },
  { x: 420, y: 60 },
  { x: 560, y: 320 },
];

describe('curvatureComb', () => {
  it('samples κ against finite differences of the heading, with unit normals towards the centre of curvature', () => {
    const path = createPath(POINTS, { tension: 0.3 });
    const comb = curvatureComb(path, 8);
    expect(comb.kappa.length).toBe(4 * 9);
    for (const i of [3, 12, 22, 30]) {
      const k = Math.floor(i / 9);
      const u = (i % 9) / 8;
      const h = 1e-5;
      const a = path.spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8);
      const d1 = (uu) => [(3 * a[0] * uu + 2 * a[1]) * uu + a[2], (3 * a[4] * uu + 2 * a[5]) * uu + a[6]];
      const [p, q] = [d1(u - h), d1(u + h)];
      const turn = Math.atan2(q[1], q[0]) - Math.atan2(p[1], p[0]);
      const speed = Math.hypot(...d1(u));
      expect(comb.kappa[i]).toBeCloseTo(turn / (2 * h * speed), 6);
      expect(Math.hypot(comb.normal[2 * i], comb.normal[2 * i + 1])).toBeCloseTo(1, 12);
      // The normal is the tangent turned a quarter: perpendicular to it.
      const t = d1(u);
      expect(Math.abs(t[0] * comb.normal[2 * i] + t[1] * comb.normal[2 * i + 1])).toBeLessThan(1e-9 * speed);
      // …and sign(κ)·normal points where the curve bends, along P″'s part across the tangent.
      const d2 = [6 * a[0] * u + 2 * a[1], 6 * a[4] * u + 2 * a[5]];
      const bend = (d2[0] * comb.normal[2 * i] + d2[1] * comb.normal[2 * i + 1]) * Math.sign(comb.kappa[i]);
      expect(bend).toBeGreaterThan(0);
    }
    // Arc length grows along the samples, and the last is the path's length.
    for (let i = 1; i < comb.s.length; i++) expect(comb.s[i]).toBeGreaterThanOrEqual(comb.s[i - 1]);
    expect(comb.s.at(-1)).toBeCloseTo(path.length, 6);
  });

  it('shows κ jumping at a Cardinal joint and continuous at a B-spline or natural joint (C¹ against C²)', () => {
    const jump = (curve) => {
      const comb = curvatureComb(createPath(POINTS, { curve }), 4);
      // The end of segment 1 and the start of segment 2 are the same place, sampled twice.
      return Math.abs(comb.kappa[9] - comb.kappa[10]);
    };
    expect(jump('cardinal')).toBeGreaterThan(1e-3);
    expect(jump('b-spline')).toBeLessThan(1e-9);
    expect(jump('natural')).toBeLessThan(1e-9);
  });

  it('is finite everywhere, for every family, coincident points and corners included (property)', () => {
    const point = fc.record({ x: fc.integer({ min: -50, max: 50 }), y: fc.integer({ min: -50, max: 50 }) });
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 2, maxLength: 7 }).chain((pts) => fc.constant([pts[0], ...pts, pts.at(-1)])),
        fc.constantFrom('cardinal', 'kochanek-bartels', 'b-spline', 'natural'),
        fc.constantFrom(0, 0.5, 1),
        (points, curve, tension) => {
          const path = createPath(points, { curve, tension, continuity: -1 });
          const comb = curvatureComb(path, 4);
          for (const a of [comb.xy, comb.normal, comb.kappa, comb.s]) expect(a.every(Number.isFinite)).toBe(true);
          expect(parametricSpeed(path.spline, 4).every(Number.isFinite)).toBe(true);
          for (const j of jointBreaks(path.spline)) expect(Number.isFinite(j.angle)).toBe(true);
        },
      ),
      { numRuns: 150, seed: 7 },
    );
  });
});

describe('jointBreaks', () => {
  it('finds every joint at τ = 1, where the tangent vanishes, with the turn the chords make', () => {
    const spline = buildSpline(POINTS, { tension: 1 });
    const breaks = jointBreaks(spline);
    expect(breaks.map((b) => b.joint)).toEqual([1, 2, 3]);
    expect(breaks.every((b) => b.kind === 'vanishes')).toBe(true);
    const chord = (i) => Math.atan2(POINTS[i + 1].y - POINTS[i].y, POINTS[i + 1].x - POINTS[i].x);
    const turn = Math.abs(chord(1) - chord(0)) * (180 / Math.PI);
    expect(breaks[0].angle).toBeCloseTo(Math.min(turn, 360 - turn), 1);
    expect([breaks[0].x, breaks[0].y]).toEqual([POINTS[1].x, POINTS[1].y]);
  });

  it('finds a Kochanek–Bartels corner (c = −1: both tangents exist, pointing different ways) and none on a smooth curve', () => {
    const corner = POINTS.map((p, i) => (i === 2 ? { ...p, continuity: -1 } : p));
    const breaks = jointBreaks(buildSpline(corner, { curve: 'kochanek-bartels' }));
    expect(breaks.map((b) => [b.joint, b.kind])).toEqual([[2, 'corner']]);
    expect(breaks[0].angle).toBeGreaterThan(30);
    for (const curve of ['cardinal', 'b-spline', 'natural']) expect(jointBreaks(buildSpline(POINTS, { curve }))).toEqual([]);
    // b = 1, c = −1: the leaving tangent (1−t)(1−b)Δ₊ is zero, the arriving one 2(1−t)Δ₋ is not.
    const oneSided = POINTS.map((p, i) => (i === 2 ? { ...p, continuity: -1, bias: 1 } : p));
    expect(jointBreaks(buildSpline(oneSided, { curve: 'kochanek-bartels' })).map((b) => [b.joint, b.kind])).toEqual([
      [2, 'oneSided'],
    ]);
    // The threshold: a turn of 0.4° is rounding, one of 0.6° a corner.
    const bend = (deg) => {
      const a = (deg * Math.PI) / 180;
      const line = [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 100 + 100 * Math.cos(a), y: 100 * Math.sin(a) },
      ];
      return jointBreaks(buildSpline(line, { tension: 1 })).length;
    };
    expect([bend(0.4), bend(0.6)]).toEqual([0, 1]);
    // Closed: the joint at p₀ counts too.
    expect(jointBreaks(buildSpline(POINTS, { tension: 1, closed: true })).map((b) => b.joint)).toEqual([0, 1, 2, 3, 4]);
  });
});

describe('parametricSpeed', () => {
  it('is |P′(u)|: at τ = 1 zero at the joints and fastest mid-segment, though every segment is straight', () => {
    const spline = buildSpline(POINTS, { tension: 1 });
    const speed = parametricSpeed(spline, 4);
    const chord = Math.hypot(POINTS[1].x - POINTS[0].x, POINTS[1].y - POINTS[0].y);
    // A straight segment from P(0) to P(1) with zero end tangents: x = p + (q − p)(3u² − 2u³), speed 6u(1 − u)·|q − p|.
    expect(speed[0]).toBeCloseTo(0, 9);
    expect(speed[2]).toBeCloseTo(1.5 * chord, 9);
    expect(speed[4]).toBeCloseTo(0, 9);
  });
});
