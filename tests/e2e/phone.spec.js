import { expect, nextFrame, openApp, state, test } from './fixtures.js';

// Small screens: a path shared from a 1920 × 1080 window opens whole on a phone, the closed
// drawer covers none of it, pinch and two-finger pan work, and every control can be reached.

const WIDE = [
  { x: 120, y: 140 },
  { x: 700, y: 980 },
  { x: 1250, y: 90 },
  { x: 1820, y: 900 },
];

/** A share link made in a 1920 × 1080 window. @param {import('@playwright/test').Browser} browser */
async function wideLink(browser) {
  const context = await browser.newContext({ viewport: { width: 1920, height: 1080 } });
  const page = await context.newPage();
  await openApp(page);
  const link = await page.evaluate((points) => {
    const c = /** @type {any} */ (window).cardinal;
    c.setState({ points });
    return c.shareLink();
  }, WIDE);
  await context.close();
  return new URL(link).hash;
}

/**
 * The controls matching `selector` (shown ones) that lie off the screen or under something else
 * at their centre, each scrolled into view first when `scroll`.
 * @param {import('@playwright/test').Page} page @param {string} selector @param {boolean} scroll
 * @returns {Promise<string[]>} a name for each one out of reach
 */
const unreachable = (page, selector, scroll) =>
  page.evaluate(
    ([sel, scrollFirst]) => {
      const out = [];
      for (const el of document.querySelectorAll(String(sel))) {
        const h = /** @type {HTMLElement} */ (el);
        if (h.closest('[hidden]') || (h.closest('details:not([open])') && h.tagName !== 'SUMMARY')) continue;
        if (scrollFirst) h.scrollIntoView({ block: 'center' });
        const r = h.getBoundingClientRect();
        if (r.width === 0 && r.height === 0) continue;
        const name = `${h.tagName}#${h.id || h.getAttribute('data-action') || h.getAttribute('data-key') || h.textContent?.slice(0, 20)}`;
        if (r.left < 0 || r.right > window.innerWidth + 0.5 || r.top < 0 || r.bottom > window.innerHeight + 0.5) {
          out.push(`${name} off screen`);
          continue;
        }
        const hit = document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2);
        // A control's own label counts as the control: a tap there reaches it.
        const label = hit?.closest('label');
        const own = label && (label.control === h || label.contains(h));
        if (!hit || !(h.contains(hit) || own)) out.push(`${name} under ${hit?.tagName}.${hit?.className}`);
      }
      return out;
    },
    [selector, scroll],
  );

