import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  fitCamera,
  growBounds,
  identityCamera,
  panBy,
  panToShow,
  pointBounds,
  showsWhole,
  toScreen,
  toWorld,
  visibleWorld,
  ZOOM,
  zoomAbout,
} from '../../src/view/camera.js';

const size = { width: 390, height: 844 };
const coord = fc.double({ min: -1e6, max: 1e6, noNaN: true });
const cameraArb = fc.record({ x: coord, y: coord, zoom: fc.double({ min: ZOOM.min, max: ZOOM.max, noNaN: true }) });
const screenArb = fc.record({ x: fc.double({ min: 0, max: 390, noNaN: true }), y: fc.double({ min: 0, max: 844, noNaN: true }) });

describe('camera', () => {
  it('is the identity at first: world = CSS px of the canvas', () => {
    const c = identityCamera(size);
    expect(toScreen(c, size, { x: 12.5, y: 700 })).toEqual({ x: 12.5, y: 700 });
    expect(toWorld(c, size, { x: 0, y: 0 })).toEqual({ x: 0, y: 0 });
  });

  it('round-trips world → screen → world within 1e-9 (relative to the coordinates)', () => {
    fc.assert(
      fc.property(cameraArb, fc.record({ x: coord, y: coord }), (c, p) => {
        const back = toWorld(c, size, toScreen(c, size, p));
        const scale = 1 + Math.abs(p.x) + Math.abs(c.x) + Math.abs(p.y) + Math.abs(c.y);
        expect(Math.abs(back.x - p.x) / scale).toBeLessThan(1e-9);
        expect(Math.abs(back.y - p.y) / scale).toBeLessThan(1e-9);
      }),
    );
  });

  it('round-trips within 1e-9 units, and zooms about a point within 1e-9 px, over a drawing’s range', () => {
    // Coordinates a drawing has (±10 000 units, the camera anywhere over them): absolute bounds.
    const near = fc.double({ min: -1e4, max: 1e4, noNaN: true });
    const zoom = fc.double({ min: ZOOM.min, max: ZOOM.max, noNaN: true });
    const camera = fc.record({ x: near, y: near, zoom });
    fc.assert(
      fc.property(camera, fc.record({ x: near, y: near }), (c, p) => {
        const back = toWorld(c, size, toScreen(c, size, p));
        expect(Math.abs(back.x - p.x)).toBeLessThan(1e-9);
        expect(Math.abs(back.y - p.y)).toBeLessThan(1e-9);
      }),
    );
    fc.assert(
      fc.property(camera, screenArb, fc.double({ min: 0.05, max: 20, noNaN: true }), (c, at, factor) => {
        const s = toScreen(zoomAbout(c, size, at, factor), size, toWorld(c, size, at));
        expect(Math.abs(s.x - at.x)).toBeLessThan(1e-9);
        expect(Math.abs(s.y - at.y)).toBeLessThan(1e-9);
      }),
    );
  });

  it('zooms about a point: the world point under it stays under it, and the zoom stays in range', () => {
    fc.assert(
      fc.property(cameraArb, screenArb, fc.double({ min: 0.01, max: 100, noNaN: true }), (c, at, factor) => {
        const before = toWorld(c, size, at);
        const next = zoomAbout(c, size, at, factor);
        expect(next.zoom).toBeGreaterThanOrEqual(ZOOM.min);
        expect(next.zoom).toBeLessThanOrEqual(ZOOM.max);
        const s = toScreen(next, size, before);
        expect(Math.abs(s.x - at.x)).toBeLessThan(1e-6 * (1 + Math.abs(before.x) * next.zoom));
        expect(Math.abs(s.y - at.y)).toBeLessThan(1e-6 * (1 + Math.abs(before.y) * next.zoom));
      }),
    );
    const c = zoomAbout(identityCamera(size), size, { x: 100, y: 100 }, 2);
    expect(c.zoom).toBe(2);
    expect(toScreen(c, size, { x: 100, y: 100 })).toEqual({ x: 100, y: 100 });
    expect(zoomAbout(c, size, { x: 0, y: 0 }, 1e9).zoom).toBe(50);
  });

  it('pans with the pointer: a world point moves by the drag on screen', () => {
    const c = { x: 10, y: 20, zoom: 4 };
    const p = { x: 33, y: -7 };
    const a = toScreen(c, size, p);
    const b = toScreen(panBy(c, 12, -30), size, p);
    expect(b.x - a.x).toBeCloseTo(12, 9);
    expect(b.y - a.y).toBeCloseTo(-30, 9);
  });

  it('fits a path made on a 1920 × 1080 screen onto a phone, whole, with its margin', () => {
    const points = [
      { x: 60, y: 900 },
      { x: 1860, y: 80 },
      { x: 900, y: 500 },
    ];
    const bounds = pointBounds(points);
    if (!bounds) throw new Error('no bounds');
    expect(showsWhole(identityCamera(size), size, bounds)).toBe(false);
    const fit = fitCamera(bounds, size, 40);
    expect(showsWhole(fit, size, bounds, 39.999)).toBe(true);
    expect(fit.zoom).toBeCloseTo((390 - 80) / 1800, 12);
    // A single point is centred, not magnified.
    expect(fitCamera({ minX: 5, minY: 5, maxX: 5, maxY: 5 }, size)).toEqual({ x: 5, y: 5, zoom: 1 });
    expect(pointBounds([])).toBeNull();
  });
});

