import { describe, expect, it } from 'vitest';
import { render } from '../../src/render/render.js';
import { toSvg } from '../../src/export/exportSvg.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { fakeContext, named } from './fakeContext.js';

const points = [
  { x: 10, y: 10 },
  { x: 100, y: 80 },
  { x: 200, y: 20 },
  { x: 300, y: 90 },
];
const frame = { width: 400, height: 300, t: (key, vars) => `${key}${vars ? JSON.stringify(vars) : ''}` };

function draw(view = {}, docSettings = {}, extra = {}) {
  const state = {
    doc: makeDoc(points, docSettings),
    view: { ...DEFAULT_VIEW, ...view },
    selected: -1,
    hoverSegment: -1,
    ...extra,
  };
  const derived = createDeriver()(state);
  const ctx = fakeContext();
  render(/** @type {any} */ (ctx), /** @type {any} */ (state), derived, frame);
  return { calls: ctx.calls, derived };
}

describe('render', () => {
  it('draws the exact curve as one Bézier per segment, ending on the last point', () => {
    const { calls } = draw();
    const curves = named(calls, 'bezierCurveTo');
    expect(curves).toHaveLength(3);
    expect(curves[2].slice(5)).toEqual([300, 90]);
  });

  it('draws the grain polyline in polyline mode, through every sample', () => {
    const { calls } = draw({ drawMode: 'polyline', showPolygon: false }, { grain: 5 });
    expect(named(calls, 'bezierCurveTo')).toHaveLength(0);
    expect(named(calls, 'lineTo')).toHaveLength(3 * 5);
  });

  it('draws the samples, tangents, handles and phantoms only when asked', () => {
    const off = draw({ showPolygon: false });
    const on = draw(
      { showPolygon: false, showSamples: true, showTangents: true, showHandles: true, showPhantoms: true },
      { grain: 4 },
    );
    // control points: 4 arcs; samples: 13 more; phantom rings: 2 more
    expect(named(off.calls, 'arc')).toHaveLength(4);
    expect(named(on.calls, 'arc')).toHaveLength(4 + 13 + 2);
    expect(named(on.calls, 'fillRect').length).toBeGreaterThan(named(off.calls, 'fillRect').length);
    expect(named(on.calls, 'fillText').map((c) => c[1])).toEqual(['p₋₁ canvas.phantom', 'p₄ canvas.phantom']);
  });

  it('draws five ghost curves and a legend when comparing tensions', () => {
    const { calls } = draw({ compare: true, showPolygon: false });
    expect(named(calls, 'fillText').map((c) => c[1])).toEqual([
      'legend.current{"tension":"0.50"}',
      ...[0, 0.25, 0.5, 0.75, 1].map((t) => `legend.tension{"tension":"${t.toFixed(2)}"}`),
    ]);
  });

  it('draws every word after the car, so the car never hides a label', () => {
    const carImage = { complete: true, naturalWidth: 10, naturalHeight: 5 };
    const state = {
      doc: makeDoc(points),
      view: { ...DEFAULT_VIEW, showPhantoms: true, showNumbers: true, compare: true },
      selected: -1,
      hoverSegment: -1,
      car: { fraction: 0, direction: 1, heading: 0, size: 48 },
    };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), {
      ...frame,
      carImage: /** @type {any} */ (carImage),
    });
    const car = ctx.calls.findIndex((c) => c[0] === 'drawImage');
    const words = ctx.calls.map((c, i) => (c[0] === 'fillText' ? i : -1)).filter((i) => i >= 0);
    expect(car).toBeGreaterThan(0);
    expect(words.length).toBe(2 + 4 + 6);
    expect(Math.min(...words)).toBeGreaterThan(car);
    expect(
      named(ctx.calls, 'fillText')
        .slice(2, 6)
        .map((c) => c[1]),
    ).toEqual(['p₀', 'p₁', 'p₂', 'p₃']);
  });

  it('shows the samples and their polyline while the grain changes', () => {
    const state = {
      doc: makeDoc(points, { grain: 4 }),
      view: { ...DEFAULT_VIEW, showPolygon: false },
      selected: -1,
      hoverSegment: -1,
    };
    const derived = createDeriver()(/** @type {any} */ (state));
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), derived, { ...frame, grainPreview: true });
    expect(named(ctx.calls, 'arc')).toHaveLength(4 + 13);
    expect(named(ctx.calls, 'lineTo')).toHaveLength(12);
  });

  it('rings the selected point and invites a click on an empty canvas', () => {
    const { calls } = draw({}, {}, { selected: 2 });
    expect(named(calls, 'arc').some((c) => c[1] === 200 && c[2] === 20 && c[3] === 10)).toBe(true);
    const state = { doc: makeDoc([]), view: DEFAULT_VIEW, selected: -1, hoverSegment: -1 };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
    expect(named(ctx.calls, 'fillText')[0][1]).toBe('canvas.empty');
  });

  it('marks the points with their own τ, and only those, with a ring and the value', () => {
    const state = {
      doc: makeDoc(points.map((p, i) => (i === 1 ? { ...p, tension: 0.8 } : p))),
      view: DEFAULT_VIEW,
      selected: -1,
      hoverSegment: -1,
    };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
    const ringRadius = 6 + 7;
    const rings = named(ctx.calls, 'arc').filter((c) => c[3] === ringRadius);
    expect(rings.map((c) => [c[1], c[2]])).toEqual([[100, 80]]);
    expect(named(ctx.calls, 'fillText').map((c) => c[1])).toEqual(['τ 0.80']);
    expect(named(draw().calls, 'fillText')).toEqual([]);
  });

  it('never draws NaN, even for coincident points', () => {
    const state = {
      doc: makeDoc(
        [
          { x: 5, y: 5 },
          { x: 5, y: 5 },
          { x: 5, y: 5 },
        ],
        { tension: 1 },
      ),
      view: { ...DEFAULT_VIEW, showTangents: true, showHandles: true, showPhantoms: true, showSamples: true },
      selected: 0,
      hoverSegment: 1,
    };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
    for (const call of ctx.calls)
      for (const arg of call.slice(1)) if (typeof arg === 'number') expect(Number.isFinite(arg)).toBe(true);
  });
});

