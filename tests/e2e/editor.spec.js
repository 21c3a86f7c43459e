import { expect, nextFrame, openApp, state, test, toPage, curvePixels } from './fixtures.js';

test.describe('editing points', () => {
  test('first view shows the example road', async ({ page }) => {
    await openApp(page);
    const s = await state(page);
    expect(s.points.length).toBeGreaterThanOrEqual(6);
    expect(s.points.length).toBeLessThanOrEqual(8);
    expect(s).toMatchObject({ tension: 0.5, grain: 20, closed: false, ends: 'duplicate', alpha: 0 });
  });

  test('a click on empty canvas appends a point under the pointer, with the canvas CSS-scaled', async ({ page }) => {
    await openApp(page);
    await page.evaluate(() => {
      const c = /** @type {HTMLElement} */ (document.getElementById('stage'));
      c.style.transformOrigin = '0 0';
      c.style.transform = 'scale(0.75, 0.6)';
    });
    await page.click('[data-action=clear]');
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no canvas');
    const click = { x: box.x + 300, y: box.y + 200 };
    await page.mouse.click(click.x, click.y);
    const { points } = await state(page);
    expect(points).toHaveLength(1);
    const back = await toPage(page, points[0]);
    expect(Math.abs(back.x - click.x)).toBeLessThanOrEqual(1);
    expect(Math.abs(back.y - click.y)).toBeLessThanOrEqual(1);
    expect(points[0].x).toBeCloseTo(300 / 0.75, 0);
    expect(points[0].y).toBeCloseTo(200 / 0.6, 0);
  });

  test('a point is dragged as one undo step', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points;
    const from = await toPage(page, before[2]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    for (let i = 1; i <= 10; i++) await page.mouse.move(from.x + 4 * i, from.y + 3 * i);
    await page.mouse.up();
    await nextFrame(page);
    const after = (await state(page)).points;
    expect(after[2].x).toBeCloseTo(before[2].x + 40, 0);
    expect(after[2].y).toBeCloseTo(before[2].y + 30, 0);
    expect(after.length).toBe(before.length);
    await page.click('[data-action=undo]');
    expect((await state(page)).points).toEqual(before);
  });

  test('a click on a point without moving adds no undo step', async ({ page }) => {
    await openApp(page);
    const { points, canUndo } = await state(page);
    expect(canUndo).toBe(false);
    const at = await toPage(page, points[1]);
    await page.mouse.click(at.x, at.y);
    const s = await state(page);
    expect(s.canUndo).toBe(false);
    expect(s.selected).toBe(1);
  });

  test('a click on the curve inserts a point into that segment', async ({ page }) => {
    await openApp(page);
    const { points } = await state(page);
    // a point on segment 2, found by sampling the curve in the page
    const onCurve = await page.evaluate(() => {
      const s = /** @type {any} */ (window).cardinal.getState();
      const a = s.points[2],
        b = s.points[3];
      return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
    });
    // move onto the curve near the chord midpoint: the nearest curve point is within a few px
    const near = await page.evaluate(async ({ x, y }) => {
      const { createDeriver } = await import('/src/state/derive.js');
      const { nearestOnCurve } = await import('/src/ui/hitTest.js');
      const { makeDoc } = await import('/src/state/document.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const d = createDeriver()({ doc: makeDoc(s.points), view: { compare: false }, selected: -1, hoverSegment: -1 });
      return nearestOnCurve(d, x, y);
    }, onCurve);
    const at = await toPage(page, near);
    await page.mouse.click(at.x, at.y);
    const after = (await state(page)).points;
    expect(after).toHaveLength(points.length + 1);
    expect(after[3].x).toBeCloseTo(near.x, 0);
    expect(after[3].y).toBeCloseTo(near.y, 0);
    expect(after[2]).toEqual(points[2]);
    expect(after[4]).toEqual(points[3]);
  });

  test('double-click, right-click and Delete remove points', async ({ page }) => {
    await openApp(page);
    const n = (await state(page)).points.length;
    let p = (await state(page)).points[1];
    let at = await toPage(page, p);
    await page.mouse.dblclick(at.x, at.y);
    expect((await state(page)).points).toHaveLength(n - 1);
    p = (await state(page)).points[1];
    at = await toPage(page, p);
    await page.mouse.click(at.x, at.y, { button: 'right' });
    expect((await state(page)).points).toHaveLength(n - 2);
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await page.keyboard.press('Delete');
    expect((await state(page)).points).toHaveLength(n - 3);
  });

  test('the keyboard selects and nudges points, one undo step per burst', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points;
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await page.keyboard.press('PageDown');
    expect((await state(page)).selected).toBe(1);
    await page.keyboard.press('[');
    expect((await state(page)).selected).toBe(0);
    await page.keyboard.press('PageUp');
    expect((await state(page)).selected).toBe(before.length - 1);
    await page.keyboard.press('Home');
    await page.keyboard.press(']');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowDown');
    const moved = (await state(page)).points[1];
    expect(moved.x).toBeCloseTo(before[1].x + 2, 9);
    expect(moved.y).toBeCloseTo(before[1].y + 10, 9);
    await page.keyboard.press('Control+z');
    expect((await state(page)).points[1]).toEqual(before[1]);
    await page.keyboard.press('Control+Shift+z');
    expect((await state(page)).points[1]).toEqual(moved);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Control+y');
    expect((await state(page)).points[1]).toEqual(moved);
    await page.keyboard.press('Escape');
    expect((await state(page)).selected).toBe(-1);
  });

  test('clear is undoable', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points;
    await page.click('[data-action=clear]');
    expect((await state(page)).points).toEqual([]);
    await nextFrame(page);
    await page.click('[data-action=undo]');
    expect((await state(page)).points).toEqual(before);
  });

  test('pointercancel ends a drag cleanly', async ({ page }) => {
    await openApp(page);
    const p = (await state(page)).points[3];
    const at = await toPage(page, p);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 20, at.y);
    await page.locator('#stage').dispatchEvent('pointercancel', { pointerId: 1, isPrimary: true, pointerType: 'mouse' });
    await page.mouse.move(at.x + 80, at.y);
    await page.mouse.up();
    const after = (await state(page)).points[3];
    expect(after.x).toBeCloseTo(p.x + 20, 0);
    expect((await state(page)).canUndo).toBe(true);
  });
});

