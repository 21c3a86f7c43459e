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
