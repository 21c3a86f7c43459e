import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  buildSpline,
  cardinalMatrix,
  createPath,
  curvatureOnSegment,
  kochanekBartelsMatrix,
  moveSplinePoint,
  sampleSpline,
  secondDerivatives,
  splineToBezier,
  splineToSvgPath,
  setKnotValue,
  STRIDE,
  tangentVanishes,
} from '../../src/spline/index.js';

const POINTS = [
  { x: 40, y: 300 },
  { x: 160, y: 80 },
  { x: 300, y: 260 },
  { x: 420, y: 60 },
  { x: 560, y: 320 },
  { x: 700, y: 140 },
];

/** P, P′ and P″ of segment k at u, from its coefficients. */
function at(coeffs, k, u) {
  const c = coeffs.subarray(STRIDE * k, STRIDE * k + 8);
  const p = (o) => ((c[o] * u + c[o + 1]) * u + c[o + 2]) * u + c[o + 3];
  const d1 = (o) => (3 * c[o] * u + 2 * c[o + 1]) * u + c[o + 2];
  const d2 = (o) => 6 * c[o] * u + 2 * c[o + 1];
  return { p: [p(0), p(4)], d1: [d1(0), d1(4)], d2: [d2(0), d2(4)] };
}

/** The largest gap between the values f gives at the end of each segment and the start of the next. */
function jointGap(spline, f) {
  let worst = 0;
  const joints = spline.closed ? spline.segments : spline.segments - 1;
  for (let k = 0; k < joints; k++) {
    const a = f(at(spline.coeffs, k, 1));
    const b = f(at(spline.coeffs, (k + 1) % spline.segments, 0));
    worst = Math.max(worst, Math.hypot(a[0] - b[0], a[1] - b[1]));
  }
  return worst;
}

