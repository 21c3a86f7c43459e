import { curvePixels, expect, nextFrame, openApp, state, test, toPage } from './fixtures.js';

/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
const set = (page, partial) => page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);

test.describe('the editor does what it shows', () => {
  test('Delete while dragging p2 is ignored until the release: the drag never moves another point', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points;
    const at = await toPage(page, before[2]);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 10, at.y + 10);
    await page.keyboard.press('Delete');
    await page.mouse.move(at.x + 30, at.y + 20);
    await page.mouse.up();
    const after = (await state(page)).points;
    expect(after).toHaveLength(before.length);
    expect(after[2].x).toBeCloseTo(before[2].x + 30, 0);
    expect(after[3]).toEqual(before[3]);
  });

  test('during a drag ] changes no selection, Escape puts the point back, and a point cannot leave the view', async ({
    page,
  }) => {
    await openApp(page);
    const before = (await state(page)).points;
    const at = await toPage(page, before[3]);
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(at.x + 20, at.y + 10);
    await page.keyboard.press(']');
    expect((await state(page)).selected).toBe(3);
    await page.keyboard.press('Escape');
    await page.mouse.move(at.x + 60, at.y + 30);
    await page.mouse.up();
    expect((await state(page)).points).toEqual(before);
    expect((await state(page)).canUndo).toBe(false);
    // Dragged onto the panel, the point stops just inside the canvas's edge, its whole handle
    // shown (and the view scrolls along: view.spec.js), never under the panel where it could not
    // be seen or grabbed.
    await page.mouse.move(at.x, at.y);
    await page.mouse.down();
    await page.mouse.move(1200, at.y, { steps: 4 });
    await page.mouse.up();
    const width = await page.locator('#stage').evaluate((c) => c.clientWidth);
    const shown = await page.evaluate((p) => /** @type {any} */ (window).cardinal.toScreen(p), (await state(page)).points[3]);
    expect(Math.abs(shown.x - (width - 8))).toBeLessThanOrEqual(1);
  });

  test('Ctrl+Z while dragging a just-added point shows no internal message and leaves one step', async ({ page }) => {
    await openApp(page);
    const n = (await state(page)).points.length;
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no canvas');
    await page.mouse.move(box.x + 40, box.y + 40);
    await page.mouse.down();
    await page.keyboard.press('Control+z');
    await page.mouse.move(box.x + 60, box.y + 50);
    await page.mouse.up();
    await expect(page.locator('#status')).not.toContainText('point index');
    const s = await state(page);
    expect(s.points).toHaveLength(n + 1);
    expect(s.points[n]).toEqual({ x: 60, y: 50 });
    await page.keyboard.press('Control+z');
    expect((await state(page)).points).toHaveLength(n);
    expect((await state(page)).canUndo).toBe(false);
  });

  test('what is highlighted under the pointer is what a click inserts into', async ({ page }) => {
    await openApp(page);
    // A point on segment 2 and the curve's normal there.
    const { p, nx, ny } = await page.evaluate(async () => {
      const { createDeriver } = await import('/src/state/derive.js');
      const { makeDoc } = await import('/src/state/document.js');
      const { pointOnSegment } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const d = createDeriver()({ doc: makeDoc(s.points), view: { compare: false }, selected: -1, hoverSegment: -1 });
      const a = pointOnSegment(d.spline.coeffs, 2, 0.5);
      const b = pointOnSegment(d.spline.coeffs, 2, 0.501);
      const len = Math.hypot(b.x - a.x, b.y - a.y);
      return { p: a, nx: -(b.y - a.y) / len, ny: (b.x - a.x) / len };
    });
    const n = (await state(page)).points.length;
    for (const d of [4, 8, 10, 11]) {
      const at = await toPage(page, { x: p.x + nx * d, y: p.y + ny * d });
      await page.mouse.move(at.x, at.y);
      const highlighted = (await state(page)).hoverSegment;
      await page.mouse.click(at.x, at.y);
      const after = await state(page);
      const inserted = after.points.length === n + 1 && after.selected === 3;
      expect(highlighted >= 0, `${d} px from the curve: highlighted ${highlighted}`).toBe(inserted);
      expect(after.points).toHaveLength(n + 1);
      await page.keyboard.press('Control+z');
      await page.mouse.move(0, 0);
    }
  });

  test('a refused slider change springs back to the state, with a translated message', async ({ page }) => {
    await openApp(page);
    await set(page, { points: Array.from({ length: 15000 }, (_, i) => ({ x: i % 900, y: 10 + (i % 13) })) });
    await nextFrame(page);
    await page.locator('#ctl-grain').fill('100');
    await nextFrame(page);
    await expect(page.locator('#ctl-grain')).toHaveValue('20');
    await expect(page.locator('[data-readout=grain]')).toHaveText('20');
    await expect(page.locator('#status')).toContainText('Not done: 15000 points at grain 100');
    expect((await state(page)).grain).toBe(20);
  });

  test('a two-finger pinch adds no point and leaves no step', async ({ browser }) => {
    const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    await openApp(page);
    const n = (await state(page)).points.length;
    const cdp = await context.newCDPSession(page);
    const touch = (type, points) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });
    await touch('touchStart', [{ x: 100, y: 100, id: 1 }]);
    await touch('touchStart', [
      { x: 100, y: 100, id: 1 },
      { x: 200, y: 150, id: 2 },
    ]);
    await touch('touchMove', [
      { x: 80, y: 90, id: 1 },
      { x: 240, y: 170, id: 2 },
    ]);
    await touch('touchEnd', []);
    await nextFrame(page);
    const s = await state(page);
    expect(s.points).toHaveLength(n);
    expect(s.canUndo).toBe(false);
    await context.close();
  });

  test('a double-click on empty canvas adds one point as one undo step', async ({ page }) => {
    await openApp(page);
    const n = (await state(page)).points.length;
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no canvas');
    await page.mouse.dblclick(box.x + 50, box.y + 60);
    expect((await state(page)).points).toHaveLength(n + 1);
    await page.keyboard.press('Control+z');
    expect(await state(page)).toMatchObject({ canUndo: false });
    expect((await state(page)).points).toHaveLength(n);
  });

  test('"Closed curve" is disabled below 3 points, saying why', async ({ page }) => {
    await openApp(page);
    await set(page, {
      points: [
        { x: 10, y: 10 },
        { x: 200, y: 100 },
      ],
      closed: true,
    });
    await nextFrame(page);
    await expect(page.locator('#ctl-closed')).toBeDisabled();
    await expect(page.locator('#ctl-closed-why')).toHaveText(
      'A closed curve needs at least 3 points: the curve is drawn open until then.',
    );
    await set(page, {
      points: [
        { x: 10, y: 10 },
        { x: 200, y: 100 },
        { x: 50, y: 200 },
      ],
    });
    await nextFrame(page);
    await expect(page.locator('#ctl-closed')).toBeEnabled();
    await expect(page.locator('#ctl-closed-why')).toBeHidden();
  });

  test('Play waits for a path with length, and the car never drives off by itself', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=play]');
    expect((await state(page)).car.playing).toBe(true);
    await page.click('[data-action=clear]');
    await nextFrame(page);
    expect((await state(page)).car.playing).toBe(false);
    await expect(page.locator('[data-action=play]')).toBeDisabled();
    await expect(page.locator('[data-action=play]')).toHaveText('Play');
    await page.locator('#stage').focus();
    await page.keyboard.press('Space');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.play());
    await set(page, {
      points: [
        { x: 10, y: 10 },
        { x: 300, y: 200 },
      ],
    });
    await page.clock.runFor(500);
    expect((await state(page)).car).toMatchObject({ playing: false, distance: 0 });
    await expect(page.locator('[data-action=play]')).toBeEnabled();
  });

  test("in the lab's mode the speed slider says it sets samples per frame", async ({ page }) => {
    await openApp(page);
    await set(page, { car: { mode: 'lab', speed: 200 } });
    await nextFrame(page);
    const label = page.locator('label[for=car-speed]');
    await expect(label).toHaveText('Samples per frame N 2');
    await set(page, { car: { mode: 'arc' } });
    await nextFrame(page);
    await expect(label).toHaveText('Speed (px/s) 200');
  });

  test('moving the grain slider shows the samples it makes, for a moment', async ({ page }) => {
    await openApp(page);
    const teal = () =>
      page.evaluate(() => {
        const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
        const data = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < data.length; i += 4)
          if (data[i] < 40 && data[i + 1] > 100 && data[i + 1] < 140 && data[i + 2] > 90) n++;
        return n;
      });
    expect(await teal()).toBe(0);
    await page.locator('#ctl-grain').fill('6');
    await nextFrame(page);
    expect(await teal()).toBeGreaterThan(200);
    expect(await curvePixels(page)).toBeGreaterThan(1000);
    await page.clock.runFor(2000);
    expect(await teal()).toBe(0);
  });
});
