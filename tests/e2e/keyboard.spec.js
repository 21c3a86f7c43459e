import AxeBuilder from '@axe-core/playwright';
import { expect, nextFrame, openApp, pointOnCurve, state, test } from './fixtures.js';

/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
const set = (page, partial) => page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);

/** @param {import('@playwright/test').Page} page */
const focused = (page) =>
  page.evaluate(() => {
    const el = /** @type {HTMLElement} */ (document.activeElement);
    return el.id || el.getAttribute('data-action') || el.tagName;
  });

test.describe('keyboard', () => {
  test('one Tab leaves the canvas, however many points there are; ] and [ step through them', async ({ page }) => {
    await openApp(page);
    await set(page, { points: Array.from({ length: 20000 }, (_, i) => ({ x: 10 + (i % 900), y: 10 + (i % 7) })), grain: 1 });
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('stage');
    await page.keyboard.press(']');
    await page.keyboard.press(']');
    expect((await state(page)).selected).toBe(1);
    await page.keyboard.press('[');
    await page.keyboard.press('[');
    expect((await state(page)).selected).toBe(19999);
    await page.keyboard.press('Tab');
    expect(await focused(page)).not.toBe('stage');
  });

  test('Insert and N add a point after the selected one, at its segment’s midpoint, as one step each', async ({ page }) => {
    await openApp(page);
    const before = await state(page);
    const mid = await pointOnCurve(page, 2, 0.5);
    await page.locator('#stage').focus();
    for (let i = 0; i < 3; i++) await page.keyboard.press(']');
    await page.keyboard.press('Insert');
    let s = await state(page);
    expect(s.points).toHaveLength(before.points.length + 1);
    expect(s.selected).toBe(3);
    expect(s.points[3].x).toBeCloseTo(mid.x, 6);
    expect(s.points[3].y).toBeCloseTo(mid.y, 6);
    await page.keyboard.press('End');
    await page.keyboard.press('n');
    s = await state(page);
    expect(s.points).toHaveLength(before.points.length + 2);
    expect(s.selected).toBe(s.points.length - 1);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+z');
    expect((await state(page)).points).toEqual(before.points);
  });

  test('the canvas shows a focus ring', async ({ page }) => {
    await openApp(page);
    const corner = { x: 0, y: 300, width: 12, height: 12 };
    const unfocused = await page.screenshot({ clip: corner });
    await page.keyboard.press('Tab');
    expect(await focused(page)).toBe('stage');
    const ring = await page.screenshot({ clip: corner });
    expect(ring.equals(unfocused)).toBe(false);
  });

  test('the file input is no Tab stop of its own, and Shift+Tab never hides a control under the header', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 500 });
    await openApp(page);
    const seen = [];
    for (let i = 0; i < 70; i++) {
      await page.keyboard.press('Shift+Tab');
      const where = await page.evaluate(() => {
        const el = /** @type {HTMLElement} */ (document.activeElement);
        const header = /** @type {HTMLElement} */ (document.querySelector('.panel-header'));
        const inPanel = document.getElementById('panel')?.contains(el) && !header.contains(el);
        return {
          id: el.id || el.getAttribute('data-action') || el.tagName,
          hidden: inPanel ? el.getBoundingClientRect().top < header.getBoundingClientRect().bottom - 1 : false,
        };
      });
      seen.push(where.id);
      expect(where.hidden, `${where.id} under the header`).toBe(false);
    }
    expect(seen).not.toContain('import-file');
    expect(seen).toContain('ctl-tension');
  });

  test('switching the language keeps the focus on the language button', async ({ page }) => {
    await openApp(page);
    await page.locator('[data-action=lang]').focus();
    await page.keyboard.press('Enter');
    await expect(page.locator('html')).toHaveAttribute('lang', 'zh-CN');
    expect(await focused(page)).toBe('lang');
    await page.keyboard.press('Enter');
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    expect(await focused(page)).toBe('lang');
  });
});

test.describe('first steps', () => {
  test('a first-time hint, gone after the first edit and for good', async ({ page }) => {
    await openApp(page);
    const hint = page.locator('#first-hint');
    await expect(hint).toHaveText('Click to add points · drag to move · Space to play');
    await expect(hint).toBeVisible();
    await page.locator('#ctl-tension').fill('0.3');
    await expect(hint).toBeHidden();
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await expect(page.locator('#first-hint')).toBeHidden();
  });

  test('the panel opens with the curve, then the car; sections collapse and stay so', async ({ page }) => {
    await openApp(page);
    const order = await page
      .locator('#panel details.section')
      .evaluateAll((els) => els.map((e) => e.getAttribute('data-section')));
    expect(order.slice(0, 2)).toEqual(['curve', 'car']);
    await page.locator('[data-section=show] > summary').click();
    await expect(page.locator('#ctl-showSamples')).toBeHidden();
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    // The panel is built after the first frame (the path comes first).
    await nextFrame(page);
    await expect(page.locator('[data-section=show]')).not.toHaveAttribute('open');
    await expect(page.locator('[data-section=curve]')).toHaveAttribute('open');
  });

  test('"?" explains a term, in either language', async ({ page }) => {
    await openApp(page);
    const help = page.locator('[data-explain="explain.grain"]');
    await expect(help).toHaveAttribute('aria-expanded', 'false');
    await help.click();
    await expect(help).toHaveAttribute('aria-expanded', 'true');
    const id = await help.getAttribute('aria-controls');
    await expect(page.locator(`#${id}`)).toContainText('Grain is how many points are computed on each segment');
    await page.click('[data-action=lang]');
    await page.locator('[data-explain="explain.ends"]').click();
    const zh = await page.locator('[data-explain="explain.ends"]').getAttribute('aria-controls');
    await expect(page.locator(`#${zh}`)).toContainText('隐含点');
  });

  test('point numbers, the singular, and separators in the limits', async ({ page }) => {
    await openApp(page);
    await page.check('#ctl-showNumbers');
    expect((await state(page)).view.showNumbers).toBe(true);
    await set(page, { points: [{ x: 100, y: 100 }] });
    await nextFrame(page);
    await expect(page.locator('#stage-description')).toHaveText(/^Cardinal spline with 1 control point, /);
    await expect(page.locator('[data-limits]')).toHaveText(
      'Limits: 20,000 points, 1,000,000 samples, coordinates within ±1,000,000 px.',
    );
  });

  test('axe finds nothing serious with every section open, an explanation shown and Recent filled', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await page.click('[data-action=clear]');
    await page.locator('[data-explain="explain.alpha"]').click();
    await page.clock.resume();
    const results = await new AxeBuilder({ page }).analyze();
    const bad = results.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
    expect(bad).toEqual([]);
  });
});
