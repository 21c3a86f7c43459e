// Screenshot baselines: fixed 1280×720 viewport, deviceScaleFactor 1, the clock installed
// before navigation, threshold in playwright.config.js (0.2 per pixel, 0.5 % of pixels).
import { expect, nextFrame, openApp, test } from './fixtures.js';

/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
async function set(page, partial) {
  await page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);
  await nextFrame(page);
}

for (const tension of [0, 0.5, 1]) {
  test(`the example at τ = ${tension}`, async ({ page }) => {
    await openApp(page);
    await set(page, { tension });
    await expect(page).toHaveScreenshot(`example-tension-${tension}.png`);
  });
}

for (const grain of [5, 45]) {
  test(`the example at grain ${grain} with the sample points`, async ({ page }) => {
    await openApp(page);
    await set(page, { grain, view: { showSamples: true } });
    await expect(page.locator('#stage')).toHaveScreenshot(`example-grain-${grain}-samples.png`);
  });
}

test('the compare-tensions overlay', async ({ page }) => {
  await openApp(page);
  await set(page, { view: { compare: true } });
  await expect(page.locator('#stage')).toHaveScreenshot('compare-tensions.png');
});

test('the Chinese UI with every guide shown', async ({ page }) => {
  await openApp(page, '?lang=zh');
  await set(page, { view: { showTangents: true, showHandles: true, showPhantoms: true } });
  await expect(page).toHaveScreenshot('guides-zh.png');
});

test('Kochanek–Bartels with a corner at p₂, the other families compared while p₄ is dragged', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => {
    const c = /** @type {any} */ (window).cardinal;
    const points = c.getState().points.map((p, i) => (i === 2 ? { ...p, continuity: -1 } : p));
    c.setState({ curve: 'kochanek-bartels', points, view: { compareFamilies: true } });
  });
  await nextFrame(page);
  const p4 = await page.evaluate(() => {
    const c = /** @type {any} */ (window).cardinal;
    const r = document.getElementById('stage')?.getBoundingClientRect() ?? { left: 0, top: 0 };
    const s = c.toScreen(c.getState().points[4]);
    return { x: s.x + r.left, y: s.y + r.top };
  });
  await page.mouse.move(p4.x, p4.y);
  await page.mouse.down();
  await page.mouse.move(p4.x + 30, p4.y - 50, { steps: 4 });
  await nextFrame(page);
  await expect(page.locator('#stage')).toHaveScreenshot('compare-families-drag.png');
  await page.mouse.up();
});

test('the curvature comb, the joints that are not G¹ and the equal-u and equal-length ticks at τ = 1', async ({ page }) => {
  await openApp(page);
  await set(page, { tension: 1, view: { showComb: true, showParam: true } });
  await expect(page.locator('#stage')).toHaveScreenshot('comb-param-tension-1.png');
});

test('the curvature comb on a curved path: Kochanek–Bartels with a corner at p₂, its joint marked', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => {
    const c = /** @type {any} */ (window).cardinal;
    const points = c.getState().points.map((p, i) => (i === 2 ? { ...p, continuity: -1 } : p));
    c.setState({ curve: 'kochanek-bartels', points, view: { showComb: true, combScale: 1000 } });
  });
  await nextFrame(page);
  await expect(page.locator('#stage')).toHaveScreenshot('comb-kb-corner.png');
});
