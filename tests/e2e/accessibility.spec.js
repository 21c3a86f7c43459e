import AxeBuilder from '@axe-core/playwright';
import { expect, openApp, test } from './fixtures.js';

for (const lang of ['en', 'zh']) {
  test(`axe finds no serious or critical violation (${lang})`, async ({ page }) => {
    await openApp(page, `?lang=${lang}`);
    await page.clock.resume(); // axe waits on timers of its own
    const results = await new AxeBuilder({ page }).analyze();
    const bad = results.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
    expect(bad).toEqual([]);
  });
}

test('the canvas names the number of points and the settings', async ({ page }) => {
  await openApp(page);
  const id = await page.locator('#stage').getAttribute('aria-describedby');
  await expect(page.locator(`#${id}`)).toHaveText(
    /^Cardinal spline with 7 control points, τ = 0\.50, grain 20, open, ends duplicate \(p₋₁ = p₀\), uniform \(α = 0\) parametrization\.$/,
  );
});

test('every control is reachable from the keyboard, with a visible focus', async ({ page }) => {
  await openApp(page);
  const seen = new Set();
  // Enough presses for every control of the open sections (the File section has grown).
  for (let i = 0; i < 100; i++) {
    await page.keyboard.press('Tab');
    const info = await page.evaluate(() => {
      const el = /** @type {HTMLElement} */ (document.activeElement);
      const style = getComputedStyle(el);
      return {
        id: el.id || el.getAttribute('data-action') || el.tagName,
        outline: style.outlineStyle !== 'none' || style.boxShadow !== 'none',
      };
    });
    if (info.id !== 'BODY') {
      seen.add(info.id);
      expect(info.outline, `focus ring on ${info.id}`).toBe(true);
    }
  }
  for (const id of [
    'stage',
    'play',
    'ctl-tension',
    'ctl-grain',
    'ctl-closed',
    'car-speed',
    'car-progress',
    'clear',
    'export.json',
    'exportDialog.open',
    'share',
  ])
    expect(seen, id).toContain(id);
});

test('status messages are announced through a live region', async ({ page }) => {
  await openApp(page);
  await expect(page.locator('#status')).toHaveAttribute('aria-live', 'polite');
  await expect(page.locator('#status')).toHaveAttribute('role', 'status');
});
