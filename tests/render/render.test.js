import { describe, expect, it } from 'vitest';
import { render } from '../../src/render/render.js';
import { toSvg } from '../../src/export/exportSvg.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { THEME } from '../../src/render/theme.js';
import { fakeContext, named } from './fakeContext.js';

const points = [
  { x: 10, y: 10 },
  { x: 100, y: 80 },
  { x: 200, y: 20 },
  { x: 300, y: 90 },
];
const frame = { width: 400, height: 300, t: (key, vars) => `${key}${vars ? JSON.stringify(vars) : ''}` };

function draw(view = {}, docSettings = {}, extra = {}, frameExtra = {}) {
  const state = {
    doc: makeDoc(points, docSettings),
    view: { ...DEFAULT_VIEW, ...view },
    selected: -1,
    hoverSegment: -1,
    guides: [],
    selection: [],
    box: null,
    ...extra,
  };
  const derived = createDeriver()(state);
  const ctx = fakeContext();
  render(/** @type {any} */ (ctx), /** @type {any} */ (state), derived, { ...frame, ...frameExtra });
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
      guides: [],
      selection: [],
      box: null,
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
      guides: [],
      selection: [],
      box: null,
    };
    const derived = createDeriver()(/** @type {any} */ (state));
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), derived, { ...frame, grainPreview: true });
    expect(named(ctx.calls, 'arc')).toHaveLength(4 + 13);
    expect(named(ctx.calls, 'lineTo')).toHaveLength(12);
  });

  it('rings the selected point and invites a click on an empty canvas', () => {
    const { calls } = draw({}, {}, { selected: 2, selection: [2] });
    expect(named(calls, 'arc').some((c) => c[1] === 200 && c[2] === 20 && c[3] === 10)).toBe(true);
    const state = { doc: makeDoc([]), view: DEFAULT_VIEW, selected: -1, hoverSegment: -1, guides: [], selection: [], box: null };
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
      guides: [],
      selection: [],
      box: null,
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
      view: {
        ...DEFAULT_VIEW,
        showTangents: true,
        showHandles: true,
        showPhantoms: true,
        showSamples: true,
        showGrid: true,
      },
      selected: 0,
      hoverSegment: 1,
      guides: [{ axis: 'x', value: 5, from: { x: 5, y: 5 }, to: { x: 5, y: 5 } }],
      selection: [0, 1],
      box: { minX: 5, minY: 5, maxX: 5, maxY: 5 },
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
  it('draws dense markers once a pixel along the way, every marker inside a square drawn', async () => {
    const { drawSamples, DENSE_MARKERS } = await import('../../src/render/drawPoints.js');
    // a spiral of 50 000 samples, 0.01–0.05 px apart, crossing nothing
    const n = 25 * DENSE_MARKERS;
    const samples = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) {
      const a = i / 2000;
      samples[2 * i] = 400 + (20 + a * 12) * Math.cos(a);
      samples[2 * i + 1] = 300 + (20 + a * 12) * Math.sin(a);
    }
    const ctx = fakeContext();
    drawSamples(/** @type {any} */ (ctx), samples, { zoom: 1, ox: 0, oy: 0 });
    const squares = named(ctx.calls, 'fillRect').map((c) => /** @type {number[]} */ (c.slice(1)));
    // 4 300 px of spiral: about a square a pixel along it, instead of 50 000
    expect(squares.length).toBeLessThan(n / 8);
    const inside = (/** @type {number} */ px, /** @type {number} */ py) =>
      squares.some(([x, y, w, h]) => px >= x && px <= x + w && py >= y && py <= y + h);
    for (let i = 0; i < n; i += 97) expect(inside(samples[2 * i], samples[2 * i + 1])).toBe(true);
  });

  it('draws control points as circles, and as squares past DENSE_MARKERS', async () => {
    const { DENSE_MARKERS } = await import('../../src/render/drawPoints.js');
    const few = Array.from({ length: 50 }, (_, i) => ({ x: i, y: i % 7 }));
    // squares 10 px apart: each in a cell of its own, each drawn
    const many = Array.from({ length: DENSE_MARKERS + 1 }, (_, i) => ({ x: (i % 90) * 10, y: Math.floor(i / 90) * 10 }));
    for (const [pts, arcs, rects] of [
      [few, 50, 0],
      [many, 0, DENSE_MARKERS + 1],
    ]) {
      const state = {
        doc: makeDoc(pts),
        view: { ...DEFAULT_VIEW, showPolygon: false },
        selected: -1,
        hoverSegment: -1,
        guides: [],
        selection: [],
        box: null,
      };
      const ctx = fakeContext();
      render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), frame);
      expect(named(ctx.calls, 'arc')).toHaveLength(arcs);
      // one fillRect is the background
      expect(named(ctx.calls, 'fillRect')).toHaveLength(rects + 1);
    }
  });
});