for (const phone of [
  { width: 390, height: 844, dpr: 3 },
  { width: 360, height: 640, dpr: 2 },
]) {
  test(`at ${phone.width} × ${phone.height}: a link from a 1920 × 1080 window opens whole; pinch, pan and every control work`, async ({
    browser,
  }) => {
    const hash = await wideLink(browser);
    const context = await browser.newContext({
      viewport: { width: phone.width, height: phone.height },
      deviceScaleFactor: phone.dpr,
      isMobile: true,
      hasTouch: true,
    });
    const page = await context.newPage();
    await openApp(page, `?lang=en${hash}`);
    expect((await state(page)).points).toEqual(WIDE);
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no canvas');
    /** Every point on the canvas, inside its edges and clear of the view's buttons. */
    const shown = () =>
      page.evaluate(() => {
        const c = /** @type {any} */ (window).cardinal;
        const el = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
        const tools = /** @type {HTMLElement} */ (document.querySelector('.view-tools')).getBoundingClientRect();
        const r = el.getBoundingClientRect();
        return c.getState().points.map((/** @type {{x: number, y: number}} */ p) => {
          const s = c.toScreen(p);
          const under = s.x + r.left >= tools.left && s.y + r.top >= tools.top;
          return s.x >= 0 && s.y >= 0 && s.x <= el.clientWidth && s.y <= el.clientHeight && !under;
        });
      });
    expect(await shown()).toEqual(WIDE.map(() => true));
    // The closed drawer covers none of the canvas.
    const panel = await page.locator('#panel').boundingBox();
    expect(
      !panel || panel.y >= box.y + box.height || panel.x >= box.x + box.width || !(await page.locator('#panel').isVisible()),
    ).toBe(true);
    await expect(page).toHaveScreenshot(`phone-${phone.width}x${phone.height}.png`);

    // Two fingers: spread to zoom in about their midpoint, then move together to pan.
    const cdp = await context.newCDPSession(page);
    /** @param {string} type @param {{x: number, y: number, id: number}[]} points */
    const touch = (type, points) =>
      cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p) => ({ ...p, x: box.x + p.x, y: box.y + p.y })) });
    const before = (await state(page)).camera;
    const mid = { x: phone.width / 2, y: phone.height / 2 };
    const under = await page.evaluate((m) => /** @type {any} */ (window).cardinal.toWorld(m), mid);
    await touch('touchStart', [{ x: mid.x - 40, y: mid.y, id: 1 }]);
    await touch('touchStart', [
      { x: mid.x - 40, y: mid.y, id: 1 },
      { x: mid.x + 40, y: mid.y, id: 2 },
    ]);
    await touch('touchMove', [
      { x: mid.x - 80, y: mid.y, id: 1 },
      { x: mid.x + 80, y: mid.y, id: 2 },
    ]);
    await touch('touchMove', [
      { x: mid.x - 50, y: mid.y + 30, id: 1 },
      { x: mid.x + 110, y: mid.y + 30, id: 2 },
    ]);
    // Fingers lift one at a time.
    await touch('touchEnd', [{ x: mid.x - 50, y: mid.y + 30, id: 1 }]);
    await touch('touchEnd', []);
    await nextFrame(page);
    const after = await state(page);
    expect(after.camera.zoom).toBeCloseTo(before.zoom * 2, 6);
    // The world point between the fingers went with their midpoint, 30 px right and down.
    const followed = await page.evaluate((w) => /** @type {any} */ (window).cardinal.toScreen(w), under);
    expect(Math.abs(followed.x - (mid.x + 30))).toBeLessThanOrEqual(1);
    expect(Math.abs(followed.y - (mid.y + 30))).toBeLessThanOrEqual(1);
    expect(after.points).toEqual(WIDE);
    // Fit brings it back whole.
    // (A click: after CDP's touch events, Playwright's tap is not turned into a click here.)
    await page.locator('[data-action="view.fit"]').click();
    expect(await shown()).toEqual(WIDE.map(() => true));

    // The view's buttons and the drawer's handle are on screen and nothing covers them.
    expect(await unreachable(page, '.view-tools button, #panel-toggle', false)).toEqual([]);

    // Every control in the opened drawer can be scrolled to, lies within the screen and is
    // what a tap at its centre hits.
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await nextFrame(page);
    await page.locator('#panel-toggle').click();
    await expect(page.locator('#panel-toggle')).toHaveAttribute('aria-expanded', 'true');
    await page.waitForTimeout(400); // the sheet slides in on real time
    // With the sheet open, F fits the path into what the sheet leaves of the canvas.
    await page.keyboard.press('f');
    await nextFrame(page);
    const sheetTop = (await page.locator('#panel').boundingBox())?.y ?? 0;
    const lowest = await page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      const top = /** @type {HTMLElement} */ (document.getElementById('stage')).getBoundingClientRect().top;
      return Math.max(...c.getState().points.map((/** @type {{x: number, y: number}} */ p) => top + c.toScreen(p).y));
    });
    expect(lowest).toBeLessThan(sheetTop - 6);
    // A message said while the sheet is open (a refused x) sits at the top, over neither the
    // sheet's controls nor the Controls button.
    await page.locator('#ctl-point-x').fill('');
    await page.locator('#ctl-point-x').press('Enter');
    await expect(page.locator('#status')).toContainText('must be a number');
    const status = await page.locator('#status').boundingBox();
    const sheet = await page.locator('#panel').boundingBox();
    expect(status && sheet && status.y + status.height <= sheet.y).toBe(true);
    const toggle = await page.locator('#panel-toggle').boundingBox();
    expect(status && toggle && status.x + status.width <= toggle.x).toBe(true);
    // A finger dragging a point down into the open sheet: the point stops above the sheet and
    // the view scrolls, as past an edge, so the point can go on down the world.
    const before2 = await state(page);
    const top = await page.evaluate((p) => /** @type {any} */ (window).cardinal.toScreen(p), before2.points[0]);
    const edge = /** @type {{ y: number }} */ (sheet).y - box.y;
    await touch('touchStart', [{ x: top.x, y: top.y, id: 3 }]);
    await touch('touchMove', [{ x: top.x, y: edge + 120, id: 3 }]);
    await page.clock.runFor(300);
    const during = await state(page);
    expect(during.camera.y).toBeGreaterThan(before2.camera.y);
    const held = await page.evaluate((p) => /** @type {any} */ (window).cardinal.toScreen(p), during.points[0]);
    expect(held.y).toBeLessThanOrEqual(edge - 6);
    await touch('touchEnd', []);
    await page.keyboard.press('Control+z');
    const reach = await unreachable(page, '#panel button, #panel input, #panel select, #panel summary', true);
    expect(reach).toEqual([]);
    await context.close();
  });
}