describe('bounds and the visible world', () => {
  it('grows a box by a flat array of points, and keeps it when there are none', () => {
    expect(growBounds(null, new Float64Array(0))).toBeNull();
    const box = growBounds(null, [3, 4, -1, 10, 2, -5]);
    expect(box).toEqual({ minX: -1, minY: -5, maxX: 3, maxY: 10 });
    expect(growBounds(box, [100, 0])).toEqual({ minX: -1, minY: -5, maxX: 100, maxY: 10 });
    expect(growBounds(box, [])).toBe(box);
  });

  it('fits between margins of their own per side, centred in the room they leave', () => {
    const margin = { top: 10, right: 20, bottom: 90, left: 40 };
    fc.assert(
      fc.property(
        coord,
        coord,
        fc.double({ min: 1, max: 5000, noNaN: true }),
        fc.double({ min: 1, max: 5000, noNaN: true }),
        (x, y, w, h) => {
          const bounds = { minX: x, minY: y, maxX: x + w, maxY: y + h };
          const c = fitCamera(bounds, size, margin, ZOOM.max);
          const a = toScreen(c, size, { x: bounds.minX, y: bounds.minY });
          const b = toScreen(c, size, { x: bounds.maxX, y: bounds.maxY });
          const tol = 1e-9 * (1 + Math.abs(x) + Math.abs(y)) * c.zoom + 1e-9;
          expect(showsWhole(c, size, bounds, { top: 9.99, right: 19.99, bottom: 89.99, left: 39.99 })).toBe(true);
          // The box touches the room's sides on the axis that sets the zoom, and is centred in it.
          expect(Math.abs(a.x - margin.left - (size.width - margin.right - b.x))).toBeLessThan(tol);
          expect(Math.abs(a.y - margin.top - (size.height - margin.bottom - b.y))).toBeLessThan(tol);
          const full = Math.min(a.x - margin.left, a.y - margin.top);
          if (c.zoom < ZOOM.max && c.zoom > ZOOM.min) expect(Math.abs(full)).toBeLessThan(tol);
        },
      ),
    );
    expect(showsWhole(identityCamera(size), size, { minX: 50, minY: 10, maxX: 90, maxY: 800 }, { ...margin, bottom: 30 })).toBe(
      true,
    );
    expect(showsWhole(identityCamera(size), size, { minX: 50, minY: 10, maxX: 90, maxY: 800 }, margin)).toBe(false);
  });

  it('pans the least that brings a box inside the room, and centres one larger than the room', () => {
    const c = identityCamera(size);
    const inside = { minX: 50, minY: 50, maxX: 100, maxY: 100 };
    expect(panToShow(c, size, inside, 40)).toBe(c);
    // 20 past the right edge and 10 above the top: moved to 40 px inside on both.
    const out = panToShow(c, size, { minX: 380, minY: -10, maxX: 410, maxY: 20 }, 40);
    expect(toScreen(out, size, { x: 410, y: -10 })).toEqual({ x: 390 - 40, y: 40 });
    expect(out.zoom).toBe(1);
    const wide = panToShow(c, size, { minX: 0, minY: 100, maxX: 1000, maxY: 120 }, 40);
    expect(toScreen(wide, size, { x: 500, y: 100 }).x).toBeCloseTo(195, 9);
    expect(wide.y).toBe(c.y);
  });

  it('the visible world maps back onto the canvas corners', () => {
    fc.assert(
      fc.property(cameraArb, (c) => {
        const r = visibleWorld(c, size);
        const a = toScreen(c, size, { x: r.x, y: r.y });
        const b = toScreen(c, size, { x: r.x + r.width, y: r.y + r.height });
        const tol = 1e-6 * (1 + Math.abs(c.x) + Math.abs(c.y)) * c.zoom;
        expect(Math.abs(a.x) + Math.abs(a.y)).toBeLessThan(tol);
        expect(Math.abs(b.x - size.width) + Math.abs(b.y - size.height)).toBeLessThan(tol);
      }),
    );
    expect(visibleWorld({ x: 100, y: 50, zoom: 2 }, { width: 200, height: 100 })).toEqual({
      x: 50,
      y: 25,
      width: 100,
      height: 50,
    });
  });
});