describe('the Kochanek–Bartels spline', () => {
  /**
   * P(u) on segment k, straight from the stated tangents and the Hermite basis, with the points'
   * own t, c, b or the given globals (an independent evaluation: no code of the core).
   */
  function kbPoint(points, k, u, { tension = 0.5, continuity = 0, bias = 0, closed = false, ends = 'duplicate' }) {
    const n = points.length;
    // The phantoms: p₋₁ = p₀ (duplicate) or 2p₀ − p₁ (reflect), and so at the other end.
    const mirror = (a, b) => ({ x: 2 * a.x - b.x, y: 2 * a.y - b.y });
    const p = (i) => {
      if (closed) return points[(i + n) % n];
      if (i < 0) return ends === 'reflect' ? mirror(points[0], points[1]) : points[0];
      if (i >= n) return ends === 'reflect' ? mirror(points[n - 1], points[n - 2]) : points[n - 1];
      return points[i];
    };
    const knot = (i) => {
      const q = p(i);
      return { t: q.tension ?? tension, c: q.continuity ?? continuity, b: q.bias ?? bias };
    };
    const d = (a, b) => ({ x: b.x - a.x, y: b.y - a.y });
    const combine = (w1, v1, w2, v2) => ({ x: w1 * v1.x + w2 * v2.x, y: w1 * v1.y + w2 * v2.y });
    const [p0, p1, p2, p3] = [p(k - 1), p(k), p(k + 1), p(k + 2)];
    const s = knot(k);
    const e = knot(closed ? (k + 1) % n : k + 1);
    const m1 = combine(((1 - s.t) * (1 + s.b) * (1 + s.c)) / 2, d(p0, p1), ((1 - s.t) * (1 - s.b) * (1 - s.c)) / 2, d(p1, p2));
    const m2 = combine(((1 - e.t) * (1 + e.b) * (1 - e.c)) / 2, d(p1, p2), ((1 - e.t) * (1 - e.b) * (1 + e.c)) / 2, d(p2, p3));
    const h = [2 * u ** 3 - 3 * u ** 2 + 1, u ** 3 - 2 * u ** 2 + u, -2 * u ** 3 + 3 * u ** 2, u ** 3 - u ** 2];
    return ['x', 'y'].map((axis) => h[0] * p1[axis] + h[1] * m1[axis] + h[2] * p2[axis] + h[3] * m2[axis]);
  }

  it('follows the stated tangents for random points and random t, c, b per knot, open (both ends) and closed (property)', () => {
    const unit = fc.double({ min: -1, max: 1, noNaN: true });
    const knot = fc.record(
      {
        x: fc.integer({ min: -400, max: 400 }),
        y: fc.integer({ min: -400, max: 400 }),
        tension: fc.double({ min: 0, max: 1, noNaN: true }),
        continuity: unit,
        bias: unit,
      },
      { requiredKeys: ['x', 'y'] },
    );
    fc.assert(
      fc.property(
        fc.array(knot, { minLength: 3, maxLength: 8 }),
        unit,
        unit,
        fc.boolean(),
        fc.constantFrom('duplicate', 'reflect'),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, continuity, bias, closed, ends, u) => {
          const options = { curve: 'kochanek-bartels', tension: 0.3, continuity, bias, closed, ends };
          const spline = buildSpline(points, options);
          for (let k = 0; k < spline.segments; k++) {
            const [x, y] = at(spline.coeffs, k, u).p;
            const [ex, ey] = kbPoint(points, k, u, options);
            expect(Math.abs(x - ex) + Math.abs(y - ey)).toBeLessThan(1e-9);
          }
        },
      ),
      { numRuns: 200, seed: 84 },
    );
  });

  it('is the Cardinal spline, sample for sample, with c = b = 0 and t = τ (its own τ and ends included; α does not enter it)', () => {
    const own = POINTS.map((p, i) => (i === 2 ? { ...p, tension: 0.8 } : p));
    for (const [points, options] of [
      [POINTS, { tension: 0.3 }],
      [own, { tension: 0.6, ends: 'reflect' }],
      [own, { tension: 0, closed: true }],
    ]) {
      expect(sampleSpline(points, { ...options, curve: 'kochanek-bartels' })).toEqual(sampleSpline(points, options));
    }
    expect(sampleSpline(POINTS, { curve: 'kochanek-bartels', alpha: 0.5 })).toEqual(sampleSpline(POINTS, {}));
    // The general code too, not only its Cardinal shortcut: a continuity of 1e-12 is the Cardinal within rounding.
    const near = buildSpline(POINTS, { curve: 'kochanek-bartels', continuity: 1e-12 }).coeffs;
    const cardinal = buildSpline(POINTS, {}).coeffs;
    for (let i = 0; i < near.length; i++) expect(near[i]).toBeCloseTo(cardinal[i], 6);
  });

  it('turns a corner at a knot with c = −1: the tangents jump by (1 − t)((1 + b)Δ₋ − (1 − b)Δ₊)', () => {
    const [t, b] = [0.2, 0.4];
    const points = POINTS.map((p, i) => (i === 3 ? { ...p, continuity: -1, bias: b, tension: t } : p));
    const spline = buildSpline(points, { curve: 'kochanek-bartels' });
    const arriving = at(spline.coeffs, 2, 1).d1;
    const leaving = at(spline.coeffs, 3, 0).d1;
    const before = [POINTS[3].x - POINTS[2].x, POINTS[3].y - POINTS[2].y];
    const after = [POINTS[4].x - POINTS[3].x, POINTS[4].y - POINTS[3].y];
    for (const axis of [0, 1]) {
      expect(arriving[axis]).toBeCloseTo((1 - t) * (1 + b) * before[axis], 9);
      expect(leaving[axis]).toBeCloseTo((1 - t) * (1 - b) * after[axis], 9);
      expect(arriving[axis] - leaving[axis]).toBeCloseTo((1 - t) * ((1 + b) * before[axis] - (1 - b) * after[axis]), 9);
    }
    // Everywhere else the curve stays C¹.
    const smooth = buildSpline(POINTS, { curve: 'kochanek-bartels', continuity: 0, bias: b });
    expect(jointGap(smooth, (v) => v.d1)).toBeLessThan(1e-9);
  });

  it('has a matrix per segment, M_KB = M_H · T: its product with G is the coefficients, and with c = b = 0 it is M_C', () => {
    const points = POINTS.map((p, i) => (i === 2 ? { ...p, continuity: -0.7, bias: 0.3, tension: 0.1 } : p));
    const options = { curve: 'kochanek-bartels', tension: 0.4, continuity: 0.2, bias: -0.1 };
    const spline = buildSpline(points, options);
    const tcb = (p) => ({ t: p.tension ?? 0.4, c: p.continuity ?? 0.2, b: p.bias ?? -0.1 });
    for (const k of [1, 2]) {
      const m = kochanekBartelsMatrix(tcb(points[k]), tcb(points[k + 1]));
      const g = points.slice(k - 1, k + 3);
      for (let r = 0; r < 4; r++) {
        for (const [axis, o] of [
          ['x', 0],
          ['y', 4],
        ]) {
          const v = g.reduce((sum, p, j) => sum + m[4 * r + j] * p[axis], 0);
          expect(v).toBeCloseTo(spline.coeffs[STRIDE * k + o + r], 9);
        }
      }
    }
    const mc = cardinalMatrix(0.3, 0.8);
    kochanekBartelsMatrix({ t: 0.3, c: 0, b: 0 }, { t: 0.8, c: 0, b: 0 }).forEach((v, i) => expect(v).toBeCloseTo(mc[i], 12));
  });

  it('updates locally: a move reaches four segments, a knot’s own c the two that meet there, equal to a rebuild', () => {
    const options = { curve: 'kochanek-bartels', continuity: 0.3, bias: -0.2 };
    const spline = buildSpline(POINTS, options);
    expect(moveSplinePoint(spline, 2, 330, 200)).toEqual([0, 1, 2, 3]);
    const moved = POINTS.map((p, i) => (i === 2 ? { x: 330, y: 200 } : p));
    expect(Array.from(spline.coeffs)).toEqual(Array.from(buildSpline(moved, options).coeffs));
    expect(setKnotValue(spline, 3, 'continuity', -1)).toEqual([2, 3]);
    expect(setKnotValue(spline, 1, 'bias', 0.5)).toEqual([0, 1]);
    const own = moved.map((p, i) => (i === 3 ? { ...p, continuity: -1 } : i === 1 ? { ...p, bias: 0.5 } : p));
    expect(Array.from(spline.coeffs)).toEqual(Array.from(buildSpline(own, options).coeffs));
  });
});

