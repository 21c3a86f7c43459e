import { expect, test } from '@playwright/test';

test('the page draws the example curve', async ({ page }) => {
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto('/');
  const inked = await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < data.length; i += 4) if (data[i] > 0) n++;
    return n;
  });
  expect(inked).toBeGreaterThan(2000);
  expect(errors).toEqual([]);
});
