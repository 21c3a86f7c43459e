// Geometry at the edges: one spot, two points, collinear points, coordinates of 1e6 px,
// τ at both ends of its range. Nothing drawn and nothing in the car's state is ever NaN.
import { describe, expect, it } from 'vitest';
import { advance } from '../../src/car/advance.js';
import { carPose } from '../../src/car/carPose.js';
import { createCar } from '../../src/car/carState.js';
import { render } from '../../src/render/render.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';
import { fakeContext } from './fakeContext.js';

const cases = {
  'one spot': Array.from({ length: 5 }, () => ({ x: 42, y: 42 })),
  'two points': [
    { x: 0, y: 0 },
    { x: 300, y: 100 },
  ],
  collinear: [
    { x: 0, y: 0 },
    { x: 100, y: 100 },
    { x: 200, y: 200 },
    { x: 300, y: 300 },
  ],
  'back and forth on a line': [
    { x: 0, y: 0 },
    { x: 300, y: 0 },
    { x: 100, y: 0 },
    { x: 400, y: 0 },
  ],
  '1e6 px': [
    { x: -1e6, y: -1e6 },
    { x: 1e6, y: -1e6 },
    { x: 1e6, y: 1e6 },
    { x: -1e6, y: 1e6 },
  ],
  'coincident pairs': [
    { x: 0, y: 0 },
    { x: 0, y: 0 },
    { x: 100, y: 50 },
    { x: 100, y: 50 },
    { x: 200, y: 0 },
  ],
};
const image = { complete: true, naturalWidth: 96, naturalHeight: 48 };

describe.each(Object.entries(cases))('%s', (_, points) => {
  it.each([
    [0, false, 'duplicate', 0],
    [1, false, 'duplicate', 0],
    [0, true, 'reflect', 0.5],
    [1, true, 'reflect', 1],
    [0.5, false, 'reflect', 1],
  ])('τ = %f, closed %s, %s ends, α = %f: no NaN drawn or driven', (tension, closed, ends, alpha) => {
    const view = { ...DEFAULT_VIEW, showSamples: true, showTangents: true, showHandles: true, showPhantoms: true, compare: true };
    let car = { ...createCar({ loop: 'pingpong' }), playing: true };
    let state, derived;
    // Every timing drives it: a cusp or a point-sized segment must not make any of them NaN.
    for (const kind of /** @type {const} */ (['constant', 'eased', 'keys', 'limits'])) {
      const timing = { ...DEFAULT_TIMING, kind, speed: 1000, duration: 2, easing: 'ease-in-out', maxSpeed: 1000 };
      const doc = makeDoc(points, { tension, closed, ends, alpha, timing });
      state = { doc, view, selected: 1, hoverSegment: 0, guides: [], selection: [1], box: null, car };
      derived = createDeriver()(/** @type {any} */ (state));
      const options = { grain: doc.grain, speed: 1000, timing: derived.timing() };
      expect(Number.isFinite(options.timing.duration), kind).toBe(true);
      for (let i = 0; i < 100; i++) {
        car = advance(car, 1 / 30, derived.path, options);
        const pose = carPose(car, derived.path);
        for (const v of [car.fraction, car.heading, car.time ?? 0, pose.x, pose.y, pose.angle, pose.distance])
          expect(Number.isFinite(v), kind).toBe(true);
      }
      car = { ...car, time: null };
    }
    const ctx = fakeContext();
    render(/** @type {any} */ (ctx), /** @type {any} */ ({ ...state, car }), derived, {
      width: 800,
      height: 600,
      t: (k) => k,
      carImage: /** @type {any} */ (image),
    });
    for (const call of ctx.calls)
      for (const arg of call.slice(1)) if (typeof arg === 'number') expect(Number.isFinite(arg), call[0]).toBe(true);
  });
});

describe.each(Object.entries(cases))('%s, every family and its views', (_, points) => {
  it.each(['cardinal', 'kochanek-bartels', 'b-spline', 'natural'])(
    '%s: no NaN in the ghosts, the comb, the ticks or the joints',
    (curve) => {
      const view = { ...DEFAULT_VIEW, compare: true, compareFamilies: true, showComb: true, showParam: true };
      // A corner at p₁ and a one-sided one at p₂ where the family reads them.
      const own = points.map((p, i) => (i === 1 ? { ...p, continuity: -1 } : i === 2 ? { ...p, continuity: 1, bias: -1 } : p));
      const doc = makeDoc(own, { curve, tension: 1 });
      const state = { doc, view, selected: 1, hoverSegment: 0, guides: [], selection: [1], box: null, car: createCar() };
      const derived = createDeriver()(/** @type {any} */ (state));
      const ctx = fakeContext();
      const frame = { width: 800, height: 600, t: (k) => k, carImage: /** @type {any} */ (image), changed: [0] };
      render(/** @type {any} */ (ctx), /** @type {any} */ (state), derived, frame);
      for (const call of ctx.calls)
        for (const arg of call.slice(1)) if (typeof arg === 'number') expect(Number.isFinite(arg), call[0]).toBe(true);
      for (const j of derived.joints())
        expect(Number.isFinite(j.angle) && Number.isFinite(j.x) && Number.isFinite(j.y)).toBe(true);
    },
  );
});

describe('the car picture', () => {
  it('is drawn only once loaded, rotated about its centre', () => {
    const doc = makeDoc(cases.collinear);
    const state = {
      doc,
      view: DEFAULT_VIEW,
      selected: -1,
      hoverSegment: -1,
      guides: [],
      selection: [],
      box: null,
      car: createCar({ size: 48 }),
    };
    const derived = createDeriver()(/** @type {any} */ (state));
    const frame = (img) => ({ width: 800, height: 600, t: (k) => k, carImage: img });
    const loading = fakeContext();
    render(/** @type {any} */ (loading), /** @type {any} */ (state), derived, frame({ complete: false, naturalWidth: 0 }));
    expect(loading.calls.some((c) => c[0] === 'drawImage')).toBe(false);
    const loaded = fakeContext();
    render(/** @type {any} */ (loaded), /** @type {any} */ (state), derived, frame(image));
    const draw = loaded.calls.find((c) => c[0] === 'drawImage');
    expect(draw?.slice(2)).toEqual([-24, -12, 48, 24]);
    expect(loaded.calls.find((c) => c[0] === 'rotate')?.[1]).toBeCloseTo(Math.PI / 4, 9);
    const hidden = fakeContext();
    render(
      /** @type {any} */ (hidden),
      /** @type {any} */ ({ ...state, view: { ...DEFAULT_VIEW, showCar: false } }),
      derived,
      frame(image),
    );
    expect(hidden.calls.some((c) => c[0] === 'drawImage')).toBe(false);
  });
});