test.describe('at deviceScaleFactor 2', () => {
  test.use({ deviceScaleFactor: 2 });
  test('the backing store is doubled and a click still lands under the pointer', async ({ page }) => {
    await openApp(page);
    const size = await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight };
    });
    expect(size.w).toBe(size.cw * 2);
    expect(size.h).toBe(size.ch * 2);
    await page.click('[data-action=clear]');
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no canvas');
    await page.mouse.click(box.x + 123, box.y + 321);
    const [p] = (await state(page)).points;
    expect(Math.abs(p.x - 123)).toBeLessThanOrEqual(1);
    expect(Math.abs(p.y - 321)).toBeLessThanOrEqual(1);
  });
});

test.describe('controls', () => {
  test('a slider change changes the picture in the same frame', async ({ page }) => {
    await openApp(page);
    const canvas = page.locator('#stage');
    const before = await canvas.screenshot();
    await page.locator('#ctl-tension').fill('0');
    await nextFrame(page);
    expect((await state(page)).tension).toBe(0);
    await expect(page.locator('[data-readout=tension]')).toHaveText('0.00');
    const after = await canvas.screenshot();
    expect(after.equals(before)).toBe(false);
    await page.locator('#ctl-grain').fill('45');
    await page.locator('#ctl-closed').check();
    await page.locator('#ctl-ends').selectOption('reflect');
    await page.locator('#ctl-alpha').selectOption('0.5');
    expect(await state(page)).toMatchObject({ grain: 45, closed: true, ends: 'reflect', alpha: 0.5 });
  });

  test("the matrix panel shows M_C with s filled in and a segment's coefficients", async ({ page }) => {
    await openApp(page);
    await page.locator('#ctl-tension').fill('0.2');
    await nextFrame(page);
    await expect(page.locator('[data-matrix=s]')).toHaveText('s = (1 − τ) / 2 = 0.4');
    await expect(page.locator('[data-matrix=mc] td').first()).toHaveText('−0.4');
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await page.keyboard.press(']');
    await nextFrame(page);
    await expect(page.locator('[data-matrix=segment] h3')).toHaveText('Segment 1: p₁ → p₂');
    await expect(page.locator('[data-matrix=horner-x]')).toContainText('x(u) = ((');
  });

  test('the Chinese UI is chosen by ?lang=zh and can be switched', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await expect(page.locator('label[for=ctl-tension]')).toContainText('张力 τ');
    await page.click('[data-action=lang]');
    await expect(page.locator('label[for=ctl-tension]')).toContainText('Tension τ');
  });
});

test.describe('on a 360 px wide screen', () => {
  test.use({ viewport: { width: 360, height: 740 } });
  test('the panel collapses into a drawer that the Controls button opens', async ({ page }) => {
    await openApp(page);
    await expect(page.locator('#panel')).toBeHidden();
    const canvas = await page.locator('#stage').boundingBox();
    expect(canvas?.width).toBe(360);
    await page.click('#panel-toggle');
    await expect(page.locator('#panel-toggle')).toHaveAttribute('aria-expanded', 'true');
    await expect(page.locator('#ctl-tension')).toBeVisible();
  });
});

test('a change of devicePixelRatio (zoom, another monitor) resizes the backing store and redraws', async ({ page }) => {
  // Headless Chromium fires no media-query change when its DPR is emulated, so the test plays
  // the browser's part: it changes devicePixelRatio and dispatches the change on the queries.
  await page.addInitScript(() => {
    const queries = [];
    const original = window.matchMedia.bind(window);
    window.matchMedia = (q) => {
      const list = original(q);
      queries.push(list);
      return list;
    };
    /** @type {any} */ (window).__queries = queries;
  });
  await openApp(page);
  const size = () =>
    page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight };
    });
  const before = await size();
  expect(before.w).toBe(before.cw);
  await page.evaluate(() => {
    Object.defineProperty(window, 'devicePixelRatio', { value: 2, configurable: true });
    for (const q of [.../** @type {any} */ (window).__queries]) q.dispatchEvent(new Event('change'));
  });
  await nextFrame(page);
  const after = await size();
  expect(after.w).toBe(after.cw * 2);
  expect(after.h).toBe(after.ch * 2);
  // and the picture was drawn again at the new resolution
  const inked = await curvePixels(page);
  expect(inked).toBeGreaterThan(4000);
});
