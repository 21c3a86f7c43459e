import { describe, expect, it } from 'vitest';
import { createDeriver } from '../../src/state/derive.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { clampToCanvas, createAutoScroll, EDGE_INSET, offButtons, overshoot } from '../../src/ui/autoScroll.js';
import { coveredEdges } from '../../src/ui/coveredEdges.js';
import { createViewCamera } from '../../src/ui/viewCamera.js';
import { formatZoom } from '../../src/ui/viewTools.js';

const setup = (points, size = { width: 400, height: 300 }) => {
  const store = createStore({ doc: makeDoc(points) });
  const deriver = createDeriver();
  const camera = createViewCamera({ store, size: () => size, derived: () => deriver(store.getState()) });
  return { store, camera, size };
};
const inside = [
  { x: 50, y: 50 },
  { x: 200, y: 120 },
  { x: 350, y: 250 },
];
const far = [
  { x: -500, y: 50 },
  { x: 2000, y: 900 },
];

describe('the first view', () => {
  it('is world = canvas px when the path is on it', () => {
    const { store, camera } = setup(inside);
    camera.start(null);
    expect(store.getState().view.camera).toEqual({ x: 200, y: 150, zoom: 1 });
  });

  it('fits a path that would not be whole, never above 1×', () => {
    const { store, camera, size } = setup(far);
    camera.start(null);
    const c = /** @type {any} */ (store.getState().view.camera);
    expect(c.zoom).toBeLessThan(0.2);
    for (const p of far) {
      const s = camera.toScreen(p);
      expect(s.x).toBeGreaterThanOrEqual(0);
      expect(s.x).toBeLessThanOrEqual(size.width);
      expect(s.y).toBeGreaterThanOrEqual(0);
      expect(s.y).toBeLessThanOrEqual(size.height);
    }
  });

  it('keeps a saved camera on the window size it was saved on, even with the path partly off it', () => {
    const { store, camera } = setup(far);
    store.actions.setCamera({ x: 0, y: 0, zoom: 3 });
    camera.start({ width: 400, height: 300 });
    expect(store.getState().view.camera).toEqual({ x: 0, y: 0, zoom: 3 });
    camera.start({ width: 1920, height: 1080 });
    expect(/** @type {any} */ (store.getState().view.camera).zoom).toBeLessThan(0.2);
  });

  it('zooms about the centre and back to exactly 1×', () => {
    const { store, camera } = setup(inside);
    camera.start(null);
    camera.zoomBy(1.25);
    camera.zoomBy(1.25);
    camera.resetZoom();
    expect(store.getState().view.camera).toEqual({ x: 200, y: 150, zoom: 1 });
    for (const z of [49, 0.07, 3.3]) {
      store.actions.setCamera({ x: 10, y: 20, zoom: z });
      camera.resetZoom();
      expect(/** @type {any} */ (store.getState().view.camera).zoom).toBe(1);
    }
  });
});

describe('reveal (pasted points)', () => {
  it('leaves a view that shows the box alone, even with the rest of the path off screen', () => {
    const { store, camera } = setup(far);
    store.actions.setCamera({ x: 0, y: 0, zoom: 3 });
    camera.reveal({ minX: -20, minY: -10, maxX: 20, maxY: 10 });
    expect(store.getState().view.camera).toEqual({ x: 0, y: 0, zoom: 3 });
  });

  it('centres a box that does not show and zooms out only as far as it must, never in', () => {
    const { store, camera, size } = setup(far);
    store.actions.setCamera({ x: 0, y: 0, zoom: 3 });
    const box = { minX: 100, minY: 0, maxX: 300, maxY: 50 };
    camera.reveal(box);
    const c = /** @type {any} */ (store.getState().view.camera);
    expect(c).toMatchObject({ x: 200, y: 25 });
    // 200 units across 400 − 2·40 px: 1.6×, between the 3× it was and the 1× a fit would take.
    expect(c.zoom).toBeCloseTo((size.width - 80) / 200, 12);
    store.actions.setCamera({ x: 0, y: 0, zoom: 0.5 });
    camera.reveal({ minX: 900, minY: 0, maxX: 910, maxY: 5 });
    expect(store.getState().view.camera).toEqual({ x: 905, y: 2.5, zoom: 0.5 });
  });
});

