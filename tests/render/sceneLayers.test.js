import { describe, expect, it } from 'vitest';
import { createSceneLayers } from '../../src/render/sceneLayers.js';
import { createCar } from '../../src/car/carState.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { fakeContext, named } from './fakeContext.js';

const points = [
  { x: 20, y: 150 },
  { x: 150, y: 60 },
  { x: 300, y: 200 },
  { x: 380, y: 100 },
];
const image = { complete: true, naturalWidth: 64, naturalHeight: 32 };

/** Two layers made by a factory that records them, a main canvas of 400 × 300 CSS px at DPR 2. */
function setup(view = {}) {
  /** @type {{ width: number, height: number, ctx: ReturnType<typeof fakeContext> }[]} */
  const made = [];
  const layers = createSceneLayers((width, height) => {
    const ctx = fakeContext();
    const canvas = { width, height, getContext: () => ctx };
    made.push({ width, height, ctx });
    return /** @type {any} */ (canvas);
  });
  const main = fakeContext({ canvas: { width: 800, height: 600 } });
  const doc = makeDoc(points);
  const base = {
    doc,
    view: { ...DEFAULT_VIEW, showNumbers: true, ...view },
    selected: -1,
    selection: [],
    hoverSegment: -1,
    guides: [],
    box: null,
    stroke: null,
    car: { ...createCar(), fraction: 0.2 },
  };
  const deriver = createDeriver();
  const frame = { width: 400, height: 300, t: (/** @type {string} */ k) => k, carImage: image };
  /** @param {object} state */
  const draw = (state) => {
    for (const c of [main, ...made.map((m) => m.ctx)]) c.calls.length = 0;
    const derived = deriver(/** @type {any} */ (state));
    layers.draw(/** @type {any} */ (main), /** @type {any} */ (state), derived, /** @type {any} */ (frame), {
      dpr: 2,
      lang: 'en',
    });
  };
  return { layers, made, main, base, draw };
}

/** The regions copied onto the main canvas: [sx, sy, w, h] of each drawImage of a layer. */
const copies = (/** @type {any} */ main) =>
  named(main.calls, 'drawImage')
    .filter((c) => c.length === 10)
    .map((c) => c.slice(2, 6));

describe('the scene layers of a playing car', () => {
  it('draw the picture once, then copy back only the boxes the car leaves and enters', () => {
    const { made, main, base, draw } = setup();
    draw(base);
    expect(made.map((m) => [m.width, m.height])).toEqual([[800, 600]]);
    const [below] = made;
    // the curve under the car, in the layer; the point numbers over it, on the canvas itself
    expect(named(below.ctx.calls, 'bezierCurveTo')).toHaveLength(3);
    expect(named(below.ctx.calls, 'fillText')).toHaveLength(0);
    expect(named(main.calls, 'fillText')).toHaveLength(4);
    expect(copies(main)).toEqual([[0, 0, 800, 600]]);
    // the car: the one picture drawn onto the main canvas
    expect(named(main.calls, 'drawImage').filter((c) => c[1] === image)).toHaveLength(1);

    draw({ ...base, car: { ...base.car, fraction: 0.25 } });
    // nothing drawn into the layer again (its state is read, for the words)
    expect(below.ctx.calls.filter((c) => c[0] !== 'getLineDash')).toHaveLength(0);
    // the words start from the state the picture under them left, as in render()
    const words = main.calls.findIndex((c) => c[0] === 'fillText');
    expect(main.calls.findIndex((c) => c[0] === 'set textBaseline')).toBeLessThan(words);
    expect(main.calls.findIndex((c) => c[0] === 'setLineDash')).toBeLessThan(words);
    const [region] = copies(main);
    const [, , w, h] = region;
    // two car boxes (a 40 × 20 px car at DPR 2: a circle of radius 45 device px), a few px apart
    expect(w).toBeGreaterThan(90);
    expect(w).toBeLessThan(300);
    expect(h).toBeLessThan(300);
    // drawn inside that box only: the car, then the words again
    const clip = named(main.calls, 'rect')[0];
    expect(clip.slice(1)).toEqual(region);
    expect(main.calls.findIndex((c) => c[0] === 'clip')).toBeLessThan(main.calls.findIndex((c) => c[1] === image));
    expect(named(main.calls, 'drawImage').filter((c) => c[1] === image)).toHaveLength(1);
    expect(named(main.calls, 'fillText')).toHaveLength(4);
  });

  it('copies back the box the car left when it jumps (a loop, a scrub) and when it leaves the canvas', () => {
    const { main, base, draw } = setup();
    draw(base);
    draw({ ...base, car: { ...base.car, fraction: 0.9 } });
    const [, , w] = copies(main)[0];
    // from near p₀ to near p₃: the box spans them both
    expect(w).toBeGreaterThan(500);
    draw({ ...base, car: { ...base.car, fraction: 0.9 }, view: { ...base.view, showCar: false } });
    // the view changed: everything again, and no car
    expect(copies(main)).toEqual([[0, 0, 800, 600]]);
    expect(named(main.calls, 'drawImage').filter((c) => c[1] === image)).toHaveLength(0);
  });

  it('draws the layer again when anything but the car changes, and nothing when nothing moves', () => {
    const { made, main, base, draw } = setup();
    draw(base);
    const [below] = made;
    draw({ ...base, car: { ...base.car } });
    expect(main.calls).toHaveLength(0);
    const moved = points.map((p, i) => (i === 1 ? { x: 160, y: 70 } : p));
    draw({ ...base, doc: makeDoc(moved) });
    expect(named(below.ctx.calls, 'bezierCurveTo')).toHaveLength(3);
    for (const change of [
      { hoverSegment: 1 },
      { selection: [2] },
      { stroke: new Float64Array([0, 0, 50, 50]) },
      { car: { ...base.car, mode: 'lab' } },
    ]) {
      draw({ ...base, doc: makeDoc(moved) });
      draw({ ...base, doc: makeDoc(moved), ...change });
      expect(below.ctx.calls.length).toBeGreaterThan(0);
    }
  });

  it('after forget(), lets the layer go and draws everything again on a new one', () => {
    const { layers, made, base, draw } = setup();
    draw(base);
    expect(made).toHaveLength(1);
    layers.forget();
    draw({ ...base, car: { ...base.car, fraction: 0.3 } });
    expect(made).toHaveLength(2);
    expect(named(made[1].ctx.calls, 'bezierCurveTo')).toHaveLength(3);
    // while it plays, the same layer serves every frame
    draw({ ...base, car: { ...base.car, fraction: 0.4 } });
    expect(made).toHaveLength(2);
  });
});
