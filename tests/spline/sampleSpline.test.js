import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { buildSpline, sampleBuilt, sampleCount, sampleSpline } from '../../src/spline/index.js';
import { allFinite, optionsArb, pointsArb, scaleOf } from './helpers.js';
import { labSpline } from './labPort.js';

/** @param {Float64Array} s @param {number} i */
const at = (s, i) => ({ x: s[2 * i], y: s[2 * i + 1] });

describe('sampleSpline', () => {
  const road = [
    { x: 60, y: 300 },
    { x: 200, y: 120 },
    { x: 360, y: 320 },
    { x: 520, y: 110 },
    { x: 700, y: 280 },
  ];

  it('gives (n − 1)·grain + 1 samples open and n·grain + 1 closed', () => {
    expect(sampleSpline(road, { grain: 7 }).length).toBe(2 * (4 * 7 + 1));
    expect(sampleSpline(road, { grain: 7, closed: true }).length).toBe(2 * (5 * 7 + 1));
    expect(sampleCount(5, { grain: 7 })).toBe(29);
    expect(sampleCount(5, { grain: 7, closed: true })).toBe(36);
  });

  it('ends on the last control point (the lab stopped one sample short)', () => {
    const s = sampleSpline(road, { grain: 3 });
    expect(at(s, s.length / 2 - 1)).toEqual(road[4]);
  });

  it('closes on the first point', () => {
    const s = sampleSpline(road, { grain: 3, closed: true });
    expect(at(s, s.length / 2 - 1)).toEqual(road[0]);
  });

  it.each([0, 0.2, 0.5, 0.8, 1])('equals the lab algorithm (fixed) with ends duplicate at τ = %f', (tension) => {
    for (const grain of [1, 5, 20, 45]) {
      const lab = labSpline(
        road.map((p) => [p.x, p.y]),
        grain,
        tension,
      );
      const ours = sampleSpline(road, { grain, tension, ends: 'duplicate' });
      expect(ours.length).toBe(2 * lab.length);
      lab.forEach(([x, y], i) => {
        expect(ours[2 * i]).toBeCloseTo(x, 9);
        expect(ours[2 * i + 1]).toBeCloseTo(y, 9);
      });
    }
  });

  it('handles 0, 1 and 2 points, and closed with fewer than 3 as open', () => {
    expect(sampleSpline([]).length).toBe(0);
    expect(Array.from(sampleSpline([{ x: 3, y: 4 }]))).toEqual([3, 4]);
    const two = sampleSpline(
      [
        { x: 0, y: 0 },
        { x: 10, y: 20 },
      ],
      { grain: 4 },
    );
    expect(two.length).toBe(10);
    for (let i = 0; i < 5; i++) expect(two[2 * i + 1]).toBeCloseTo(2 * two[2 * i], 12);
    expect(
      sampleSpline(
        [
          [0, 0],
          [10, 20],
        ],
        { grain: 4, closed: true },
      ),
    ).toEqual(two);
  });

  it('fills a large enough `out` and returns a view of it', () => {
    const out = new Float64Array(1000);
    const s = sampleSpline(road, { grain: 3 }, out);
    expect(s.buffer).toBe(out.buffer);
    expect(s.length).toBe(2 * 13);
    expect(Array.from(s)).toEqual(Array.from(sampleSpline(road, { grain: 3 })));
    const small = new Float64Array(4);
    expect(sampleSpline(road, { grain: 3 }, small).buffer).not.toBe(small.buffer);
  });

  it('never mutates the points', () => {
    const pts = road.map((p) => Object.freeze({ ...p }));
    Object.freeze(pts);
    expect(() => sampleSpline(pts, { closed: true, ends: 'reflect', alpha: 0.5 })).not.toThrow();
  });

  it('rejects bad input with a message naming the place', () => {
    expect(() =>
      sampleSpline([
        { x: 0, y: 0 },
        { x: 1, y: 1 },
        { x: 2, y: 2 },
        { x: 3, y: NaN },
      ]),
    ).toThrow('points[3].y is NaN');
    expect(() => sampleSpline(road, { grain: 0.5 })).toThrow('grain must be an integer >= 1, got 0.5');
  });

  it('passes through every control point (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 10), optionsArb, (pts, opts) => {
        const s = sampleSpline(pts, opts);
        const tol = 1e-9 * scaleOf(pts);
        pts.forEach((p, i) => {
          const q = at(s, i * opts.grain);
          expect(Math.abs(q.x - p.x)).toBeLessThanOrEqual(tol);
          expect(Math.abs(q.y - p.y)).toBeLessThanOrEqual(tol);
        });
      }),
    );
  });

  it('puts every sample on its chord at τ = 1 (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 8), fc.boolean(), fc.constantFrom('duplicate', 'reflect'), (pts, closed, ends) => {
        const grain = 9;
        const s = sampleSpline(pts, { tension: 1, grain, closed, ends });
        const n = pts.length;
        const segments = closed && n >= 3 ? n : n - 1;
        for (let k = 0; k < segments; k++) {
          const a = pts[k];
          const b = pts[(k + 1) % n];
          const len = Math.hypot(b.x - a.x, b.y - a.y);
          for (let j = 0; j <= grain; j++) {
            const q = at(s, k * grain + j);
            // distance from the chord's line, and staying between its ends
            const cross = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
            expect(Math.abs(cross)).toBeLessThanOrEqual(1e-9 * scaleOf(pts) * (len + 1));
            const dot = (b.x - a.x) * (q.x - a.x) + (b.y - a.y) * (q.y - a.y);
            expect(dot).toBeGreaterThanOrEqual(-1e-9 * scaleOf(pts) ** 2);
            expect(dot).toBeLessThanOrEqual(len * len + 1e-9 * scaleOf(pts) ** 2);
          }
        }
      }),
    );
  });

  it('changes density with grain, never the shape (property)', () => {
    fc.assert(
      fc.property(pointsArb(2, 8), optionsArb, fc.integer({ min: 2, max: 4 }), (pts, opts, factor) => {
        const coarse = sampleSpline(pts, opts);
        const fine = sampleSpline(pts, { ...opts, grain: opts.grain * factor });
        const tol = 1e-9 * scaleOf(pts);
        for (let i = 0; i < coarse.length / 2; i++) {
          const q = at(fine, i * factor);
          expect(Math.abs(q.x - coarse[2 * i])).toBeLessThanOrEqual(tol);
          expect(Math.abs(q.y - coarse[2 * i + 1])).toBeLessThanOrEqual(tol);
        }
      }),
    );
  });

  it('never yields NaN or Infinity for finite input, coincident points included (property)', () => {
    fc.assert(
      fc.property(pointsArb(0, 12), optionsArb, (pts, opts) => {
        expect(allFinite(sampleSpline(pts, opts))).toBe(true);
      }),
    );
    const same = Array.from({ length: 5 }, () => ({ x: 7, y: 7 }));
    for (const alpha of [0, 0.5, 1]) expect(allFinite(sampleSpline(same, { alpha, closed: true }))).toBe(true);
  });

  it('sampleBuilt gives the same samples as sampleSpline', () => {
    fc.assert(
      fc.property(pointsArb(0, 8), optionsArb, (pts, opts) => {
        expect(sampleBuilt(buildSpline(pts, opts))).toEqual(sampleSpline(pts, opts));
      }),
    );
  });
});