describe('the uniform B-spline', () => {
  it('puts each joint at (p_{k−1} + 4p_k + p_{k+1})/6: the 1/6, 4/6, 1/6 weights', () => {
    const spline = buildSpline(POINTS, { curve: 'b-spline' });
    for (let k = 1; k < POINTS.length - 1; k++) {
      const [x, y] = at(spline.coeffs, k, 0).p;
      expect(x).toBeCloseTo((POINTS[k - 1].x + 4 * POINTS[k].x + POINTS[k + 1].x) / 6, 10);
      expect(y).toBeCloseTo((POINTS[k - 1].y + 4 * POINTS[k].y + POINTS[k + 1].y) / 6, 10);
    }
  });

  it('is C² at every joint, open and closed, and does not pass through its interior points', () => {
    for (const closed of [false, true]) {
      const spline = buildSpline(POINTS, { curve: 'b-spline', closed });
      expect(jointGap(spline, (v) => v.p)).toBeLessThan(1e-9);
      expect(jointGap(spline, (v) => v.d1)).toBeLessThan(1e-9);
      expect(jointGap(spline, (v) => v.d2)).toBeLessThan(1e-9);
    }
    const [x, y] = at(buildSpline(POINTS, { curve: 'b-spline' }).coeffs, 1, 0).p;
    expect(Math.hypot(x - POINTS[1].x, y - POINTS[1].y)).toBeGreaterThan(10);
  });

  it('stays in the convex hull of each segment’s four points (its weights are ≥ 0 and sum to 1)', () => {
    const spline = buildSpline(POINTS, { curve: 'b-spline' });
    for (let k = 1; k < POINTS.length - 2; k++) {
      const g = POINTS.slice(k - 1, k + 3);
      const [minX, maxX] = [Math.min(...g.map((p) => p.x)), Math.max(...g.map((p) => p.x))];
      const [minY, maxY] = [Math.min(...g.map((p) => p.y)), Math.max(...g.map((p) => p.y))];
      for (let i = 0; i <= 20; i++) {
        const [x, y] = at(spline.coeffs, k, i / 20).p;
        expect(x).toBeGreaterThanOrEqual(minX - 1e-9);
        expect(x).toBeLessThanOrEqual(maxX + 1e-9);
        expect(y).toBeGreaterThanOrEqual(minY - 1e-9);
        expect(y).toBeLessThanOrEqual(maxY + 1e-9);
      }
    }
  });

  it('ignores τ, and its samples, SVG path and arc length start and end where the curve does', () => {
    const a = sampleSpline(POINTS, { curve: 'b-spline', tension: 0 });
    expect(sampleSpline(POINTS, { curve: 'b-spline', tension: 0.9 })).toEqual(a);
    const spline = buildSpline(POINTS, { curve: 'b-spline' });
    const end = at(spline.coeffs, spline.segments - 1, 1).p;
    expect(a[a.length - 2]).toBeCloseTo(end[0], 9);
    expect(a[a.length - 1]).toBeCloseTo(end[1], 9);
    const b = splineToBezier(POINTS, { curve: 'b-spline' });
    expect(splineToSvgPath(POINTS, { curve: 'b-spline' }).startsWith(`M${b[0]},${b[1]}C`)).toBe(true);
    expect(b[0]).not.toBe(POINTS[0].x);
    const path = createPath(POINTS, { curve: 'b-spline' });
    const first = path.pointAt(0);
    expect(first.x).toBeCloseTo(a[0], 9);
    expect(path.pointAt(path.length).x).toBeCloseTo(end[0], 6);
  });
});

