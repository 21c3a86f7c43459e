import { expect, nextFrame, openApp, pointOnCurve, state, test, toPage } from './fixtures.js';

// The camera: zoom about the pointer and the centre, pan with each binding, fit on demand and
// on every trigger, editing at any zoom, auto-scroll past the edge, pinch and two-finger pan.

/** @param {import('@playwright/test').Page} page */
const camera = async (page) => (await state(page)).camera;
/** @param {import('@playwright/test').Page} page @param {{x: number, y: number}} p canvas CSS px */
const toWorld = (page, p) => page.evaluate((q) => /** @type {any} */ (window).cardinal.toWorld(q), p);
/** @param {import('@playwright/test').Page} page @param {{x: number, y: number}} p world units */
const toScreen = (page, p) => page.evaluate((q) => /** @type {any} */ (window).cardinal.toScreen(q), p);
/** @param {import('@playwright/test').Page} page */
const canvasBox = async (page) => {
  const box = await page.locator('#stage').boundingBox();
  if (!box) throw new Error('no canvas');
  return box;
};
/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
const set = (page, partial) => page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);

/**
 * Whether every point is on the canvas, `margin` CSS px inside its edges.
 * @param {import('@playwright/test').Page} page @param {number} margin
 */
const allOnScreen = (page, margin = 0) =>
  page.evaluate((m) => {
    const c = /** @type {any} */ (window).cardinal;
    const el = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    return c.getState().points.every((/** @type {{x: number, y: number}} */ p) => {
      const s = c.toScreen(p);
      return s.x >= m && s.y >= m && s.x <= el.clientWidth - m && s.y <= el.clientHeight - m;
    });
  }, margin);

/**
 * The centre of the red control-point pixels within 16 CSS px of `at`, in canvas CSS px, read
 * from the stage's bitmap at its device pixel ratio.
 * @param {import('@playwright/test').Page} page @param {{x: number, y: number}} at canvas CSS px
 */
const redCentre = (page, at) =>
  page.evaluate((p) => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const k = c.width / c.clientWidth;
    const r = Math.round(16 * k);
    const x0 = Math.round(p.x * k) - r;
    const y0 = Math.round(p.y * k) - r;
    const { data } = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(x0, y0, 2 * r, 2 * r);
    let n = 0,
      sx = 0,
      sy = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] < 180 || data[i + 1] > 90 || data[i + 2] > 90) continue;
      const j = i / 4;
      sx += (j % (2 * r)) + 0.5;
      sy += Math.floor(j / (2 * r)) + 0.5;
      n++;
    }
    if (n === 0) throw new Error('no red handle near the pointer');
    return { x: (x0 + sx / n) / k, y: (y0 + sy / n) / k };
  }, at);

/** The handle's radius on screen (THEME.pointRadius). */
const THEME_RADIUS = 6;

const FAR = [
  { x: -2000, y: -1500 },
  { x: 4000, y: 300 },
  { x: 9000, y: 5200 },
];

test.describe('zoom', () => {
  test('the wheel zooms about the pointer: the world point under it stays within 1 px', async ({ page }) => {
    await openApp(page);
    const box = await canvasBox(page);
    const at = { x: 300, y: 220 };
    const under = await toWorld(page, at);
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await page.mouse.wheel(0, -300);
    await nextFrame(page);
    const zoomed = await camera(page);
    expect(zoomed.zoom).toBeGreaterThan(1.5);
    const back = await toScreen(page, under);
    expect(Math.abs(back.x - at.x)).toBeLessThanOrEqual(1);
    expect(Math.abs(back.y - at.y)).toBeLessThanOrEqual(1);
    // Back out, about another point.
    const at2 = { x: 700, y: 500 };
    const under2 = await toWorld(page, at2);
    await page.mouse.move(box.x + at2.x, box.y + at2.y);
    await page.mouse.wheel(0, 600);
    await nextFrame(page);
    expect((await camera(page)).zoom).toBeLessThan(zoomed.zoom);
    const back2 = await toScreen(page, under2);
    expect(Math.abs(back2.x - at2.x)).toBeLessThanOrEqual(1);
    expect(Math.abs(back2.y - at2.y)).toBeLessThanOrEqual(1);
    await nextFrame(page);
    const percent = Math.round((await camera(page)).zoom * 100);
    await expect(page.locator('[data-action="view.zoomReset"]')).toHaveText(`${percent} %`);
    expect((await state(page)).canUndo).toBe(false);
  });

  test('Ctrl+wheel (a trackpad pinch) zooms about the pointer too', async ({ page }) => {
    await openApp(page);
    const box = await canvasBox(page);
    const at = { x: 500, y: 300 };
    const under = await toWorld(page, at);
    await page.mouse.move(box.x + at.x, box.y + at.y);
    await page.keyboard.down('Control');
    await page.mouse.wheel(0, -40);
    await page.keyboard.up('Control');
    await nextFrame(page);
    expect((await camera(page)).zoom).toBeCloseTo(Math.exp(0.4), 5);
    const back = await toScreen(page, under);
    expect(Math.abs(back.x - at.x)).toBeLessThanOrEqual(1);
    expect(Math.abs(back.y - at.y)).toBeLessThanOrEqual(1);
  });

  test('+, - and 0 zoom about the centre; the zoom stays within 5 % and 5000 %', async ({ page }) => {
    await openApp(page);
    const start = await camera(page);
    await page.locator('#stage').focus();
    await page.keyboard.press('+');
    expect((await camera(page)).zoom).toBeCloseTo(1.25, 9);
    await page.keyboard.press('=');
    await page.keyboard.press('-');
    expect((await camera(page)).zoom).toBeCloseTo(1.25, 9);
    const c = await camera(page);
    // About the centre: the centre's world point does not move.
    expect(c.x).toBeCloseTo(start.x, 9);
    expect(c.y).toBeCloseTo(start.y, 9);
    await page.keyboard.press('0');
    expect((await camera(page)).zoom).toBe(1);
    for (let i = 0; i < 30; i++) await page.keyboard.press('+');
    expect((await camera(page)).zoom).toBe(50);
    for (let i = 0; i < 60; i++) await page.keyboard.press('-');
    expect((await camera(page)).zoom).toBe(0.05);
    // The buttons do the same.
    await page.click('[data-action="view.zoomReset"]');
    await page.click('[data-action="view.zoomIn"]');
    expect((await camera(page)).zoom).toBeCloseTo(1.25, 9);
    await page.click('[data-action="view.zoomOut"]');
    expect((await camera(page)).zoom).toBeCloseTo(1, 9);
    await nextFrame(page);
    await expect(page.locator('[data-action="view.zoomReset"]')).toHaveText('100 %');
  });

  test('typing + or 0 in a number field does not zoom', async ({ page }) => {
    await openApp(page);
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await nextFrame(page);
    await page.locator('#ctl-knot-tension-number').focus();
    await expect(page.locator('#ctl-knot-tension-number')).toBeFocused();
    await page.keyboard.press('0');
    await page.keyboard.press('+');
    expect((await camera(page)).zoom).toBe(1);
  });
});

