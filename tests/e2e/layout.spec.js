import { expect, nextFrame, openApp, state, test } from './fixtures.js';

/** The stage's CSS size and its backing store. @param {import('@playwright/test').Page} page */
const stage = (page) =>
  page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    return { css: [c.clientWidth, c.clientHeight], store: [c.width, c.height], dpr: devicePixelRatio };
  });

/** Emulates the window's size and devicePixelRatio, as browser zoom or a phone rotating does. */
async function emulate(page, width, height, deviceScaleFactor = 1, mobile = false) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setDeviceMetricsOverride', { width, height, deviceScaleFactor, mobile });
  await page.waitForFunction(
    ([w, h]) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      // Both sides: going from 200 % back to 100 % leaves the store's height right by chance (800).
      return (
        window.innerWidth === w &&
        window.innerHeight === h &&
        c.width === Math.round(c.clientWidth * devicePixelRatio) &&
        c.height === Math.round(c.clientHeight * devicePixelRatio)
      );
    },
    [width, height],
  );
  await nextFrame(page);
  return cdp;
}

test.describe('the canvas follows its container', () => {
  test('it gets shorter and taller with the window, and an example fits what is visible', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openApp(page);
    expect(await stage(page)).toEqual({ css: [940, 800], store: [940, 800], dpr: 1 });
    await emulate(page, 1280, 450);
    expect(await stage(page)).toEqual({ css: [940, 450], store: [940, 450], dpr: 1 });
    await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('road'));
    for (const p of (await state(page)).points) {
      const s = await page.evaluate((q) => /** @type {any} */ (window).cardinal.toScreen(q), p);
      expect(s.x).toBeGreaterThanOrEqual(0);
      expect(s.x).toBeLessThanOrEqual(940);
      expect(s.y).toBeGreaterThanOrEqual(0);
      expect(s.y).toBeLessThanOrEqual(450);
    }
    await emulate(page, 1280, 900);
    expect((await stage(page)).css).toEqual([940, 900]);
  });

  test('browser zoom to 200 % and back to 100 % leaves the canvas the size of its box', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openApp(page);
    // At 200 % zoom the page has half the CSS px and twice the device pixels per CSS px.
    await emulate(page, 640, 400, 2);
    expect(await stage(page)).toEqual({ css: [640, 400], store: [1280, 800], dpr: 2 });
    await emulate(page, 1280, 800, 1);
    expect(await stage(page)).toEqual({ css: [940, 800], store: [940, 800], dpr: 1 });
  });

  test('a phone rotating to landscape and back', async ({ page }) => {
    await page.setViewportSize({ width: 390, height: 844 });
    await openApp(page);
    expect((await stage(page)).css).toEqual([390, 844]);
    await emulate(page, 844, 390, 3, true);
    // 844 px is wide enough for the panel beside the canvas (the drawer is for ≤ 720 px).
    expect(await stage(page)).toEqual({ css: [504, 390], store: [1512, 1170], dpr: 3 });
    await emulate(page, 390, 844, 3, true);
    expect((await stage(page)).css).toEqual([390, 844]);
  });
});

test('on a phone the panel is a bottom sheet: the curve stays in view and the Controls button covers nothing', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openApp(page);
  // The first-time hint sits below the Controls button, whole.
  const hint = await page.locator('#first-hint').boundingBox();
  const button = await page.locator('#panel-toggle').boundingBox();
  if (!hint || !button) throw new Error('missing boxes');
  expect(hint.y).toBeGreaterThanOrEqual(button.y + button.height);
  expect(await page.locator('#first-hint').evaluate((e) => e.scrollWidth <= e.clientWidth)).toBe(true);
  await page.click('#panel-toggle');
  await expect(page.locator('#ctl-tension')).toBeVisible();
  await page.waitForTimeout(300); // the sheet's slide-in transition runs on real time
  const sheet = await page.locator('#panel').boundingBox();
  const toggle = await page.locator('#panel-toggle').boundingBox();
  const lang = await page.locator('[data-action=lang]').boundingBox();
  if (!sheet || !toggle || !lang) throw new Error('missing boxes');
  expect(sheet.y).toBeGreaterThanOrEqual(844 * 0.45);
  const overlap =
    toggle.x < lang.x + lang.width &&
    lang.x < toggle.x + toggle.width &&
    toggle.y < lang.y + lang.height &&
    lang.y < toggle.y + toggle.height;
  expect(overlap).toBe(false);
  // The top of the example's curve is above the sheet.
  const top = Math.min(...(await state(page)).points.map((/** @type {{y: number}} */ p) => p.y));
  expect(top).toBeLessThan(sheet.y);
});
