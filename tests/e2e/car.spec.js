import { expect, nextFrame, openApp, state, test } from './fixtures.js';

/** @param {import('@playwright/test').Page} page */
const car = async (page) => (await state(page)).car;

test.describe('the car', () => {
  test('sits on the example, and after play and 2 s it is where the speed says', async ({ page }) => {
    await openApp(page);
    const start = await car(page);
    expect(start).toMatchObject({ distance: 0, playing: false, speed: 200, loop: 'loop', mode: 'arc' });
    expect(start.length).toBeGreaterThan(800);
    for (const key of ['x', 'y', 'angle']) expect(Number.isFinite(start[key])).toBe(true);
    await page.click('[data-action=play]');
    await page.clock.runFor(2000);
    const after = await car(page);
    expect(after.playing).toBe(true);
    // 200 px/s for 2 s, give or take the frame in flight
    expect(after.distance).toBeGreaterThan(400 - 200 / 30);
    expect(after.distance).toBeLessThan(400 + 200 / 30);
    await expect(page.locator('[data-action=play]')).toHaveText('Pause');
  });

  test('pause stops it, and Space plays and pauses', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=play]');
    await page.clock.runFor(500);
    await page.click('[data-action=play]');
    const paused = await car(page);
    expect(paused.playing).toBe(false);
    await page.clock.runFor(1000);
    expect((await car(page)).distance).toBe(paused.distance);
    await page.locator('#stage').focus();
    await page.keyboard.press(' ');
    await page.clock.runFor(500);
    expect((await car(page)).distance).toBeGreaterThan(paused.distance + 80);
    await page.keyboard.press(' ');
    expect((await car(page)).playing).toBe(false);
  });

  test('pressing play twice does not double the speed', async ({ page }) => {
    await openApp(page);
    await page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      c.play();
      c.play();
      c.setState({ car: { playing: true } });
    });
    await page.clock.runFor(1000);
    const { distance } = await car(page);
    expect(distance).toBeGreaterThan(190);
    expect(distance).toBeLessThan(210);
  });

  test('the scrubber moves it, and the speed slider changes its speed', async ({ page }) => {
    await openApp(page);
    await page.locator('#car-progress').fill('0.5');
    await nextFrame(page);
    const mid = await car(page);
    expect(mid.distance / mid.length).toBeCloseTo(0.5, 2);
    await page.locator('#car-speed').fill('500');
    await page.click('[data-action=play]');
    await page.clock.runFor(1000);
    const after = await car(page);
    expect(after.speed).toBe(500);
    expect(after.distance - mid.distance).toBeGreaterThan(480);
    expect(after.distance - mid.distance).toBeLessThan(520);
    await expect(page.locator('[data-readout=car]')).toContainText('px/s');
  });

  test('ping-pong turns around at the end, loop starts over', async ({ page }) => {
    await openApp(page);
    await page.locator('#car-loop').selectOption('pingpong');
    await page.locator('#car-speed').fill('1000');
    await page.locator('#car-progress').fill('0.9');
    await page.click('[data-action=play]');
    await page.clock.runFor(1000);
    const back = await car(page);
    expect(back.direction).toBe(-1);
    await page.click('[data-action=play]');
    await page.locator('#car-loop').selectOption('loop');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0.95 } }));
    // direction stays −1 from ping-pong: loop mode then drives backwards through the start
    await page.click('[data-action=reset]');
    await page.locator('#car-progress').fill('0.95');
    await page.click('[data-action=play]');
    await page.clock.runFor(500);
    const looped = await car(page);
    expect(looped.playing).toBe(true);
    expect(looped.distance).toBeLessThan(looped.length * 0.5);
  });

  test('a hidden tab does not make it jump', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=play]');
    await page.clock.runFor(500);
    const before = await car(page);
    await page.evaluate(() => {
      Object.defineProperty(document, 'visibilityState', { value: 'hidden', configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await page.clock.runFor(5000);
    await page.evaluate(() => {
      Object.defineProperty(document, 'visibilityState', { value: 'visible', configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    });
    await page.clock.runFor(100);
    const after = await car(page);
    // at most one clamped step (0.1 s) beyond the 0.1 s that ran after the return
    expect(after.distance - before.distance).toBeLessThanOrEqual(200 * 0.25);
  });

  test('editing the path keeps the car on the new curve at the same fraction', async ({ page }) => {
    await openApp(page);
    await page.locator('#car-progress').fill('0.4');
    await nextFrame(page);
    await page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      const s = c.getState();
      c.setState({ points: s.points.map((p) => ({ x: p.x, y: p.y + 40 })) });
    });
    await nextFrame(page);
    const after = await car(page);
    expect(after.distance / after.length).toBeCloseTo(0.4, 6);
  });

  test('the lab mode is there, and its speed is not flat', async ({ page }) => {
    await openApp(page);
    await page.locator('#car-mode').selectOption('lab');
    await page.click('[data-action=play]');
    const speeds = [];
    for (let i = 0; i < 40; i++) {
      await page.clock.runFor(50);
      speeds.push((await car(page)).actualSpeed);
    }
    const moving = speeds.filter((v) => v > 0);
    expect(Math.max(...moving) / Math.min(...moving)).toBeGreaterThan(1.2);
    expect((await car(page)).mode).toBe('lab');
  });

  test('a screenshot of the car mid-path on the example', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=play]');
    await page.clock.runFor(2500);
    await page.click('[data-action=play]');
    await nextFrame(page);
    await expect(page).toHaveScreenshot('car-mid-path.png');
  });
});