test.describe('pan', () => {
  /**
   * Drags from one canvas point to another and says how the camera and the points changed.
   * @param {import('@playwright/test').Page} page @param {() => Promise<void>} down @param {() => Promise<void>} up
   */
  async function dragBy(page, down, up, from = { x: 600, y: 650 }, by = { x: -120, y: -80 }) {
    const box = await canvasBox(page);
    const before = await state(page);
    await page.mouse.move(box.x + from.x, box.y + from.y);
    await down();
    await page.mouse.move(box.x + from.x + by.x, box.y + from.y + by.y, { steps: 6 });
    await up();
    await nextFrame(page);
    const after = await state(page);
    return { before, after, by };
  }

  /** @param {{ before: any, after: any, by: {x: number, y: number} }} r */
  function expectPanned({ before, after, by }) {
    // The world moved with the pointer: the centre's world point went the other way.
    expect(after.camera.x).toBeCloseTo(before.camera.x - by.x / before.camera.zoom, 6);
    expect(after.camera.y).toBeCloseTo(before.camera.y - by.y / before.camera.zoom, 6);
    expect(after.points).toEqual(before.points);
    expect(after.canUndo).toBe(false);
  }

  test('a middle-button drag pans and adds nothing', async ({ page }) => {
    await openApp(page);
    expectPanned(
      await dragBy(
        page,
        () => page.mouse.down({ button: 'middle' }),
        () => page.mouse.up({ button: 'middle' }),
      ),
    );
  });

  test('a drag with H held pans; with H let go, a click adds a point again', async ({ page }) => {
    await openApp(page);
    await page.locator('#stage').focus();
    await page.keyboard.down('h');
    await expect(page.locator('#stage')).toHaveClass(/hand/);
    expectPanned(
      await dragBy(
        page,
        () => page.mouse.down(),
        () => page.mouse.up(),
      ),
    );
    await page.keyboard.up('h');
    await expect(page.locator('#stage')).not.toHaveClass(/hand/);
    const n = (await state(page)).points.length;
    const box = await canvasBox(page);
    await page.mouse.click(box.x + 600, box.y + 650);
    expect((await state(page)).points).toHaveLength(n + 1);
  });

  test('the hand button pans with a plain drag until it is pressed again', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action="view.hand"]');
    await expect(page.locator('[data-action="view.hand"]')).toHaveAttribute('aria-pressed', 'true');
    expectPanned(
      await dragBy(
        page,
        () => page.mouse.down(),
        () => page.mouse.up(),
      ),
    );
    await page.click('[data-action="view.hand"]');
    await expect(page.locator('[data-action="view.hand"]')).toHaveAttribute('aria-pressed', 'false');
  });
});

