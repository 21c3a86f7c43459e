import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { identityCamera, toScreen, ZOOM } from '../../src/view/camera.js';
import { formatGridLabel, gridLevels, gridLines, gridStep } from '../../src/view/grid.js';

const zoomArb = fc.double({ min: ZOOM.min, max: ZOOM.max, noNaN: true });
const coord = fc.double({ min: -1e6, max: 1e6, noNaN: true });
const cameraArb = fc.record({ x: coord, y: coord, zoom: zoomArb });
const sizeArb = fc.record({
  width: fc.double({ min: 1, max: 4000, noNaN: true }),
  height: fc.double({ min: 1, max: 4000, noNaN: true }),
});

/** Whether v is a member of the 1-2-5 sequence (m · 10^e, m ∈ {1, 2, 5}). @param {number} v */
function isOneTwoFive(v) {
  const e = Math.floor(Math.log10(v) + 1e-9);
  const m = v / 10 ** e;
  return [1, 2, 5].some((k) => Math.abs(m - k) < 1e-9);
}

/** The 1-2-5 member just below v. @param {number} v */
function previousOneTwoFive(v) {
  const e = Math.floor(Math.log10(v) + 1e-9);
  const m = Math.round(v / 10 ** e);
  return m === 1 ? 0.5 * 10 ** e : m === 2 ? 10 ** e : 2 * 10 ** e;
}

describe('gridStep', () => {
  it.each([
    [1, 20], // 16 world units wanted → 20 (20 px)
    [0.05, 500], // 320 → 500 (25 px)
    [50, 0.5], // 0.32 → 0.5 (25 px)
    [3, 10], // 5.33 → 10 (30 px)
    [2, 10], // 8 → 10 (20 px)
    [1.6, 10], // exactly 16 px: the target itself is kept
    [0.5, 50], // 32 → 50 (25 px)
    [10, 2], // 1.6 → 2 (20 px)
    [0.1, 200], // 160 → 200 (20 px)
  ])('at zoom %s is %s', (zoom, step) => {
    expect(gridStep(zoom)).toBe(step);
  });

  it('keeps the on-screen spacing within [8, 80] px (in fact [16, 40)) over the whole zoom range', () => {
    fc.assert(
      fc.property(zoomArb, (zoom) => {
        const step = gridStep(zoom);
        expect(isOneTwoFive(step)).toBe(true);
        const px = step * zoom;
        expect(px).toBeGreaterThanOrEqual(8);
        expect(px).toBeLessThanOrEqual(80);
        expect(px).toBeGreaterThanOrEqual(16);
        expect(px).toBeLessThan(40);
        // The smallest such: the member below is under the 16 px target.
        expect(previousOneTwoFive(step) * zoom).toBeLessThan(16);
      }),
      { numRuns: 2000 },
    );
  });

  it('honours a custom band [minPx, maxPx] whenever maxPx ≥ 2.5·minPx', () => {
    const band = fc
      .tuple(fc.double({ min: 1, max: 100, noNaN: true }), fc.double({ min: 2.5, max: 20, noNaN: true }))
      .map(([min, ratio]) => [min, min * ratio]);
    fc.assert(
      fc.property(zoomArb, band, (zoom, [minPx, maxPx]) => {
        const px = gridStep(zoom, minPx, maxPx) * zoom;
        expect(px).toBeGreaterThanOrEqual(minPx);
        expect(px).toBeLessThanOrEqual(maxPx);
      }),
    );
  });

  it('clamps the zoom as the camera does and never returns NaN', () => {
    expect(gridStep(1000)).toBe(gridStep(50));
    expect(gridStep(0)).toBe(gridStep(0.05));
    expect(gridStep(-3)).toBe(gridStep(0.05));
    expect(gridStep(NaN)).toBe(gridStep(1));
    expect(gridStep(Infinity)).toBe(gridStep(50));
    expect(gridStep(1, NaN, 80)).toBe(20);
  });
});

describe('gridLevels', () => {
  it.each([
    [1, 20, 100, 5],
    [3, 10, 50, 5],
    [50, 0.5, 5, 10],
    [0.05, 500, 5000, 10],
    [2, 10, 50, 5],
    [0.5, 50, 500, 10],
  ])('at zoom %s: minor %s, major %s, every %s', (zoom, minor, major, every) => {
    expect(gridLevels(zoom)).toEqual({ minor, major, every });
  });

  it('has minor = gridStep, and a round major that is a whole multiple of it, ≥ 5×', () => {
    fc.assert(
      fc.property(zoomArb, (zoom) => {
        const { minor, major, every } = gridLevels(zoom);
        expect(minor).toBe(gridStep(zoom));
        expect(isOneTwoFive(major)).toBe(true);
        expect(major / minor).toBeCloseTo(every, 9);
        expect(every === 5 || every === 10).toBe(true);
      }),
    );
  });
});

