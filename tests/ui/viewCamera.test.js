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

describe('reveal (pasted points, what an undo changed)', () => {
  const tools = { left: 250, top: 262, right: 390, bottom: 290 };
  /** A camera over a 400 × 300 canvas, with or without the view's buttons over it. */
  const over = (covers = () => [], points = far) => {
    const { store } = setup(points);
    const camera = createViewCamera({
      store,
      size: () => ({ width: 400, height: 300 }),
      derived: () => createDeriver()(store.getState()),
      covers,
    });
    return { store, camera };
  };

  it('leaves a view that shows the points alone, even with the rest of the path off screen', () => {
    const { store, camera } = over();
    store.actions.setCamera({ x: 0, y: 0, zoom: 3 });
    camera.reveal([
      { x: -20, y: -10 },
      { x: 20, y: 10 },
    ]);
    expect(store.getState().view.camera).toEqual({ x: 0, y: 0, zoom: 3 });
  });

  it('moves the view the least that brings them 40 px inside, at the zoom there is', () => {
    const { store, camera } = over();
    store.actions.setCamera({ x: 200, y: 150, zoom: 1 });
    // 30 px past the right edge: the view moves 70 px right (to 40 px inside), not to centre it.
    camera.reveal([{ x: 430, y: 150 }]);
    expect(store.getState().view.camera).toEqual({ x: 270, y: 150, zoom: 1 });
  });

  it('zooms out only as far as it must for points that do not fit, never in', () => {
    const { store, camera } = over();
    store.actions.setCamera({ x: 0, y: 0, zoom: 3 });
    camera.reveal([
      { x: 100, y: 0 },
      { x: 300, y: 50 },
    ]);
    const c = /** @type {any} */ (store.getState().view.camera);
    expect(c).toMatchObject({ x: 200, y: 25 });
    // 200 units across 400 − 2·40 px: 1.6×, between the 3× it was and the 1× a fit would take.
    expect(c.zoom).toBeCloseTo(320 / 200, 12);
  });

  it('counts a point under the view’s buttons as hidden, and one beside them as shown', () => {
    const { store, camera } = over(() => [tools]);
    store.actions.setCamera({ x: 200, y: 150, zoom: 1 });
    camera.reveal([{ x: 100, y: 280 }]);
    expect(store.getState().view.camera).toEqual({ x: 200, y: 150, zoom: 1 });
    camera.reveal([{ x: 300, y: 280 }]);
    // Brought above the buttons with Fit's room: 300 − (38 + 16) = 246 px down at most.
    const c = /** @type {any} */ (store.getState().view.camera);
    expect(camera.toScreen({ x: 300, y: 280 }).y).toBeCloseTo(246, 9);
    expect(c.x).toBe(200);
  });

  it('fitIfHidden counts the buttons too: a path reaching under them is fitted', () => {
    const reaching = [
      { x: 100, y: 100 },
      { x: 300, y: 280 },
    ];
    const { store, camera } = over(() => [tools], reaching);
    store.actions.setCamera({ x: 200, y: 150, zoom: 1 });
    camera.fitIfHidden();
    expect(store.getState().view.camera).not.toEqual({ x: 200, y: 150, zoom: 1 });
    expect(camera.toScreen({ x: 300, y: 280 }).y).toBeLessThanOrEqual(300 - 38 - 16 + 1e-9);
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
      camera: { current: () => ({ zoom: 1 }), panBy: (dx, dy) => pans.push([dx, dy]) },
      dragTo: (p) => drags.push(p),
    });
    scroll.begin(true);
    scroll.follow({ x: 140, y: 25 });
    // The point stops EDGE_INSET inside the edge: its handle whole on screen.
    expect(drags.at(-1)).toEqual({ x: 100 - EDGE_INSET, y: 25 });
    expect(frames).toHaveLength(1);
    frames.shift()?.(0);
    frames.shift()?.(16);
    // 48 px past the band EDGE_INSET inside the right edge: 12 px a frame, the world flowing left.
    expect(pans).toEqual([
      [-12, 0],
      [-12, 0],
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

describe('a cancelled drag', () => {
  it('moves the view back by what it scrolled alone: a zoom made meanwhile stays', () => {
    const { store, camera } = setup(inside);
    store.actions.setCamera({ x: 200, y: 150, zoom: 1 });
    /** @type {FrameRequestCallback[]} */
    const frames = [];
    const win = /** @type {any} */ ({
      requestAnimationFrame: (f) => frames.push(f),
      cancelAnimationFrame: () => frames.splice(0),
    });
    const scroll = createAutoScroll({ win, size: () => ({ width: 400, height: 300 }), camera, dragTo: () => {} });
    scroll.begin(true);
    scroll.follow({ x: 500, y: 150 });
    for (let i = 0; i < 5; i++) frames.shift()?.(i * 16);
    // 5 frames at 16 px, the view's centre 80 units right; then a zoom to 2× about the centre.
    expect(store.getState().view.camera).toEqual({ x: 280, y: 150, zoom: 1 });
    camera.zoomBy(2);
    scroll.stop();
    scroll.undo();
    expect(store.getState().view.camera).toEqual({ x: 200, y: 150, zoom: 2 });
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
      camera: { current: () => ({ zoom: 1 }), panBy: () => {} },
      dragTo: (p) => drags.push(p),
      covers: () => [tools],
    });
    scroll.begin(true);
    scroll.follow({ x: 500, y: 400 });
    expect(drags.at(-1)).toEqual({ x: 400 - EDGE_INSET, y: 262 - EDGE_INSET });
    scroll.follow({ x: 100, y: 400 });
    expect(drags.at(-1)).toEqual({ x: 100, y: 300 - EDGE_INSET });
    // Held off a control along the bottom, inside the canvas, the view scrolls as past an edge.
    const sheet = { left: 0, top: 150, right: 400, bottom: 300 };
    /** @type {FrameRequestCallback[]} */
    const frames = [];
    const pans = [];
    const under = createAutoScroll({
      win: /** @type {any} */ ({ requestAnimationFrame: (f) => frames.push(f), cancelAnimationFrame: () => {} }),
      size: () => size,
      camera: { current: () => ({ zoom: 1 }), panBy: (dx, dy) => pans.push([dx, dy]) },
      dragTo: (p) => drags.push(p),
      covers: () => [sheet],
    });
    under.begin(true);
    under.follow({ x: 200, y: 250 });
    expect(drags.at(-1)).toEqual({ x: 200, y: 150 - EDGE_INSET });
    frames.shift()?.(0);
    // 108 px into the sheet past where the point stops: the largest step, the world flowing up.
    expect(pans).toEqual([[0, -16]]);
    // A selection box's corner goes to the edge itself, under the buttons or not.
    scroll.begin(false);
    scroll.follow({ x: 500, y: 400 });
    expect(drags.at(-1)).toEqual({ x: 400, y: 300 });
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