describe('auto-scroll', () => {
  const size = { width: 100, height: 50 };
  it('measures how far past each edge a point is, and clamps it onto the canvas', () => {
    expect(overshoot({ x: 50, y: 25 }, size)).toEqual({ dx: 0, dy: 0 });
    expect(overshoot({ x: -7, y: 60 }, size)).toEqual({ dx: -7, dy: 10 });
    expect(overshoot({ x: 130, y: -1 }, size)).toEqual({ dx: 30, dy: -1 });
    expect(clampToCanvas({ x: 130, y: -1 }, size)).toEqual({ x: 100, y: 0 });
    expect(clampToCanvas({ x: 20, y: 30 }, size)).toEqual({ x: 20, y: 30 });
  });

  it('scrolls while the pointer stays out, against its direction, and stops when it comes back or the drag ends', () => {
    /** @type {FrameRequestCallback[]} */
    const frames = [];
    const pans = [];
    const drags = [];
    const scroll = createAutoScroll({
      win: /** @type {any} */ ({ requestAnimationFrame: (f) => frames.push(f), cancelAnimationFrame: () => frames.splice(0) }),
      size: () => size,
      pan: (dx, dy) => pans.push([dx, dy]),
      dragTo: (p) => drags.push(p),
    });
    scroll.follow({ x: 140, y: 25 });
    // The point stops EDGE_INSET inside the edge: its handle whole on screen.
    expect(drags.at(-1)).toEqual({ x: 100 - EDGE_INSET, y: 25 });
    expect(frames).toHaveLength(1);
    frames.shift()?.(0);
    frames.shift()?.(16);
    // 40 px past the right edge: 10 px a frame, the world flowing left.
    expect(pans).toEqual([
      [-10, 0],
      [-10, 0],
    ]);
    scroll.follow({ x: 50, y: 25 });
    frames.shift()?.(32);
    expect(pans).toHaveLength(2);
    expect(frames).toHaveLength(0);
    scroll.follow({ x: -500, y: 25 });
    frames.shift()?.(48);
    expect(pans.at(-1)).toEqual([16, 0]);
    scroll.stop();
    expect(frames).toHaveLength(0);
  });
});

describe('the buttons over the canvas', () => {
  const size = { width: 400, height: 300 };
  // The view's buttons, bottom right; a bar at the top.
  const tools = { left: 250, top: 262, right: 390, bottom: 290 };
  const bar = { left: 0, top: 0, right: 400, bottom: 30 };

  it('cover the edge they lie along, for Fit', () => {
    expect(coveredEdges([tools], size)).toEqual({ top: 0, right: 0, bottom: 38, left: 0 });
    expect(coveredEdges([tools, bar], size)).toEqual({ top: 30, right: 0, bottom: 38, left: 0 });
    expect(coveredEdges([], size)).toEqual({ top: 0, right: 0, bottom: 0, left: 0 });
  });

  it('push a point under them (or within EDGE_INSET) above them, or below a bar at the top', () => {
    expect(offButtons({ x: 300, y: 280 }, [tools], size)).toEqual({ x: 300, y: 262 - EDGE_INSET });
    expect(offButtons({ x: 245, y: 258 }, [tools], size)).toEqual({ x: 245, y: 262 - EDGE_INSET });
    expect(offButtons({ x: 200, y: 280 }, [tools], size)).toEqual({ x: 200, y: 280 });
    expect(offButtons({ x: 100, y: 10 }, [bar], size)).toEqual({ x: 100, y: 30 + EDGE_INSET });
  });

  it('keep a point dragged past the bottom-right corner off the buttons while the view scrolls', () => {
    const drags = [];
    const scroll = createAutoScroll({
      win: /** @type {any} */ ({ requestAnimationFrame: () => 1, cancelAnimationFrame: () => {} }),
      size: () => size,
      pan: () => {},
      dragTo: (p) => drags.push(p),
      covers: () => [tools],
    });
    scroll.begin();
    scroll.follow({ x: 500, y: 400 });
    expect(drags.at(-1)).toEqual({ x: 400 - EDGE_INSET, y: 262 - EDGE_INSET });
    scroll.follow({ x: 100, y: 400 });
    expect(drags.at(-1)).toEqual({ x: 100, y: 300 - EDGE_INSET });
  });

  it('keep Fit clear of them: the path sits above the buttons, centred in the room left', () => {
    // Taller than wide: the fit is set by the height, and reaches the bottom margin.
    const tall = [
      { x: 0, y: 0 },
      { x: 10, y: 1000 },
    ];
    const { store, camera } = setup(tall);
    const covering = createViewCamera({
      store,
      size: () => ({ width: 400, height: 300 }),
      derived: () => createDeriver()(store.getState()),
      covers: () => [tools],
    });
    covering.fit();
    const lowest = Math.max(...tall.map((p) => covering.toScreen(p).y));
    // Above the buttons by at least 16 px, where without them it went 40 px from the bottom.
    expect(lowest).toBeCloseTo(262 - 16, 9);
    expect(covering.toScreen(tall[0]).y).toBeCloseTo(40, 9);
    camera.fit();
    expect(Math.max(...tall.map((p) => camera.toScreen(p).y))).toBeCloseTo(300 - 40, 9);
  });
});

describe('the zoom as a percentage', () => {
  it.each([
    [1, '100'],
    [2.718281828, '272'],
    [0.1, '10'],
    [0.05, '5.0'],
    [0.0625, '6.3'],
    [50, '5000'],
  ])('%d is %s %', (zoom, text) => {
    expect(formatZoom(zoom)).toBe(text);
  });
});
