// Cross-checks against d3-shape, an independent implementation of the same curves
// (a dev dependency of the tests and the benchmark only).
import { curveCardinal, curveCatmullRom, line } from 'd3-shape';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { splineToBezier } from '../../src/spline/index.js';
import { spreadPointsArb } from './helpers.js';

/** A context that records d3's drawing calls. */
function recorder() {
  /** @type {number[][]} */
  const curves = [];
  return {
    curves,
    moveTo() {},
    lineTo() {},
    closePath() {},
    /** @param {number[]} args */
    bezierCurveTo(...args) {
      curves.push(args);
    },
  };
}

/** Interior segments 1 … n − 3, where no phantom point is involved. */
function compareInterior(pts, curve, ours) {
  const ctx = recorder();
  line()
    .x((p) => p.x)
    .y((p) => p.y)
    .curve(curve)
    .context(/** @type {any} */ (ctx))(pts);
  // d3 emits one Bézier per segment, in order (its first and last are its own end rules).
  expect(ctx.curves.length).toBe(pts.length - 1);
  const scale = 1e-9 * Math.max(1, ...pts.map((p) => Math.abs(p.x) + Math.abs(p.y)));
  for (let k = 1; k <= pts.length - 3; k++) {
    const theirs = ctx.curves[k];
    const mine = Array.from(ours.subarray(8 * k + 2, 8 * k + 8));
    for (let i = 0; i < 6; i++) expect(Math.abs(theirs[i] - mine[i])).toBeLessThanOrEqual(scale * 100);
  }
}

describe('d3-shape cross-check', () => {
  it('matches curveCardinal.tension(τ) on interior segments (property)', () => {
    fc.assert(
      fc.property(spreadPointsArb(4, 10, 1), fc.double({ min: 0, max: 1, noNaN: true }), (pts, tension) => {
        compareInterior(pts, curveCardinal.tension(tension), splineToBezier(pts, { tension }));
      }),
    );
  });

  it('matches curveCatmullRom.alpha(0.5) with τ = 0, α = 0.5 on interior segments (property)', () => {
    fc.assert(
      fc.property(spreadPointsArb(4, 10, 1), (pts) => {
        compareInterior(pts, curveCatmullRom.alpha(0.5), splineToBezier(pts, { tension: 0, alpha: 0.5 }));
      }),
    );
  });

  it('matches curveCatmullRom.alpha(1), the chordal form', () => {
    const pts = [
      { x: 0, y: 0 },
      { x: 10, y: 80 },
      { x: 200, y: 90 },
      { x: 210, y: 0 },
      { x: 400, y: 30 },
      { x: 420, y: 300 },
    ];
    compareInterior(pts, curveCatmullRom.alpha(1), splineToBezier(pts, { tension: 0, alpha: 1 }));
  });
});
