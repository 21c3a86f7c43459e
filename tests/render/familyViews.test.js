import { describe, expect, it } from 'vitest';
import { drawComb, drawJointMarks } from '../../src/render/drawComb.js';
import { drawParamTicks } from '../../src/render/drawParamTicks.js';
import { render } from '../../src/render/render.js';
import { IDENTITY_LENS } from '../../src/render/lens.js';
import { THEME } from '../../src/render/theme.js';
import { createPath, curvatureComb } from '../../src/spline/index.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { fakeContext, named } from './fakeContext.js';

const points = [
  { x: 10, y: 200 },
  { x: 120, y: 40 },
  { x: 240, y: 220 },
  { x: 360, y: 60 },
];

describe('the curvature comb', () => {
  it('draws each tooth κ·scale long along the normal (cut at maxTooth), away from the centre of curvature', () => {
    const comb = curvatureComb(createPath(points, {}), 4);
    for (const scale of [1000, 5000]) {
      const ctx = fakeContext();
      drawComb(/** @type {any} */ (ctx), comb, scale, IDENTITY_LENS);
      // The teeth are the first path: a moveTo at the sample, a lineTo at the tip, per sample.
      const ends = named(ctx.calls, 'lineTo').slice(0, comb.kappa.length);
      comb.kappa.forEach((k, i) => {
        const [x, y] = [comb.xy[2 * i], comb.xy[2 * i + 1]];
        const [, tx, ty] = /** @type {[string, number, number]} */ (ends[i]);
        expect(Math.hypot(tx - x, ty - y)).toBeCloseTo(Math.min(Math.abs(k) * scale, THEME.comb.maxTooth), 9);
        // The centre of curvature lies at xy + normal/κ: the tooth points the other way.
        const towardsCentre = ((tx - x) * comb.normal[2 * i] + (ty - y) * comb.normal[2 * i + 1]) * Math.sign(k);
        if (Math.abs(k) > 1e-9) expect(towardsCentre).toBeLessThan(0);
      });
    }
    // Both lengths occur: teeth in proportion, and teeth cut.
    const lengths = Array.from(comb.kappa, (k) => Math.abs(k) * 5000);
    expect(Math.min(...lengths)).toBeLessThan(THEME.comb.maxTooth);
    expect(Math.max(...lengths)).toBeGreaterThan(THEME.comb.maxTooth);
  });

  it('marks each joint that is not G¹ with a triangle above its point', () => {
    const ctx = fakeContext();
    drawJointMarks(/** @type {any} */ (ctx), [{ x: 50, y: 60 }], IDENTITY_LENS);
    const [, x, y] = /** @type {[string, number, number]} */ (named(ctx.calls, 'moveTo')[0]);
    expect([x, y]).toEqual([50, 60 - THEME.pointRadius - 4]);
    expect(named(ctx.calls, 'fill')).toHaveLength(1);
  });
});

describe('the parametrization ticks', () => {
  it('puts a dot at every sample and a bar across the path at every equal-length point', () => {
    const samples = Float64Array.from([0, 0, 10, 0, 30, 0]);
    const even = Float64Array.from([0, 0, 15, 0, 30, 0]);
    const ctx = fakeContext();
    drawParamTicks(/** @type {any} */ (ctx), samples, even, IDENTITY_LENS);
    expect(named(ctx.calls, 'arc').map((c) => c.slice(1, 3))).toEqual([
      [0, 0],
      [10, 0],
      [30, 0],
    ]);
    // Bars across a path along x: vertical, THEME.param.bar either side.
    const bar = THEME.param.bar;
    expect(
      named(ctx.calls, 'moveTo')
        .slice(0, 3)
        .map((c) => c.slice(1)),
    ).toEqual([
      [0, bar],
      [15, bar],
      [30, bar],
    ]);
  });
});

describe('the compare-families legend', () => {
  it('names this curve and the others, and counts the segments a drag changed', () => {
    const frame = { width: 400, height: 300, t: (key, vars) => `${key}${vars ? JSON.stringify(vars) : ''}`, changed: [0, 1] };
    const state = {
      doc: makeDoc(points, { curve: 'b-spline' }),
      view: { ...DEFAULT_VIEW, compareFamilies: true },
      selected: -1,
      hoverSegment: -1,
      guides: [],
      selection: [],
      box: null,
    };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
    const words = named(ctx.calls, 'fillText').map((c) => c[1]);
    expect(words).toContain('legend.familyCurrent{"family":"curve.b-spline"}');
    expect(words).toContain('legend.family{"family":"curve.natural"}');
    expect(words).toContain('legend.changed{"count":2,"total":3}');
    // The changed segments are drawn wide under the curve: one Bézier each.
    const wide = ctx.calls.findIndex((c) => c[0] === 'set strokeStyle' && c[1] === THEME.changed);
    expect(wide).toBeGreaterThan(-1);
  });
});