describe('the natural spline', () => {
  /** The second derivatives by a dense Gaussian elimination, as a check on the tridiagonal solves. */
  function denseSecond(points, closed) {
    const n = points.length;
    const out = [];
    for (const axis of ['x', 'y']) {
      const size = closed ? n : n - 2;
      const rows = Array.from({ length: size }, () => new Array(size + 1).fill(0));
      for (let r = 0; r < size; r++) {
        const i = closed ? r : r + 1;
        const p = (j) => points[(j + n) % n][axis];
        rows[r][size] = 6 * (p(i - 1) - 2 * p(i) + p(i + 1));
        rows[r][r] = 4;
        if (closed) {
          rows[r][(r + size - 1) % size] += 1;
          rows[r][(r + 1) % size] += 1;
        } else {
          if (r > 0) rows[r][r - 1] = 1;
          if (r < size - 1) rows[r][r + 1] = 1;
        }
      }
      for (let c = 0; c < size; c++) {
        for (let r = c + 1; r < size; r++) {
          const f = rows[r][c] / rows[c][c];
          for (let j = c; j <= size; j++) rows[r][j] -= f * rows[c][j];
        }
      }
      const x = new Array(size).fill(0);
      for (let r = size - 1; r >= 0; r--) {
        let v = rows[r][size];
        for (let j = r + 1; j < size; j++) v -= rows[r][j] * x[j];
        x[r] = v / rows[r][r];
      }
      out.push(closed ? x : [0, ...x, 0]);
    }
    return out;
  }

  it('solves for the second derivatives as a dense solve does, open (zero at the ends) and closed (round the loop)', () => {
    for (const closed of [false, true]) {
      const xy = Float64Array.from(POINTS.flatMap((p) => [p.x, p.y]));
      const fast = secondDerivatives(xy, POINTS.length, closed);
      const [mx, my] = denseSecond(POINTS, closed);
      for (let i = 0; i < POINTS.length; i++) {
        expect(fast[2 * i]).toBeCloseTo(mx[i], 9);
        expect(fast[2 * i + 1]).toBeCloseTo(my[i], 9);
      }
      if (!closed) expect([fast[0], fast[1], fast.at(-2), fast.at(-1)]).toEqual([0, 0, 0, 0]);
    }
  });

  it('passes through every point, is C² at every joint, and has P″ = 0 at the ends of an open curve', () => {
    for (const closed of [false, true]) {
      const spline = buildSpline(POINTS, { curve: 'natural', closed });
      for (let k = 0; k < spline.segments; k++) {
        const [x, y] = at(spline.coeffs, k, 0).p;
        expect([x, y]).toEqual([POINTS[k].x, POINTS[k].y]);
      }
      expect(jointGap(spline, (v) => v.p)).toBeLessThan(1e-9);
      expect(jointGap(spline, (v) => v.d1)).toBeLessThan(1e-9);
      expect(jointGap(spline, (v) => v.d2)).toBeLessThan(1e-9);
      if (!closed) {
        expect(at(spline.coeffs, 0, 0).d2.map(Math.abs)).toEqual([0, 0]);
        for (const v of at(spline.coeffs, spline.segments - 1, 1).d2) expect(Math.abs(v)).toBeLessThan(1e-9);
      }
    }
  });

  it('is global: moving one point changes every segment, and the local update equals a full rebuild', () => {
    const spline = buildSpline(POINTS, { curve: 'natural' });
    const before = Float64Array.from(spline.coeffs);
    const changed = moveSplinePoint(spline, 2, 330, 200);
    expect(changed).toEqual([0, 1, 2, 3, 4]);
    for (let k = 0; k < spline.segments; k++) {
      const moved = spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8).some((v, i) => v !== before[STRIDE * k + i]);
      expect(moved, `segment ${k}`).toBe(true);
    }
    const moved = POINTS.map((p, i) => (i === 2 ? { x: 330, y: 200 } : p));
    expect(Array.from(spline.coeffs)).toEqual(Array.from(buildSpline(moved, { curve: 'natural' }).coeffs));
    // The Cardinal is local: the same move reaches four segments.
    expect(moveSplinePoint(buildSpline(POINTS, {}), 2, 330, 200)).toEqual([0, 1, 2, 3]);
  });

  it('is a straight line through two points', () => {
    const spline = buildSpline(POINTS.slice(0, 2), { curve: 'natural' });
    const mid = at(spline.coeffs, 0, 0.5).p;
    expect(mid[0]).toBeCloseTo(100, 12);
    expect(mid[1]).toBeCloseTo(190, 12);
  });
});