test.describe('the car playing over a picture drawn once', () => {
  test('each frame shows what a still frame at the same place shows, words over the car included', async ({ page }) => {
    await openApp(page);
    // Words over the car's road (numbers, a legend), the curve's overlays under it.
    await page.evaluate(() =>
      /** @type {any} */ (window).cardinal.setState({
        view: { showNumbers: true, compare: true, showPolygon: true, showGrid: true, showPhantoms: true },
        // Fast, so that a frame's car lies outside the last frame's box: what it leaves must go.
        car: { size: 90, speed: 1000 },
      }),
    );
    await nextFrame(page);
    // The canvas's pixels, kept in the page under a name (a frame is 3.7 MB: compared there too).
    const snap = (/** @type {string} */ name) =>
      page.evaluate((n) => {
        const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
        const all = /** @type {any} */ (window).__pixels ?? /** @type {any} */ (window.__pixels = {});
        all[n] = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d')).getImageData(0, 0, c.width, c.height).data;
      }, name);
    const compare = (/** @type {string} */ a, /** @type {string} */ b) => page.evaluate(differ, [a, b]);
    await snap('still');
    await page.click('[data-action=play]');
    /** @type {number[][]} */
    const differences = [];
    for (const ms of [50, 400, 900]) {
      // Frames of the car driving: the picture copied back where it was, the car where it is.
      await page.clock.runFor(ms);
      await snap('playing');
      await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
      await nextFrame(page);
      // The same place, drawn whole (a stopped car's frame is drawn straight onto the canvas).
      await snap('stopped');
      differences.push(await compare('playing', 'stopped'));
      await page.evaluate(() => /** @type {any} */ (window).cardinal.play());
      await nextFrame(page);
    }
    // The car did move: the last frame differs from the first where the car was and is.
    const [moved] = await compare('still', 'stopped');
    expect(moved).toBeGreaterThan(500);
    expect(differences).toEqual([
      [0, 0],
      [0, 0],
      [0, 0],
    ]);
  });
});

/**
 * In the page: of two kept frames, the pixels where some channel differs by more than 3 levels,
 * and the largest difference of the others.
 * @param {[string, string]} names
 */
function differ([x, y]) {
  const all = /** @type {any} */ (window).__pixels;
  const a = all[x];
  const b = all[y];
  let count = 0;
  let largest = 0;
  for (let i = 0; i < a.length; i += 4) {
    const d = Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2]));
    if (d > 3) count++;
    else largest = Math.max(largest, d);
  }
  return [count, largest];
}
