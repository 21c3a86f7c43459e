import { test as base, expect } from '@playwright/test';

/**
 * The test fixture every browser test uses: it records console errors and page errors and
 * fails the test if there were any, and it installs Playwright's clock before navigation so
 * that time in the page only moves when a test says so.
 */
export const test = base.extend({
  errors: [
    async ({ page }, use) => {
      /** @type {string[]} */
      const errors = [];
      page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
      page.on('console', (m) => {
        if (m.type() === 'error') errors.push(`console: ${m.text()}`);
      });
      await use(errors);
      expect(errors, 'no console or page errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/**
 * Opens the app with a controlled clock and waits for its first frame.
 * @param {import('@playwright/test').Page} page
 * @param {string} [query] e.g. '?lang=zh'
 */
export async function openApp(page, query = '?lang=en') {
  // Time stands still from before the page loads, and moves only when a test runs it forward.
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto('/' + query);
  await page.waitForFunction(() => 'cardinal' in window);
  await nextFrame(page);
}

/** Lets the page draw the frame it has requested. @param {import('@playwright/test').Page} page */
export async function nextFrame(page) {
  await page.clock.runFor(50);
}

/** @param {import('@playwright/test').Page} page */
export const state = (page) => page.evaluate(() => /** @type {any} */ (window).cardinal.getState());

/**
 * Page coordinates of a point of the path (world units), through the camera.
 * @param {import('@playwright/test').Page} page @param {{x: number, y: number}} p
 */
export async function toPage(page, p) {
  return page.evaluate((world) => {
    const { x, y } = /** @type {any} */ (window).cardinal.toScreen(world);
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const r = c.getBoundingClientRect();
    return { x: r.left + (x * r.width) / c.clientWidth, y: r.top + (y * r.height) / c.clientHeight };
  }, p);
}

/**
 * How many pixels of the stage show the curve's blue: a check that the example was drawn.
 * @param {import('@playwright/test').Page} page
 */
export function curvePixels(page) {
  return page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const data = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(0, 0, c.width, c.height).data;
    let blue = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 2] > 150 && data[i] < 80) blue++;
    return blue;
  });
}

/**
 * A point of the page's curve (world units), computed in the page by the app's own modules.
 * @param {import('@playwright/test').Page} page @param {number} segment @param {number} u ∈ [0, 1]
 */
export function pointOnCurve(page, segment, u) {
  return page.evaluate(
    async ([k, t]) => {
      const { createDeriver } = await import('/src/state/derive.js');
      const { makeDoc } = await import('/src/state/document.js');
      const { pointOnSegment } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const d = createDeriver()(
        /** @type {any} */ ({ doc: makeDoc(s.points), view: { compare: false }, selected: -1, hoverSegment: -1 }),
      );
      return pointOnSegment(d.spline.coeffs, k, t);
    },
    [segment, u],
  );
}