test.describe('fit', () => {
  test('F and the Fit button show a path that runs far off the canvas, whole', async ({ page }) => {
    await openApp(page);
    await set(page, { points: FAR });
    await nextFrame(page);
    expect(await allOnScreen(page)).toBe(false);
    await page.locator('#stage').focus();
    await page.keyboard.press('f');
    expect(await allOnScreen(page, 30)).toBe(true);
    expect((await camera(page)).zoom).toBeLessThan(0.2);
    await page.keyboard.press('0');
    expect(await allOnScreen(page)).toBe(false);
    await page.click('[data-action="view.fit"]');
    expect(await allOnScreen(page, 30)).toBe(true);
    // Fit is a view change, not an edit: Undo undoes the points and leaves the view alone.
    const fitted = await camera(page);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect((await state(page)).points).not.toEqual(FAR);
    expect(await camera(page)).toEqual(fitted);
    // On demand, Fit also zooms in: a small path fills the view.
    await set(page, {
      points: [
        { x: 10, y: 10 },
        { x: 30, y: 20 },
      ],
    });
    await page.evaluate(() => /** @type {any} */ (window).cardinal.fit());
    expect((await camera(page)).zoom).toBeGreaterThan(10);
    expect(await allOnScreen(page, 30)).toBe(true);
  });

  test('an example loaded far away and zoomed in is laid out where the view is, at its natural size, and shown whole', async ({
    page,
  }) => {
    await openApp(page);
    await set(page, { camera: { x: 5000, y: -3000, zoom: 4 } });
    await page.selectOption('#ctl-example', 'loop');
    await page.click('[data-action="example.load"]');
    await nextFrame(page);
    expect(await allOnScreen(page)).toBe(true);
    const c = await camera(page);
    expect(c.zoom).toBeLessThanOrEqual(1);
    expect(Math.abs(c.x - 5000)).toBeLessThan(200);
    expect(Math.abs(c.y + 3000)).toBeLessThan(200);
    // At 100 % it is laid out to fill the view, as on a fresh page.
    await page.keyboard.press('0');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('road'));
    expect((await camera(page)).zoom).toBe(1);
    expect(await allOnScreen(page)).toBe(true);
  });

  test('the zoom shown follows a camera that comes with a view (setState, Recent, an import)', async ({ page }) => {
    await openApp(page);
    await set(page, { view: { camera: { x: 1, y: 2, zoom: 2.5 } } });
    await nextFrame(page);
    await expect(page.locator('[data-action="view.zoomReset"]')).toHaveText('250 %');
    const error = await page.evaluate(() => {
      try {
        /** @type {any} */ (window).cardinal.setState({ view: { camera: { x: 1, y: 2, zoom: 900 } } });
        return '';
      } catch (e) {
        return String(/** @type {Error} */ (e).message);
      }
    });
    expect(error).toBe('camera.zoom must be in [0.05, 50], got 900');
    expect((await camera(page)).zoom).toBe(2.5);
  });

  test('importing a file and opening a share link fit a path that would not be whole', async ({ page }) => {
    await openApp(page);
    const file = { format: 'cardinal-path-studio', version: 3, points: FAR };
    await page.locator('#import-file').setInputFiles({
      name: 'far.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(file)),
    });
    await expect(page.locator('#status')).toContainText('Imported far.json');
    expect(await allOnScreen(page, 30)).toBe(true);
    await page.keyboard.press('0');
    await set(page, { camera: { x: 0, y: 0, zoom: 1 }, points: [{ x: 10, y: 10 }] });
    const link = await page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      const points = [
        { x: 100, y: 100 },
        { x: 1800, y: 1000 },
        { x: 1900, y: 80 },
      ];
      c.setState({ points });
      const made = c.shareLink();
      c.setState({ points: [{ x: 10, y: 10 }] });
      return made;
    });
    await page.evaluate((hash) => (location.hash = hash), new URL(link).hash);
    await expect(page.locator('#status')).toContainText('Opened a shared path');
    expect((await state(page)).points).toHaveLength(3);
    expect(await allOnScreen(page, 30)).toBe(true);
  });

  test('a camera saved on another window size is fitted when the path would not be whole; on the same size it is kept', async ({
    page,
  }) => {
    await page.setViewportSize({ width: 1600, height: 900 });
    await openApp(page);
    const points = [
      { x: 60, y: 80 },
      { x: 1100, y: 700 },
      { x: 1200, y: 120 },
    ];
    await set(page, { points, camera: { x: 640, y: 400, zoom: 1 } });
    await page.clock.runFor(1000);
    // The same size: the view is as it was left, even though part of the path is off it.
    await set(page, { camera: { x: 200, y: 200, zoom: 2 } });
    await page.clock.runFor(1000);
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect(await camera(page)).toEqual({ x: 200, y: 200, zoom: 2 });
    // A phone-sized window: fitted.
    await page.setViewportSize({ width: 390, height: 844 });
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect((await state(page)).points).toEqual(points);
    expect(await allOnScreen(page, 20)).toBe(true);
  });

  test('resizing the window keeps the world point at the centre', async ({ page }) => {
    await openApp(page);
    await set(page, { camera: { x: 321, y: 123, zoom: 2.5 } });
    await page.setViewportSize({ width: 1000, height: 600 });
    await nextFrame(page);
    const box = await canvasBox(page);
    const centre = await toWorld(page, { x: box.width / 2, y: box.height / 2 });
    expect(centre.x).toBeCloseTo(321, 6);
    expect(centre.y).toBeCloseTo(123, 6);
    expect((await camera(page)).zoom).toBe(2.5);
  });

  test('setState({ camera }) is validated: a bad one is refused and changes nothing', async ({ page }) => {
    await openApp(page);
    const before = await state(page);
    const error = await page.evaluate(() => {
      try {
        /** @type {any} */ (window).cardinal.setState({ camera: { x: 1, y: 2, zoom: 500 }, tension: 0.1 });
        return '';
      } catch (e) {
        return String(/** @type {Error} */ (e).message);
      }
    });
    expect(error).toBe('camera.zoom must be in [0.05, 50], got 500');
    expect(await state(page)).toEqual(before);
  });
});

test.describe('editing at any zoom, at deviceScaleFactor 2', () => {
  test.use({ deviceScaleFactor: 2 });

  for (const zoom of [0.2, 3, 5]) {
    test(`at zoom ${zoom}: a click adds a point under the pointer (±1 px) and a drag moves it by the world distance`, async ({
      page,
    }) => {
      await openApp(page);
      await page.click('[data-action=clear]');
      await set(page, { camera: { x: 400, y: 300, zoom } });
      const box = await canvasBox(page);
      const click = { x: 333, y: 277 };
      await page.mouse.click(box.x + click.x, box.y + click.y);
      const [p] = (await state(page)).points;
      const expected = await toWorld(page, click);
      expect(p.x).toBeCloseTo(expected.x, 6);
      expect(p.y).toBeCloseTo(expected.y, 6);
      const back = await toPage(page, p);
      expect(Math.abs(back.x - (box.x + click.x))).toBeLessThanOrEqual(1);
      expect(Math.abs(back.y - (box.y + click.y))).toBeLessThanOrEqual(1);
      // And on screen, not through the app's own toWorld: the red of the drawn handle is centred
      // on the pointer within 1 CSS px.
      await nextFrame(page);
      const drawn = await redCentre(page, click);
      expect(Math.abs(drawn.x - click.x)).toBeLessThanOrEqual(1);
      expect(Math.abs(drawn.y - click.y)).toBeLessThanOrEqual(1);
      // A second point, then drag the first by (40, 30) screen px: (40, 30) / zoom world units.
      await page.mouse.click(box.x + 600, box.y + 400);
      await page.mouse.move(box.x + click.x + 2, box.y + click.y + 1);
      await page.mouse.down();
      await page.mouse.move(box.x + click.x + 42, box.y + click.y + 31, { steps: 5 });
      await page.mouse.up();
      const moved = (await state(page)).points[0];
      expect(moved.x).toBeCloseTo(p.x + 40 / zoom, 6);
      expect(moved.y).toBeCloseTo(p.y + 30 / zoom, 6);
      // The hit radius is on screen: 8 px off still grabs it (a world radius would not at zoom 5).
      const s = await toPage(page, moved);
      await page.mouse.click(s.x + 6, s.y + 5);
      expect((await state(page)).selected).toBe(0);
      expect((await state(page)).points).toHaveLength(2);
      // A click on the curve between them inserts a point there (two points: a straight segment).
      const ends = (await state(page)).points;
      const on = { x: 0.6 * ends[0].x + 0.4 * ends[1].x, y: 0.6 * ends[0].y + 0.4 * ends[1].y };
      const m = await toPage(page, on);
      await page.mouse.move(m.x, m.y);
      await nextFrame(page);
      await page.mouse.click(m.x, m.y);
      const inserted = (await state(page)).points;
      expect(inserted).toHaveLength(3);
      expect(inserted[0]).toEqual(ends[0]);
      expect(inserted[2]).toEqual(ends[1]);
      const at = await toPage(page, inserted[1]);
      expect(Math.abs(at.x - m.x)).toBeLessThanOrEqual(1);
      expect(Math.abs(at.y - m.y)).toBeLessThanOrEqual(1);
    });
  }
});