describe('gridLines', () => {
  it('lists the lines of a known camera, both edges included', () => {
    const size = { width: 100, height: 50 };
    const lines = gridLines(identityCamera(size), size, 20);
    expect([...lines.xs]).toEqual([0, 20, 40, 60, 80, 100]);
    expect([...lines.ys]).toEqual([0, 20, 40]);
    expect(lines.kx).toBe(0);
    expect(lines.ky).toBe(0);

    // The left edge at x = -5 makes k start at Math.ceil(-0.25) = -0; the line is 0, not -0.
    const shifted = gridLines({ x: 45, y: 20, zoom: 1 }, size, 20);
    expect([...shifted.xs]).toEqual([0, 20, 40, 60, 80]);
    expect(Object.is(shifted.xs[0], 0)).toBe(true);
    expect(Object.is(shifted.kx, 0)).toBe(true);

    const zoomed = gridLines({ x: 0, y: 0, zoom: 2 }, { width: 200, height: 100 }, 10);
    expect([...zoomed.xs]).toEqual([-50, -40, -30, -20, -10, 0, 10, 20, 30, 40, 50]);
    expect([...zoomed.ys]).toEqual([-20, -10, 0, 10, 20]);
    expect(zoomed.kx).toBe(-5);
    expect(zoomed.ky).toBe(-2);

    const off = gridLines({ x: 7, y: -3, zoom: 0.5 }, { width: 390, height: 844 }, 100);
    // World x ∈ [-383, 397], y ∈ [-847, 841].
    expect([...off.xs]).toEqual([-300, -200, -100, 0, 100, 200, 300]);
    expect([...off.ys]).toEqual([-800, -700, -600, -500, -400, -300, -200, -100, 0, 100, 200, 300, 400, 500, 600, 700, 800]);
  });

  it('computes each line as k·step, not as a running sum', () => {
    const size = { width: 1000, height: 10 };
    const lines = gridLines({ x: 0, y: 0, zoom: 100 }, size, 0.1);
    expect(lines.kx).toBe(-50);
    expect(lines.xs.length).toBe(101);
    // Adding 0.1 eighty times to -5 gives 3.0000000000000004; the line at k = 30 is 30 * 0.1 = 3.
    lines.xs.forEach((v, i) => expect(v).toBe((lines.kx + i) * 0.1 + 0));
    expect(lines.xs[80]).toBe(3);
  });

  it('lists exactly the lines on the canvas, ascending, each k·step, never -0, at most size/8 + 2', () => {
    fc.assert(
      fc.property(cameraArb, sizeArb, (camera, size) => {
        const step = gridStep(camera.zoom);
        const { xs, ys, kx, ky } = gridLines(camera, size, step);
        for (const [values, k0, extent, axis] of /** @type {const} */ ([
          [xs, kx, size.width, 'x'],
          [ys, ky, size.height, 'y'],
        ])) {
          expect(values.length).toBeLessThanOrEqual(extent / 8 + 2);
          const at = (/** @type {number} */ v) => toScreen(camera, size, { x: v, y: v })[axis];
          values.forEach((v, i) => {
            expect(v).toBe((k0 + i) * step + 0);
            expect(Object.is(v, -0)).toBe(false);
            expect(at(v)).toBeGreaterThanOrEqual(0);
            expect(at(v)).toBeLessThanOrEqual(extent);
          });
          // Complete: the neighbours just outside the list are off the canvas.
          if (values.length > 0) {
            expect(at((k0 - 1) * step)).toBeLessThan(0);
            expect(at((k0 + values.length) * step)).toBeGreaterThan(extent);
          } else {
            // No line at all: the canvas is narrower than one spacing, between two lines.
            expect(extent).toBeLessThan(step * camera.zoom);
          }
        }
      }),
      { numRuns: 300 },
    );
  });

  it('draws nothing rather than a wash or millions of lines for a too fine step or a bad input', () => {
    const size = { width: 800, height: 600 };
    const camera = { x: 0, y: 0, zoom: 1 };
    expect(gridLines(camera, size, 7.9).xs.length).toBe(0);
    expect(gridLines(camera, size, 8).xs.length).toBe(101);
    expect(gridLines(camera, size, 1e-9).xs.length).toBe(0);
    for (const step of [0, -10, NaN, Infinity]) expect(gridLines(camera, size, step).xs.length).toBe(0);
    expect(gridLines({ x: NaN, y: 0, zoom: 1 }, size, 20).xs.length).toBe(0);
    expect(gridLines({ x: 0, y: 0, zoom: 0 }, size, 20).ys.length).toBe(0);
    expect(gridLines(camera, { width: 0, height: 600 }, 20).xs.length).toBe(0);
    // Beyond 2^53 the lines cannot be told apart: no grid rather than a wrong one.
    expect(gridLines({ x: 1e20, y: 0, zoom: 1 }, size, 20).xs.length).toBe(0);
  });
});

describe('formatGridLabel', () => {
  it.each([
    [1.5, 0.5, '1.5'],
    [1, 0.5, '1'],
    [0.4, 0.2, '0.4'],
    [30, 10, '30'],
    [3 * 0.1, 0.1, '0.3'],
    [0.1 + 0.2, 0.1, '0.3'],
    [3 * 0.05, 0.05, '0.15'],
    [-0, 1, '0'],
    [-1e-17, 0.1, '0'],
    [-0.4, 0.2, '-0.4'],
    [-2500, 500, '-2500'],
    [0, 0.5, '0'],
    [12.25, 0.25, '12.25'],
    [1e6, 5000, '1000000'],
    [NaN, 1, ''],
    [Infinity, 1, ''],
  ])('%s at step %s is "%s"', (value, step, text) => {
    expect(formatGridLabel(value, step)).toBe(text);
  });

  it('reads back as k·step and is short, for every line of every zoom', () => {
    fc.assert(
      fc.property(zoomArb, fc.integer({ min: -100000, max: 100000 }), (zoom, k) => {
        const step = gridStep(zoom);
        const text = formatGridLabel(k * step, step);
        expect(text).not.toBe('-0');
        expect(text).toMatch(/^-?\d+(\.\d)?$/);
        expect(Number(text)).toBeCloseTo(k * step, 9);
      }),
    );
  });
});