describe('the camera', () => {
  const points = [
    { x: 100, y: 100 },
    { x: 200, y: 50 },
    { x: 300, y: 120 },
  ];
  const camera = { x: 150, y: 100, zoom: 2 };
  const drawAt = (view = {}, extra = {}) => {
    const state = {
      doc: makeDoc(points),
      view: { ...DEFAULT_VIEW, ...view },
      selected: 1,
      hoverSegment: -1,
      guides: [],
      selection: [1],
      box: null,
      ...extra,
    };
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), {
      ...frame,
      camera,
    });
    return ctx.calls;
  };

  it('builds the curve under the world transform and strokes it at its own width on screen', () => {
    const calls = drawAt();
    // screen = (world − centre) · 2 + canvas centre: paths are built relative to the camera's
    // centre (150, 100), small numbers wherever the view is, and moved to the canvas's (200, 150).
    expect(named(calls, 'transform')[0]).toEqual(['transform', 2, 0, 0, 2, 200, 150]);
    expect(named(calls, 'moveTo').some((c) => c[1] === 100 - 150 && c[2] === 100 - 100)).toBe(true);
    const widths = named(calls, 'set lineWidth').map((c) => c[1]);
    expect(widths).toContain(THEME.curveWidth);
    expect(widths.every((w) => /** @type {number} */ (w) <= THEME.curveWidth + 4)).toBe(true);
    // The stroke comes after the restore: the line width is not scaled by the zoom.
    const i = calls.findIndex((c) => c[0] === 'bezierCurveTo');
    const restore = calls.findIndex((c, k) => k > i && c[0] === 'restore');
    const stroke = calls.findIndex((c, k) => k > i && c[0] === 'stroke');
    expect(restore).toBeGreaterThan(i);
    expect(stroke).toBeGreaterThan(restore);
  });

  it('draws the points where the camera puts them, at their own size', () => {
    const arcs = named(drawAt(), 'arc');
    expect(arcs.slice(0, 3).map((c) => [c[1], c[2], c[3]])).toEqual([
      [100, 150, THEME.pointRadius],
      [300, 50, THEME.pointRadius],
      [500, 190, THEME.pointRadius],
    ]);
    // The selected point's ring, round p₁ on screen.
    expect(arcs[3].slice(1, 4)).toEqual([300, 50, THEME.pointRadius + 4]);
    const labels = named(drawAt({ showNumbers: true }), 'fillText');
    expect(labels[1].slice(1)).toEqual(['p₁', 300 + THEME.pointRadius + 3, 50 - THEME.pointRadius - 3]);
  });

  it('draws the grid under everything and its rulers, only when asked', () => {
    expect(named(drawAt(), 'fillText')).toEqual([]);
    const calls = drawAt({ showGrid: true, showPolygon: false });
    const firstCurve = calls.findIndex((c) => c[0] === 'bezierCurveTo');
    const gridLines = calls.slice(0, firstCurve).filter((c) => c[0] === 'lineTo');
    // At zoom 2 the grid is every 10 units (20 px). The canvas shows x ∈ [50, 250]: 21 lines;
    // y ∈ [25, 175]: 30 … 170, 15 lines.
    expect(gridLines).toHaveLength(21 + 15);
    const labels = calls
      .slice(0, firstCurve)
      .filter((c) => c[0] === 'fillText')
      .map((c) => c[1]);
    // Every major line (50 units) is labelled, except one under the other ruler (x = 50 is at
    // 0 px) and one that would be cut off by the edge (x = 250 is at 400 px, the canvas's width).
    expect(labels).toEqual(['100', '150', '200', '50', '100', '150']);
  });

  it('scales the car with the road (its length in world units) and puts it where the camera puts its pose', () => {
    const carImage = { complete: true, naturalWidth: 10, naturalHeight: 5 };
    const car = { fraction: 0, direction: 1, heading: 0, size: 48 };
    const { calls } = draw({ showCar: true }, {}, { car }, { camera, carImage });
    const [image] = named(calls, 'drawImage');
    // 48 units long at zoom 2: 96 px on screen, half as high as the picture's aspect says.
    expect(image.slice(2)).toEqual([-48, -24, 96, 48]);
    // At fraction 0 the car's centre is p₀ = (10, 10): (10 − 150)·2 + 200, (10 − 100)·2 + 150.
    expect(named(calls, 'translate').at(-1)?.slice(1)).toEqual([-80, -30]);
  });

  it('draws the tangents in world units and their arrowheads at their own size on screen', () => {
    const { calls, derived } = draw({ showTangents: true, showPolygon: false }, {}, {}, { camera });
    const c = derived.spline.coeffs;
    // m₀ = P′(0) of segment 0 (its coefficients c), at 2 px a unit from p₀ on screen (−80, −30).
    const start = calls.findIndex((k) => k[0] === 'moveTo' && k[1] === -80 && k[2] === -30);
    expect(start).toBeGreaterThan(-1);
    const tip = { x: -80 + 2 * c[2], y: -30 + 2 * c[6] };
    expect(calls[start + 1]).toEqual(['lineTo', tip.x, tip.y]);
    const head = calls.slice(start + 2).find((k) => k[0] === 'lineTo');
    const back = Math.hypot(/** @type {number} */ (head?.[1]) - tip.x, /** @type {number} */ (head?.[2]) - tip.y);
    expect(back).toBeCloseTo(Math.hypot(THEME.arrowhead.length, THEME.arrowhead.halfWidth), 9);
  });

  it('draws a snap guide from the point aligned with to the snapped one, dashed, on screen', () => {
    const guides = [{ axis: 'x', value: 200, from: { x: 200, y: 50 }, to: { x: 200, y: 120 } }];
    const calls = drawAt({}, { guides });
    const dash = calls.findIndex((c) => c[0] === 'setLineDash' && JSON.stringify(c[1]) === JSON.stringify(THEME.guide.dash));
    expect(dash).toBeGreaterThan(-1);
    const from = calls.findIndex((c, k) => k > dash && c[0] === 'moveTo');
    expect(calls.slice(from, from + 3)).toEqual([['moveTo', 300, 50], ['lineTo', 300, 190], ['stroke']]);
  });
});

it('keeps a far-away curve on its points at 50× (paths are built relative to the view, in doubles)', () => {
  const far = [
    { x: 999000.3, y: -999000.7 },
    { x: 999010.1, y: -998990.2 },
    { x: 999020.9, y: -999000.4 },
  ];
  const state = {
    doc: makeDoc(far),
    view: { ...DEFAULT_VIEW },
    selected: -1,
    hoverSegment: -1,
    guides: [],
    selection: [],
    box: null,
  };
  const ctx = fakeContext();
  const camera = { x: 999010, y: -998995, zoom: 50 };
  render(/** @type {any} */ (ctx), /** @type {any} */ (state), createDeriver()(/** @type {any} */ (state)), { ...frame, camera });
  const start = named(ctx.calls, 'moveTo').find((c) => Math.abs(/** @type {number} */ (c[1])) < 100);
  // p₀ relative to the centre: small, exact to 1e-9 (a float32 of 999000.3 is off by 0.02).
  expect(start?.[1]).toBeCloseTo(999000.3 - 999010, 9);
  expect(start?.[2]).toBeCloseTo(-999000.7 + 998995, 9);
});