/**
 * Opens the app and presses the mouse on p₃, to drag it.
 * @param {import('@playwright/test').Page} page
 * @returns {Promise<{ box: { x: number, y: number, width: number, height: number }, before: any, p: { x: number, y: number } }>}
 */
async function grabP3(page) {
  await openApp(page);
  const box = await canvasBox(page);
  const before = await state(page);
  const p = await toPage(page, before.points[3]);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  return { box, before, p };
}

test('a point dragged past the canvas edge scrolls the view along and stays on screen', async ({ page }) => {
  const { box, before } = await grabP3(page);
  // Past the right edge (under the panel) and below the window's bottom.
  await page.mouse.move(box.x + box.width + 150, box.y + box.height + 60, { steps: 8 });
  await page.clock.runFor(500);
  const during = await state(page);
  expect(during.camera.x).toBeGreaterThan(before.camera.x + 50);
  expect(during.camera.y).toBeGreaterThan(before.camera.y + 20);
  const shown = await toScreen(page, during.points[3]);
  expect(shown.x).toBeGreaterThan(box.width - 20);
  expect(shown.x).toBeLessThanOrEqual(box.width + 1);
  expect(shown.y).toBeLessThanOrEqual(box.height + 1);
  await page.mouse.up();
  const released = await state(page);
  await page.clock.runFor(500);
  const after = await state(page);
  // Released, the view stops scrolling and the point stays where it was dropped.
  expect(after.camera).toEqual(released.camera);
  expect(after.points[3]).toEqual(released.points[3]);
  // The whole drag, scroll and all, is one undo step. With the view moved on far from where the
  // point was, Undo brings it into view where it went back to.
  await set(page, { camera: { ...after.camera, x: after.camera.x + 3000 } });
  expect((await toScreen(page, before.points[3])).x).toBeLessThan(0);
  await page.keyboard.press('Control+z');
  expect((await state(page)).points).toEqual(before.points);
  const back = await toScreen(page, before.points[3]);
  expect(back.x).toBeGreaterThanOrEqual(0);
  expect(back.x).toBeLessThanOrEqual(box.width);
  expect(back.y).toBeGreaterThanOrEqual(0);
  expect(back.y).toBeLessThanOrEqual(box.height);
  expect(await offTools(page, before.points[3])).toBeGreaterThanOrEqual(6);
  // An edit in view, undone, leaves the view where it is.
  const inView = (await state(page)).camera;
  const grab = await toPage(page, before.points[3]);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  await page.mouse.move(grab.x + 30, grab.y - 20, { steps: 3 });
  await page.mouse.up();
  await page.keyboard.press('Control+z');
  await nextFrame(page);
  expect((await state(page)).points).toEqual(before.points);
  expect((await state(page)).camera).toEqual(inView);
});

test('Escape during a drag that scrolled the view puts back the point and the view', async ({ page }) => {
  const { box, before, p } = await grabP3(page);
  await page.mouse.move(box.x + box.width + 200, p.y, { steps: 6 });
  await page.clock.runFor(1000);
  expect((await state(page)).camera.x).toBeGreaterThan(before.camera.x + 200);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  const after = await state(page);
  expect(after.points).toEqual(before.points);
  expect(after.camera).toEqual(before.camera);
  expect(after.canUndo).toBe(false);
});

/**
 * Where a point of the path is drawn against the view's buttons: the distance (CSS px) from its
 * centre to their box, 0 inside it.
 * @param {import('@playwright/test').Page} page @param {{x: number, y: number}} p world units
 */
const offTools = (page, p) =>
  page.evaluate((q) => {
    const s = /** @type {any} */ (window).cardinal.toScreen(q);
    const c = /** @type {HTMLElement} */ (document.getElementById('stage')).getBoundingClientRect();
    const t = /** @type {HTMLElement} */ (document.querySelector('.view-tools')).getBoundingClientRect();
    const x = c.left + s.x;
    const y = c.top + s.y;
    return Math.hypot(Math.max(t.left - x, 0, x - t.right), Math.max(t.top - y, 0, y - t.bottom));
  }, p);