describe('toSvg', () => {
  it('writes the exact path and the control points', () => {
    const svg = toSvg(makeDoc(points), 400, 300);
    expect(svg).toMatch(/^<svg xmlns="http:\/\/www.w3.org\/2000\/svg" width="400" height="300"/);
    // The path's own commands, not the whole document (its <title> has capitals too).
    const d = /<path d="([^"]+)"/.exec(svg)?.[1] ?? '';
    expect(d.match(/C/g)).toHaveLength(3);
    expect(d).toMatch(/^M10,10C/);
    expect(d).toMatch(/ 300,90$/);
    expect(svg.match(/<circle/g)).toHaveLength(4);
  });
});

describe('dense markers', () => {
  it('draws control points as circles, and as squares past DENSE_MARKERS', async () => {
    const { DENSE_MARKERS } = await import('../../src/render/drawPoints.js');
    const few = Array.from({ length: 50 }, (_, i) => ({ x: i, y: i % 7 }));
    const many = Array.from({ length: DENSE_MARKERS + 1 }, (_, i) => ({ x: i % 900, y: Math.floor(i / 900) * 10 }));
    for (const [pts, arcs, rects] of [
      [few, 50, 0],
      [many, 0, DENSE_MARKERS + 1],
    ]) {
      const state = { doc: makeDoc(pts), view: { ...DEFAULT_VIEW, showPolygon: false }, selected: -1, hoverSegment: -1 };
      const ctx = fakeContext();
      render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
      expect(named(ctx.calls, 'arc')).toHaveLength(arcs);
      // one fillRect is the background
      expect(named(ctx.calls, 'fillRect')).toHaveLength(rects + 1);
    }
  });
});
