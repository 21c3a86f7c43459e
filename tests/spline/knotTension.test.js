import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  buildSpline,
  cardinalMatrix,
  createPath,
  readKnots,
  sampleBuilt,
  sampleSpline,
  setKnotValue,
  splineToBezier,
  splineToSvgPath,
  STRIDE,
  tangentOnSegment,
} from '../../src/spline/index.js';
import { optionsArb, pointsArb } from './helpers.js';

const tau01 = fc.double({ min: 0, max: 1, noNaN: true });
const ZIG = Array.from({ length: 8 }, (_, i) => ({ x: i * 60 + (i % 3) * 7, y: (i % 2) * 90 - (i % 3) * 11 }));

/** Samples by way of buildSpline, which reads the points afresh. @param {object[]} pts */
const buildSplineSamples = (pts) => sampleBuilt(buildSpline(pts));

/** @param {Float64Array} coeffs @param {number} k */
const segment = (coeffs, k) => Array.from(coeffs.subarray(STRIDE * k, STRIDE * (k + 1)));

describe('per-knot tension', () => {
  it('a τ_k equal to the global τ at every knot gives identical output, number for number', () => {
    fc.assert(
      fc.property(pointsArb(2, 10), optionsArb, (pts, opts) => {
        const tension = Math.min(1, Math.max(0, opts.tension));
        const o = { ...opts, tension };
        const own = pts.map((p) => ({ ...p, tension }));
        expect(sampleSpline(own, o)).toEqual(sampleSpline(pts, o));
        expect(splineToBezier(own, o)).toEqual(splineToBezier(pts, o));
        expect(splineToSvgPath(own, o)).toBe(splineToSvgPath(pts, o));
        expect(createPath(own, o).length).toBe(createPath(pts, o).length);
      }),
      { numRuns: 150 },
    );
  });

  it('one knot’s τ changes only the two segments that meet at it', () => {
    for (const alpha of [0, 0.5, 1]) {
      for (const closed of [false, true]) {
        const opts = { tension: 0.3, alpha, closed };
        const base = buildSpline(ZIG, opts).coeffs;
        for (const k of [0, 1, 4, 7]) {
          const own = ZIG.map((p, i) => (i === k ? { ...p, tension: 0.9 } : p));
          const spline = buildSpline(own, opts);
          const touched = new Set([k - 1, k].map((j) => (closed ? (j + spline.segments) % spline.segments : j)));
          for (let s = 0; s < spline.segments; s++) {
            const same = segment(spline.coeffs, s).every((v, i) => v === segment(base, s)[i]);
            // Outside, nothing moves; inside, an interior knot's tangent changes both segments
            // (an open end's tangent may be zero whatever τ is: duplicated ends, α > 0).
            if (!touched.has(s)) expect(same, `alpha ${alpha} closed ${closed} knot ${k} segment ${s}`).toBe(true);
            else if (k === 1 || k === 4 || closed)
              expect(same, `alpha ${alpha} closed ${closed} knot ${k} segment ${s}`).toBe(false);
          }
        }
      }
    }
  });

  it('τ_k = 1 gives a zero tangent at that knot only', () => {
    for (const alpha of [0, 0.5, 1]) {
      const own = ZIG.map((p, i) => (i === 3 ? { ...p, tension: 1 } : p));
      const { coeffs } = buildSpline(own, { tension: 0.2, alpha });
      expect(Math.hypot(...Object.values(tangentOnSegment(coeffs, 3, 0)))).toBe(0);
      expect(Math.hypot(...Object.values(tangentOnSegment(coeffs, 2, 1)))).toBeLessThan(1e-12);
      for (const k of [1, 2, 4, 5]) expect(Math.hypot(...Object.values(tangentOnSegment(coeffs, k, 0)))).toBeGreaterThan(1);
    }
  });

  it('m_k = ((1 − τ_k)/2)(p_{k+1} − p_{k−1}) in the uniform case', () => {
    const own = ZIG.map((p, i) => (i === 4 ? { ...p, tension: 0.8 } : p));
    const { coeffs } = buildSpline(own, { tension: 0 });
    const m = tangentOnSegment(coeffs, 4, 0);
    expect(m.x).toBeCloseTo(0.1 * (ZIG[5].x - ZIG[3].x), 12);
    expect(m.y).toBeCloseTo(0.1 * (ZIG[5].y - ZIG[3].y), 12);
    // The same tangent ends the segment before, and its other end keeps the global τ = 0.
    const end = tangentOnSegment(coeffs, 3, 1);
    expect(end.x).toBeCloseTo(m.x, 12);
    expect(tangentOnSegment(coeffs, 3, 0).x).toBeCloseTo(0.5 * (ZIG[4].x - ZIG[2].x), 12);
  });

  it('scales the centripetal and chordal tangents by (1 − τ_k), as the global τ does', () => {
    for (const alpha of [0.5, 1]) {
      const own = ZIG.map((p, i) => (i === 4 ? { ...p, tension: 0.6 } : p));
      const mixed = buildSpline(own, { tension: 0.1, alpha }).coeffs;
      const global = buildSpline(ZIG, { tension: 0.6, alpha }).coeffs;
      expect(tangentOnSegment(mixed, 4, 0).x).toBeCloseTo(tangentOnSegment(global, 4, 0).x, 10);
      expect(tangentOnSegment(mixed, 3, 1).y).toBeCloseTo(tangentOnSegment(global, 3, 1).y, 10);
    }
  });

  it('writes a segment with two tensions as the matrix cardinalMatrix(τ_k, τ_{k+1})', () => {
    expect(cardinalMatrix(0.3, 0.3)).toEqual(cardinalMatrix(0.3));
    const s = 0.5,
      e = 0.1; // τ 0 at the start, 0.8 at the end
    expect(cardinalMatrix(0, 0.8).map((v) => Number(v.toFixed(12)))).toEqual(
      [-s, 2 - e, s - 2, e, 2 * s, e - 3, 3 - 2 * s, -e, -s, 0, s, 0, 0, 1, 0, 0].map((v) => Number(v.toFixed(12))),
    );
  });

  it('samples each call with its own points’ τ, though the arrays behind them are reused', () => {
    const a = ZIG.map((p, i) => (i === 2 ? { ...p, tension: 1 } : p));
    const b = ZIG.map((p, i) => (i === 5 ? { ...p, tension: 0 } : p));
    const out = new Float64Array(2 * (7 * 20 + 1));
    const first = Array.from(sampleSpline(a, {}, out));
    const second = Array.from(sampleSpline(b, {}, out));
    expect(first).toEqual(Array.from(buildSplineSamples(a)));
    expect(second).toEqual(Array.from(buildSplineSamples(b)));
    expect(Array.from(sampleSpline(ZIG, {}, out))).toEqual(Array.from(buildSplineSamples(ZIG)));
  });

  it('refuses a bad per-knot value, naming the point and the field', () => {
    expect(() =>
      readKnots([
        { x: 0, y: 0 },
        { x: 1, y: 1, tension: 2 },
      ]),
    ).toThrow('points[1].tension must be a number in [0, 1], got 2');
    expect(() =>
      sampleSpline([
        { x: 0, y: 0, tension: NaN },
        { x: 1, y: 1 },
      ]),
    ).toThrow(TypeError);
    expect(() =>
      buildSpline([
        { x: 0, y: 0, tension: '0.5' },
        { x: 1, y: 1 },
      ]),
    ).toThrow('points[0].tension');
    expect(readKnots([{ x: 0, y: 0 }, [1, 1]]).tension).toBeNull();
  });

  it('setKnotValue equals a full recompute, and clearing every own value is the plain spline again', () => {
    fc.assert(
      fc.property(
        pointsArb(3, 10),
        optionsArb,
        fc.array(fc.tuple(fc.nat(), fc.option(tau01, { nil: undefined }))),
        (pts, o, edits) => {
          const opts = { ...o, tension: Math.min(1, Math.max(0, o.tension)) };
          const spline = buildSpline(pts, opts);
          const current = pts.map((p) => ({ ...p }));
          for (const [i, value] of edits) {
            const k = i % pts.length;
            const changed = setKnotValue(spline, k, 'tension', value);
            if (value === undefined) delete current[k].tension;
            else current[k].tension = value;
            expect(changed.length).toBeLessThanOrEqual(2);
            expect(spline.coeffs).toEqual(buildSpline(current, opts).coeffs);
          }
          for (let k = 0; k < pts.length; k++) setKnotValue(spline, k, 'tension', undefined);
          expect(spline.knots.tension).toBeNull();
          expect(spline.coeffs).toEqual(buildSpline(pts, opts).coeffs);
        },
      ),
      { numRuns: 150 },
    );
    const spline = buildSpline(ZIG);
    expect(() => setKnotValue(spline, 2, 'tension', 1.5)).toThrow(RangeError);
    expect(() => setKnotValue(spline, 2, 'grain', 3)).toThrow('grain is not a per-knot option');
  });
});