test('Fit and a drag past the bottom-right corner leave no point under the view’s buttons', async ({ page }) => {
  await openApp(page);
  // A diagonal: fitted to the canvas alone, its end would sit under the buttons.
  await set(page, {
    points: [
      { x: 0, y: 0 },
      { x: 1000, y: 1000 },
    ],
  });
  await page.keyboard.press('f');
  expect(await offTools(page, { x: 1000, y: 1000 })).toBeGreaterThanOrEqual(THEME_RADIUS + 8);
  const box = await canvasBox(page);
  const end = await toPage(page, { x: 1000, y: 1000 });
  await page.mouse.move(end.x, end.y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width + 80, box.y + box.height + 80, { steps: 6 });
  await page.clock.runFor(300);
  await page.mouse.up();
  const dropped = (await state(page)).points[1];
  const at = await toScreen(page, dropped);
  // Its whole handle on the canvas, and off the buttons, where a press grabs it again.
  expect(at.x).toBeLessThanOrEqual(box.width - THEME_RADIUS);
  expect(at.y).toBeLessThanOrEqual(box.height - THEME_RADIUS);
  // 8 px clear of the buttons: the handle's 6 px radius and a little more.
  expect(await offTools(page, dropped)).toBeGreaterThanOrEqual(7.9);
  const grab = await toPage(page, dropped);
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  await page.mouse.move(grab.x - 30, grab.y - 20, { steps: 3 });
  await page.mouse.up();
  const moved = (await state(page)).points[1];
  expect(moved.x).toBeLessThan(dropped.x);
  expect(moved.y).toBeLessThan(dropped.y);
});

test('two fingers pinch about their midpoint and pan with it (CDP touch), adding no point', async ({ browser }) => {
  const context = await browser.newContext({ hasTouch: true, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await openApp(page);
  const before = await state(page);
  const box = await canvasBox(page);
  const cdp = await context.newCDPSession(page);
  /** @param {string} type @param {{x: number, y: number, id: number}[]} points canvas CSS px */
  const touch = (type, points) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p) => ({ ...p, x: box.x + p.x, y: box.y + p.y })) });
  // The first finger lands on empty canvas and moves a little (an edit begins), then the second.
  await touch('touchStart', [{ x: 340, y: 300, id: 1 }]);
  await touch('touchMove', [{ x: 350, y: 300, id: 1 }]);
  await nextFrame(page);
  const under = await toWorld(page, { x: 400, y: 300 });
  await touch('touchStart', [
    { x: 350, y: 300, id: 1 },
    { x: 450, y: 300, id: 2 },
  ]);
  // Spread to twice the distance, and move the midpoint by (+60, +40).
  for (let i = 1; i <= 4; i++) {
    const mid = { x: 400 + 15 * i, y: 300 + 10 * i };
    const half = 50 + 12.5 * i;
    await touch('touchMove', [
      { x: mid.x - half, y: mid.y, id: 1 },
      { x: mid.x + half, y: mid.y, id: 2 },
    ]);
  }
  await touch('touchEnd', []);
  await nextFrame(page);
  const after = await state(page);
  expect(after.camera.zoom).toBeCloseTo(2, 6);
  const back = await toScreen(page, under);
  expect(Math.abs(back.x - 460)).toBeLessThanOrEqual(1);
  expect(Math.abs(back.y - 340)).toBeLessThanOrEqual(1);
  expect(after.points).toEqual(before.points);
  expect(after.canUndo).toBe(false);
  await context.close();
});

test.describe('grid and snapping', () => {
  test('the grid checkbox shows the grid; snapping puts a click on the grid, Ctrl places it freely', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=clear]');
    await page.check('#ctl-showGrid');
    await page.check('#ctl-snap');
    expect((await state(page)).view).toMatchObject({ showGrid: true, snap: true });
    const box = await canvasBox(page);
    // At 100 % the grid is every 20 units.
    await page.mouse.click(box.x + 333, box.y + 277);
    const [p] = (await state(page)).points;
    const world = await toWorld(page, { x: 333, y: 277 });
    expect(p).toEqual({ x: Math.round(world.x / 20) * 20, y: Math.round(world.y / 20) * 20 });
    await page.keyboard.down('Control');
    await page.mouse.click(box.x + 613, box.y + 411);
    await page.keyboard.up('Control');
    const q = (await state(page)).points[1];
    const free = await toWorld(page, { x: 613, y: 411 });
    expect(q.x).toBeCloseTo(free.x, 6);
    expect(q.y).toBeCloseTo(free.y, 6);
  });

  test('a point being added snaps to 15° steps of direction from the previous one', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=clear]');
    await set(page, { points: [{ x: 200, y: 300 }], view: { snap: true } });
    const s = await toScreen(page, { x: 200, y: 300 });
    const box = await canvasBox(page);
    // 200 px right and 5 down: 1.4°, snapped to 0°, the same distance away.
    await page.mouse.click(box.x + s.x + 200, box.y + s.y + 5);
    const [, q] = (await state(page)).points;
    expect(q.y).toBe(300);
    expect(q.x).toBeCloseTo(200 + Math.hypot(200, 5), 6);
    // From that new point: 101 left and 95 down, 136.8°, snapped to 135°.
    await page.mouse.click(box.x + s.x + 100, box.y + s.y + 95);
    const r = (await state(page)).points[2];
    expect(r.x).toBeLessThan(q.x);
    expect(Math.abs(Math.abs(r.x - q.x) - Math.abs(r.y - q.y))).toBeLessThan(1e-9);
    // Far from every 15° ray (7.5° off at 200 px: 26 px from it), the point lands under the
    // pointer, or on the grid when the grid is shown.
    const from = await toScreen(page, r);
    await page.mouse.click(box.x + from.x + 198.3, box.y + from.y + 26.1);
    const free = (await state(page)).points[3];
    const under = await toWorld(page, { x: from.x + 198.3, y: from.y + 26.1 });
    // (The mouse event's coordinates are not exact to the last bits.)
    expect(free.x).toBeCloseTo(under.x, 2);
    expect(free.y).toBeCloseTo(under.y, 2);
    await page.check('#ctl-showGrid');
    const last = await toScreen(page, free);
    // 157.5°, 170 px on: 22 px from the nearest ray.
    await page.mouse.click(box.x + last.x - 157.1, box.y + last.y + 65.1);
    const gridded = (await state(page)).points[4];
    expect([gridded.x % 20, gridded.y % 20].map(Math.abs)).toEqual([0, 0]);
  });

  test('a dragged point snaps into line with another point’s x, and Ctrl lets it go', async ({ page }) => {
    await openApp(page);
    await set(page, {
      points: [
        { x: 200, y: 200 },
        { x: 420, y: 260 },
        { x: 600, y: 420 },
      ],
      view: { snap: true },
    });
    const from = await toPage(page, { x: 600, y: 420 });
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    // 5 px to the right of p₀'s x, far from every y.
    await page.mouse.move(from.x - 395, from.y + 30, { steps: 6 });
    expect((await state(page)).points[2]).toEqual({ x: 200, y: 450 });
    await page.keyboard.down('Control');
    // Ctrl alone, the pointer still: the point lets go of the alignment at once.
    expect((await state(page)).points[2].x).toBeCloseTo(205, 6);
    await page.mouse.move(from.x - 394, from.y + 31);
    const free = (await state(page)).points[2];
    expect(free.x).toBeCloseTo(206, 6);
    await page.keyboard.up('Control');
    await page.mouse.move(from.x - 396, from.y + 30);
    await page.mouse.up();
    expect((await state(page)).points[2]).toEqual({ x: 200, y: 450 });
    // The drag, snapped or not, is one undo step.
    await page.keyboard.press('Control+z');
    expect((await state(page)).points[2]).toEqual({ x: 600, y: 420 });
  });
});

