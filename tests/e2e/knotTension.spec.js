import { expect, nextFrame, openApp, state, test } from './fixtures.js';

// A point's own τ, as a user meets it: select a point, the panel offers "p₂'s own τ", the canvas
// marks the point, the matrix panel says which τ it used, Undo takes a whole slider drag back.

/** Selects point `index` from the keyboard (Home, then ] as often as needed). */
async function select(page, index) {
  await page.locator('#stage').focus();
  await page.keyboard.press('Home');
  for (let i = 0; i < index; i++) await page.keyboard.press(']');
  await nextFrame(page);
}

test.describe('per-point tension', () => {
  test('appears with a selected point, changes only that point, and is one undo step per drag', async ({ page }) => {
    await openApp(page);
    const field = page.locator('[data-knot-field=tension]');
    await expect(field).toBeHidden();
    await select(page, 2);
    await expect(field).toBeVisible();
    await expect(field.locator('label')).toContainText('p₂’s own τ');
    await expect(page.locator('[data-readout="knot.tension"]')).toHaveText('0.50 (the global τ)');
    await expect(page.locator('[data-action="knot.tension.reset"]')).toBeDisabled();

    // The canvas's own pixels (a screenshot of the element would include its focus ring).
    const pixels = () => page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.getElementById('stage')).toDataURL());
    const before = await pixels();
    const box = await page.locator('#ctl-knot-tension').boundingBox();
    if (!box) throw new Error('no slider');
    // A real drag of the slider's thumb from the middle (0.5) to the right end (1).
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width / 2 + (i * box.width) / 14, box.y + box.height / 2);
    await page.mouse.move(box.x + box.width + 20, box.y + box.height / 2);
    await page.mouse.up();
    await nextFrame(page);

    const s = await state(page);
    expect(s.points[2].tension).toBe(1);
    expect(s.tension).toBe(0.5);
    expect(s.points.filter((p) => 'tension' in p)).toHaveLength(1);
    await expect(page.locator('[data-readout="knot.tension"]')).toHaveText('1.00 (its own)');
    await expect(page.locator('[data-matrix=knots]')).toContainText('p₂ = 1 (its own)');
    expect(await pixels()).not.toBe(before);

    await page.locator('[data-action=undo]').click();
    await nextFrame(page);
    expect((await state(page)).points[2]).not.toHaveProperty('tension');
    expect(await pixels()).toBe(before);
    await page.locator('[data-action=redo]').click();
    await nextFrame(page);
    expect((await state(page)).points[2].tension).toBe(1);
  });

  test('the number box, the reset, a refusal, and the value surviving a reload', async ({ page }) => {
    await openApp(page);
    await select(page, 3);
    const number = page.locator('#ctl-knot-tension-number');
    await number.fill('0.25');
    await number.press('Enter');
    await nextFrame(page);
    expect((await state(page)).points[3].tension).toBe(0.25);
    await number.fill('7');
    await number.press('Enter');
    await nextFrame(page);
    await expect(page.locator('#status')).toContainText('the Tension τ of p₃ must be in [0, 1], got 7');
    expect((await state(page)).points[3].tension).toBe(0.25);
    await expect(number).toHaveValue('0.25');
    // Text that is no number changes nothing: the point keeps its own τ, and the box shows it.
    await number.selectText();
    await page.keyboard.type('1..2');
    await number.press('Enter');
    await nextFrame(page);
    expect((await state(page)).points[3].tension).toBe(0.25);
    await expect(number).toHaveValue('0.25');
    // Ctrl+Z in the box is the box's own; Undo in the panel takes the 0.25 back.
    await page.locator('[data-action=undo]').click();
    await nextFrame(page);
    expect((await state(page)).points[3]).not.toHaveProperty('tension');
    await page.locator('[data-action=redo]').click();
    await nextFrame(page);

    await page.clock.runFor(2000);
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect((await state(page)).points[3].tension).toBe(0.25);
    await select(page, 3);
    await page.locator('[data-action="knot.tension.reset"]').click();
    await nextFrame(page);
    expect((await state(page)).points[3]).not.toHaveProperty('tension');
    await expect(page.locator('[data-readout="knot.tension"]')).toHaveText('0.50 (the global τ)');
  });

  test('a share link carries it, and the Chinese panel names it', async ({ page, browser }) => {
    await openApp(page, '?lang=zh');
    await page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      const points = c.getState().points.map((p, i) => (i === 1 ? { ...p, tension: 0.9 } : p));
      c.setState({ points });
    });
    await select(page, 1);
    await expect(page.locator('[data-knot-field=tension] label')).toContainText('p₁ 自己的 τ');
    await expect(page.locator('[data-readout="knot.tension"]')).toHaveText('0.90（自己的）');
    const link = await page.evaluate(() => /** @type {any} */ (window).cardinal.shareLink());
    const other = await browser.newContext();
    const second = await other.newPage();
    await second.goto(link);
    await second.waitForFunction(() => 'cardinal' in window);
    const points = await second.evaluate(() => /** @type {any} */ (window).cardinal.getState().points);
    expect(points[1].tension).toBe(0.9);
    await other.close();
  });
});
