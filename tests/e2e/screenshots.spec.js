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