test.describe('snapping while dragging', () => {
  const THREE = [
    { x: 200, y: 200 },
    { x: 420, y: 260 },
    { x: 600, y: 420 },
  ];
  /**
   * Pixels of the stage that are not the background, in the 2 px wide column on the screen x of
   * `x` (world), between world ys y0 and y1.
   * @param {import('@playwright/test').Page} page @param {number} x @param {number} y0 @param {number} y1
   */
  const inkOnColumn = (page, x, y0, y1) =>
    page.evaluate(
      ([wx, a, b]) => {
        const c = /** @type {any} */ (window).cardinal;
        const el = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
        const top = c.toScreen({ x: wx, y: a });
        const bottom = c.toScreen({ x: wx, y: b });
        const { data } = /** @type {CanvasRenderingContext2D} */ (el.getContext('2d')).getImageData(
          Math.round(top.x) - 1,
          Math.round(top.y),
          2,
          Math.round(bottom.y - top.y),
        );
        let ink = 0;
        // The background is #fbfaf7.
        for (let i = 0; i < data.length; i += 4) if (Math.abs(data[i + 1] - 250) + Math.abs(data[i + 2] - 247) > 40) ink++;
        return ink;
      },
      [x, y0, y1],
    );

  test('into line with another point’s y, with its dashed guide drawn, gone when Ctrl is held', async ({ page }) => {
    await openApp(page);
    await set(page, { points: THREE, view: { snap: true, showPolygon: false } });
    const from = await toPage(page, THREE[2]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    // 3 px below p₀'s y and far from every x: the point lines up with p₀, a horizontal guide.
    await page.mouse.move(from.x - 300, from.y - 217, { steps: 6 });
    expect((await state(page)).points[2]).toEqual({ x: 300, y: 200 });
    await nextFrame(page);
    // The guide runs from p₀ (200, 200) to the point at (300, 200): read it over x ∈ [240, 290],
    // clear of the curve leaving p₀.
    const rowInk = () =>
      page.evaluate(() => {
        const c = /** @type {any} */ (window).cardinal;
        const el = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
        const a = c.toScreen({ x: 240, y: 200 });
        const { data } = /** @type {CanvasRenderingContext2D} */ (el.getContext('2d')).getImageData(
          Math.round(a.x),
          Math.round(a.y) - 1,
          50,
          2,
        );
        let ink = 0;
        for (let i = 0; i < data.length; i += 4) if (Math.abs(data[i + 1] - 250) + Math.abs(data[i + 2] - 247) > 40) ink++;
        return ink;
      });
    // Dashes of 4 on 3 over 50 px, in the two rows the 1 px line's antialiasing covers.
    expect(await rowInk()).toBeGreaterThan(30);
    await page.keyboard.down('Control');
    await nextFrame(page);
    expect((await state(page)).points[2].y).toBeCloseTo(203, 6);
    expect(await rowInk()).toBeLessThan(5);
    await page.keyboard.up('Control');
    await page.mouse.up();
    expect((await state(page)).points[2]).toEqual({ x: 300, y: 200 });
    // Released, the guide is gone.
    await nextFrame(page);
    expect(await rowInk()).toBeLessThan(5);
  });

  test('to the grid when it is shown, at the zoom’s spacing, and the vertical guide on x', async ({ page }) => {
    await openApp(page);
    await set(page, {
      points: THREE,
      view: { snap: true, showGrid: true, showPolygon: false },
      camera: { x: 400, y: 300, zoom: 2 },
    });
    const from = await toPage(page, THREE[2]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    // At 200 % the grid is every 10 units: 600 − 37.3 and 420 − 16.7 round to 560 and 400.
    await page.mouse.move(from.x - 74.6, from.y - 33.4, { steps: 4 });
    expect((await state(page)).points[2]).toEqual({ x: 560, y: 400 });
    // 3 px (1.5 units) right of p₁'s x: x lines up with p₁, y stays on the grid.
    const near = await toPage(page, { x: 421.5, y: 331 });
    await page.mouse.move(near.x, near.y, { steps: 4 });
    expect((await state(page)).points[2]).toEqual({ x: 420, y: 330 });
    await nextFrame(page);
    // The guide from p₁ (420, 260) down to (420, 330), drawn over the grid's lines: more ink on
    // that column than with the guide gone.
    const withGuide = await inkOnColumn(page, 420, 275, 320);
    await page.keyboard.down('Control');
    await nextFrame(page);
    const without = await inkOnColumn(page, 420, 275, 320);
    expect(withGuide).toBeGreaterThan(without + 40);
    await page.keyboard.up('Control');
    await page.mouse.up();
    expect((await state(page)).points[2]).toEqual({ x: 420, y: 330 });
  });
});

test.describe('numeric entry', () => {
  test('the selected point’s x and y: Enter or leaving the field applies, as one undo step each', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points;
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await page.keyboard.press(']');
    await nextFrame(page);
    await expect(page.locator('[data-position-field]')).toBeVisible();
    await expect(page.locator('[data-position-field] .label-row')).toHaveText('p₁’s position');
    await expect(page.locator('#ctl-point-x')).toHaveValue(String(Math.round(before[1].x * 100) / 100));
    await page.locator('#ctl-point-x').fill('123.5');
    await page.locator('#ctl-point-x').press('Enter');
    expect((await state(page)).points[1]).toEqual({ x: 123.5, y: before[1].y });
    await page.locator('#ctl-point-y').fill('-40');
    await page.locator('#ctl-point-x').focus();
    expect((await state(page)).points[1]).toEqual({ x: 123.5, y: -40 });
    // (Ctrl+Z in a number field is the field's own undo: the Undo button.)
    await nextFrame(page);
    await page.click('[data-action=undo]');
    expect((await state(page)).points[1]).toEqual({ x: 123.5, y: before[1].y });
    await nextFrame(page);
    await page.click('[data-action=undo]');
    expect((await state(page)).points).toEqual(before);
    // Dragging the point shows its new place in the fields.
    await page.locator('#stage').focus();
    await page.keyboard.press('Shift+ArrowRight');
    await nextFrame(page);
    await expect(page.locator('#ctl-point-x')).toHaveValue(String(Math.round((before[1].x + 10) * 100) / 100));
  });

  test('an invalid value is refused with a translated message, and the point stays', async ({ page }) => {
    await openApp(page, '?lang=zh');
    const before = (await state(page)).points;
    await page.locator('#stage').focus();
    await page.keyboard.press(']');
    await nextFrame(page);
    await page.locator('#ctl-point-x').fill('');
    await page.locator('#ctl-point-x').press('Enter');
    await expect(page.locator('#status')).toContainText('p₀ 的 x 必须是数字：请输入一个数');
    await page.locator('#ctl-point-y').fill('5000000');
    await page.locator('#ctl-point-y').press('Enter');
    await expect(page.locator('#status')).toContainText('5000000');
    await nextFrame(page);
    expect((await state(page)).points).toEqual(before);
    expect((await state(page)).canUndo).toBe(false);
    // The fields spring back to where the point is.
    const x0 = String(Math.round(before[0].x * 100) / 100);
    await expect(page.locator('#ctl-point-x')).toHaveValue(x0);
    await expect(page.locator('#ctl-point-y')).toHaveValue(String(Math.round(before[0].y * 100) / 100));
    // Escape takes typing back: the field shows the point again and leaving it changes nothing.
    await page.locator('#ctl-point-x').fill('777');
    await page.locator('#ctl-point-x').press('Escape');
    await expect(page.locator('#ctl-point-x')).toHaveValue(x0);
    await page.locator('#ctl-point-y').focus();
    await nextFrame(page);
    expect((await state(page)).points).toEqual(before);
    // A value that goes through takes the refusal down: it no longer describes the work.
    await expect(page.locator('#status')).toContainText('5000000');
    await page.locator('#ctl-point-y').fill('123');
    await page.locator('#ctl-point-y').press('Enter');
    expect((await state(page)).points[0].y).toBe(123);
    await expect(page.locator('#status')).toHaveText('');
  });
});

test.describe('several points at once', () => {
  const SIX = [
    { x: 100, y: 300 },
    { x: 220, y: 150 },
    { x: 340, y: 320 },
    { x: 460, y: 160 },
    { x: 580, y: 330 },
    { x: 700, y: 170 },
  ];

  test('Shift+click selects several; dragging one moves them all, as one undo step', async ({ page }) => {
    await openApp(page);
    await set(page, { points: SIX });
    for (const i of [1, 3]) {
      const at = await toPage(page, SIX[i]);
      await page.keyboard.down('Shift');
      await page.mouse.click(at.x, at.y);
      await page.keyboard.up('Shift');
    }
    expect((await state(page)).selected).toBe(3);
    const from = await toPage(page, SIX[3]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x + 30, from.y + 20, { steps: 4 });
    await page.mouse.up();
    const moved = (await state(page)).points;
    expect(moved[1]).toEqual({ x: 250, y: 170 });
    expect(moved[3]).toEqual({ x: 490, y: 180 });
    expect(moved[2]).toEqual(SIX[2]);
    await page.keyboard.press('Control+z');
    expect((await state(page)).points).toEqual(SIX);
  });

  test('Shift+drag on empty canvas draws a box; arrows nudge and Delete removes the selection, one step each', async ({
    page,
  }) => {
    await openApp(page);
    await set(page, { points: SIX });
    const a = await toPage(page, { x: 300, y: 100 });
    const b = await toPage(page, { x: 620, y: 360 });
    await page.keyboard.down('Shift');
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move(b.x, b.y, { steps: 5 });
    await page.mouse.up();
    await page.keyboard.up('Shift');
    // The box added no point: it selected p₂, p₃ and p₄ (what the nudge below moves).
    expect((await state(page)).points).toEqual(SIX);
    await page.locator('#stage').focus();
    await page.keyboard.press('Shift+ArrowRight');
    await page.keyboard.press('ArrowDown');
    const nudged = (await state(page)).points;
    for (const i of [2, 3, 4]) expect(nudged[i]).toEqual({ x: SIX[i].x + 10, y: SIX[i].y + 1 });
    expect(nudged[1]).toEqual(SIX[1]);
    await page.keyboard.press('Delete');
    expect((await state(page)).points).toEqual([SIX[0], SIX[1], SIX[5]]);
    await page.keyboard.press('Control+z');
    expect((await state(page)).points).toEqual(nudged);
    // Ctrl+A then Escape.
    await page.keyboard.press('Control+a');
    await page.keyboard.press('Delete');
    expect((await state(page)).points).toEqual([]);
    await page.keyboard.press('Control+z');
    await page.keyboard.press('Escape');
    await page.keyboard.press('Delete');
    expect((await state(page)).points).toHaveLength(6);
  });

  test('copy in one tab, paste in another: the same JSON as the file export, inserted after the selection and visible', async ({
    browser,
  }) => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    const one = await context.newPage();
    await openApp(one);
    await set(one, { points: SIX });
    await one.locator('#stage').focus();
    await one.keyboard.press(']');
    await one.keyboard.press(']');
    await one.keyboard.down('Shift');
    const third = await toPage(one, SIX[2]);
    await one.mouse.click(third.x, third.y);
    await one.keyboard.up('Shift');
    // After a click on a checkbox the keys are still the points': only a text field takes them.
    await one.locator('#ctl-showGrid').click();
    await one.keyboard.press('Control+c');
    await expect(one.locator('#status')).toContainText('Copied 2 points');
    const copied = await one.evaluate(() => navigator.clipboard.readText());
    const json = JSON.parse(copied);
    expect(json).toMatchObject({ format: 'cardinal-path-studio', version: 6, points: [SIX[1], SIX[2]] });
    // Everything but the points is the file export's, field for field.
    const file = JSON.parse((await one.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('json'))).text);
    expect({ ...json, points: [] }).toEqual({ ...file, points: [] });

    const two = await context.newPage();
    await openApp(two);
    const before = (await state(two)).points;
    await two.locator('#stage').focus();
    await two.keyboard.press('Home');
    await two.keyboard.press('Control+v');
    await expect.poll(async () => (await state(two)).points.length).toBe(before.length + 2);
    const after = await state(two);
    expect(after.points[0]).toEqual(before[0]);
    // Inserted after p₀, the selection, offset by 24 px on screen at 100 %.
    expect(after.points[1]).toEqual({ x: SIX[1].x + 24, y: SIX[1].y + 24 });
    expect(after.points[2]).toEqual({ x: SIX[2].x + 24, y: SIX[2].y + 24 });
    expect(after.selected).toBe(2);
    expect(after.selection).toEqual([1, 2]);
    expect(await allOnScreen(two)).toBe(true);
    await expect(two.locator('#status')).toContainText('Pasted 2 points');
    // Pasted again, the copies go one offset further: none hides another.
    await two.keyboard.press('Control+v');
    await expect.poll(async () => (await state(two)).points.length).toBe(before.length + 4);
    const again = await state(two);
    expect(again.points[3]).toEqual({ x: SIX[1].x + 48, y: SIX[1].y + 48 });
    expect(again.selection).toEqual([3, 4]);
    await two.keyboard.press('Control+z');
    await two.keyboard.press('Control+z');
    expect((await state(two)).points).toEqual(before);
    // Looking far away, the copies would not be seen 24 px on: they are centred in the view.
    await set(two, { camera: { x: 5000, y: -3000, zoom: 2 } });
    await two.locator('#stage').focus();
    await two.keyboard.press('Control+v');
    await expect.poll(async () => (await state(two)).points.length).toBe(before.length + 2);
    const far = await state(two);
    const [a, b] = far.selection.map((/** @type {number} */ i) => far.points[i]);
    expect(far.selection).toHaveLength(2);
    expect((a.x + b.x) / 2).toBeCloseTo(5000, 9);
    expect((a.y + b.y) / 2).toBeCloseTo(-3000, 9);
    expect(b.x - a.x).toBeCloseTo(SIX[2].x - SIX[1].x, 9);
    expect(far.camera).toEqual({ x: 5000, y: -3000, zoom: 2 });
    await two.keyboard.press('Control+z');
    expect((await state(two)).points).toEqual(before);
    // With nothing selected, Ctrl+C says there is nothing to copy.
    await two.locator('#stage').focus();
    await two.keyboard.press('Escape');
    await two.keyboard.press('Control+c');
    await expect(two.locator('#status')).toContainText('Nothing to copy');
    // Pasting something else is refused, saying so, and changes nothing.
    await two.evaluate(() => navigator.clipboard.writeText('not points'));
    await two.locator('#stage').focus();
    await two.keyboard.press('Control+v');
    await expect(two.locator('#status')).toContainText('the clipboard holds no points');
    expect((await state(two)).points).toEqual(before);
    await context.close();
  });
});

test('with the hand on, a double-click or right-click deletes nothing and the curve is not highlighted', async ({ page }) => {
  await openApp(page);
  const before = (await state(page)).points;
  await page.click('[data-action="view.hand"]');
  const at = await toPage(page, before[2]);
  await page.mouse.dblclick(at.x, at.y);
  await page.mouse.click(at.x, at.y, { button: 'right' });
  expect((await state(page)).points).toEqual(before);
  // The middle of segment 1, on the curve: highlighted without the hand, not with it.
  const mid = await pointOnCurve(page, 1, 0.5);
  const m = await toPage(page, mid);
  await page.mouse.move(m.x, m.y);
  expect((await state(page)).hoverSegment).toBe(-1);
  await page.click('[data-action="view.hand"]');
  await page.mouse.move(m.x + 1, m.y);
  expect((await state(page)).hoverSegment).toBe(1);
});
