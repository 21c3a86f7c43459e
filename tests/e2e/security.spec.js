import { expect, nextFrame, openApp, state, test, toPage } from './fixtures.js';

test('the page has a strict Content-Security-Policy and makes no request outside its origin', async ({ page, baseURL }) => {
  const outside = [];
  page.on('request', (r) => {
    const url = r.url();
    if (!url.startsWith(String(baseURL)) && !url.startsWith('data:') && !url.startsWith('blob:')) outside.push(url);
  });
  const violations = [];
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => {
      /** @type {any} */ (window).__violations = [.../** @type {any} */ (window.__violations ?? []), e.violatedDirective];
    });
  });
  await openApp(page);
  const csp = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(csp).toContain("default-src 'self'");
  expect(csp).toContain("script-src 'self'");
  expect(csp).not.toContain('unsafe-inline');
  // use the app: edit, drive, export, switch language
  const p = (await state(page)).points[2];
  const at = await toPage(page, p);
  await page.mouse.click(at.x + 200, at.y + 150);
  await page.click('[data-action=play]');
  await page.clock.runFor(500);
  await page.click('[data-action="export.png"]');
  await page.click('[data-action=lang]');
  await nextFrame(page);
  violations.push(...(await page.evaluate(() => /** @type {any} */ (window).__violations ?? [])));
  expect(violations).toEqual([]);
  expect(outside).toEqual([]);
});

test('user text never becomes markup: a hostile file name is shown as text', async ({ page }) => {
  await openApp(page);
  const name = '<img src=x onerror="window.__pwned=1">.json';
  const json = JSON.stringify({
    format: 'cardinal-path-studio',
    version: 1,
    points: [
      { x: 1, y: 2 },
      { x: 30, y: 40 },
    ],
  });
  await page.locator('#import-file').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(json) });
  await expect(page.locator('#status')).toHaveText(`Imported ${name} — your previous work is in Recent`);
  expect(await page.locator('#status img').count()).toBe(0);
  expect(await page.evaluate(() => /** @type {any} */ (window).__pwned)).toBeUndefined();
});