describe('every family', () => {
  it('gives finite samples, Bézier form and length for any points, coincident ones included (property)', () => {
    const point = fc.record({ x: fc.integer({ min: -500, max: 500 }), y: fc.integer({ min: -500, max: 500 }) });
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 1, maxLength: 9 }).chain((pts) => fc.constant([...pts, ...pts.slice(0, 2)])),
        fc.constantFrom('cardinal', 'kochanek-bartels', 'b-spline', 'natural'),
        fc.boolean(),
        fc.constantFrom('duplicate', 'reflect'),
        (points, curve, closed, ends) => {
          const options = { curve, closed, ends, grain: 5, continuity: -1, bias: 0.5 };
          expect(sampleSpline(points, options).every(Number.isFinite)).toBe(true);
          expect(splineToBezier(points, options).every(Number.isFinite)).toBe(true);
          expect(Number.isFinite(createPath(points, options).length)).toBe(true);
        },
      ),
      { numRuns: 150, seed: 15 },
    );
  });
});

describe('curvature where the tangent vanishes', () => {
  it('is finite at τ = 1 joints, where the tangent vanishes and the curve turns a corner', () => {
    const spline = buildSpline(POINTS, { tension: 1 });
    for (let k = 1; k < spline.segments; k++) {
      expect(tangentVanishes(spline.coeffs, k, 0)).toBe(true);
      // Each segment is its straight chord: no curvature anywhere, the joint included (a radius
      // of a million px and more is rounding).
      expect(Math.abs(curvatureOnSegment(spline.coeffs, k, 0))).toBeLessThan(1e-6);
      expect(Math.abs(curvatureOnSegment(spline.coeffs, k - 1, 1))).toBeLessThan(1e-6);
    }
    expect(tangentVanishes(spline.coeffs, 1, 0.5)).toBe(false);
    expect(tangentVanishes(buildSpline(POINTS, { tension: 0.5 }).coeffs, 1, 0)).toBe(false);
  });

  it('agrees with finite differences of the heading along the curve, for every family', () => {
    for (const curve of ['cardinal', 'kochanek-bartels', 'b-spline', 'natural']) {
      const spline = buildSpline(POINTS, { curve });
      for (const [k, u] of [
        [1, 0.3],
        [2, 0.7],
        [3, 0.5],
      ]) {
        // κ = dθ/ds: the turn between two nearby tangents over the distance between them.
        const h = 1e-5;
        const [a, b] = [at(spline.coeffs, k, u - h), at(spline.coeffs, k, u + h)];
        const turn = Math.atan2(b.d1[1], b.d1[0]) - Math.atan2(a.d1[1], a.d1[0]);
        const ds = Math.hypot(b.p[0] - a.p[0], b.p[1] - a.p[1]);
        expect(curvatureOnSegment(spline.coeffs, k, u)).toBeCloseTo(turn / ds, 6);
      }
    }
  });

  it('is never NaN or infinite, for any family and any points, coincident ones included (property)', () => {
    const point = fc.record({ x: fc.integer({ min: -50, max: 50 }), y: fc.integer({ min: -50, max: 50 }) });
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 2, maxLength: 7 }).chain((pts) => fc.constant([pts[0], ...pts, pts.at(-1)])),
        fc.constantFrom('cardinal', 'kochanek-bartels', 'b-spline', 'natural'),
        fc.constantFrom(0, 0.5, 1),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, curve, tension, u) => {
          const spline = buildSpline(points, { curve, tension, continuity: -1, bias: 0.5 });
          for (let k = 0; k < spline.segments; k++) {
            for (const v of [0, u, 1]) expect(Number.isFinite(curvatureOnSegment(spline.coeffs, k, v))).toBe(true);
          }
        },
      ),
      { numRuns: 200, seed: 3 },
    );
  });
});
