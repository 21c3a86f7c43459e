// The timing in the browser: the car follows each profile on a paused clock, the panel edits it
// as undoable work, and the plots and ticks show it.
import { expect, nextFrame, openApp, state, test } from './fixtures.js';

/** @param {import('@playwright/test').Page} page */
const car = async (page) => (await state(page)).car;
/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
const set = (page, partial) => page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);

/**
 * CSS ease-in-out, cubic-bezier(0.42, 0, 0.58, 1), from its definition: x(s) and y(s) are the
 * Bézier's coordinates, and the output at input x is y at the s where x(s) = x (bisection, so
 * nothing of the app's own solver is used).
 * @param {number} x ∈ [0, 1]
 */
function easeInOut(x) {
  const bez = (/** @type {number} */ a, /** @type {number} */ b, /** @type {number} */ s) =>
    3 * a * s * (1 - s) ** 2 + 3 * b * s * s * (1 - s) + s ** 3;
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 80; i++) {
    const mid = (lo + hi) / 2;
    if (bez(0.42, 0.58, mid) < x) lo = mid;
    else hi = mid;
  }
  return bez(0, 1, (lo + hi) / 2);
}

test.describe('the car follows the timing', () => {
  test('eased, 4 s ease-in-out: at 1, 2 and 3 s it is at the CSS easing’s distance (±1 px)', async ({ page }) => {
    await openApp(page);
    await set(page, { car: { timing: { kind: 'eased', duration: 4, easing: 'ease-in-out' }, loop: 'once', fraction: 0 } });
    expect((await car(page)).duration).toBe(4);
    // The clock is paused: after play, the first frame starts the car's time (dt = 0 there).
    await page.click('[data-action=play]');
    await page.clock.runFor(16);
    const began = (await car(page)).time;
    expect(began).toBe(0);
    let ran = 16;
    for (const t of [1, 2, 3]) {
      await page.clock.runFor(t * 1000 - ran);
      ran = t * 1000;
      const c = await car(page);
      // The car's own time follows the clock within a frame…
      expect(Math.abs(c.time - (t - 0.016))).toBeLessThanOrEqual(1 / 60 + 1e-9);
      // …and where it is matches the spec's easing at that time within 1 px.
      expect(Math.abs(c.distance - c.length * easeInOut(c.time / 4))).toBeLessThanOrEqual(1);
    }
    const half = await car(page);
    expect(half.timing).toEqual({ kind: 'eased', duration: 4, easing: 'ease-in-out' });
    await page.clock.runFor(1500);
    expect(await car(page)).toMatchObject({ playing: false, fraction: 1, time: 4 });
  });

  test('keys: a lap of the racetrack takes the closed-form time, ±1 frame', async ({ page }) => {
    await openApp(page);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('racetrack'));
    const n = (await state(page)).points.length;
    const speeds = Array.from({ length: n }, (_, i) => 120 + 80 * (i % 3));
    await set(page, { car: { timing: { kind: 'keys', speeds }, loop: 'once', fraction: 0 } });
    // ∫ ds / v for v linear between knots: Δ · ln(b / a) / (b − a) a stretch (Δ / a when b = a).
    const expected = await page.evaluate(async (v) => {
      const { createPath } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const path = createPath(s.points, s);
      let total = 0;
      // closed: the last stretch runs from the last point back to the first
      for (let i = 0; i < path.spline.segments; i++) {
        const d0 = path.distanceAt(i, 0);
        const d1 = i + 1 < path.spline.segments ? path.distanceAt(i + 1, 0) : path.length;
        const [a, b] = [v[i], v[(i + 1) % v.length]];
        total += a === b ? (d1 - d0) / a : ((d1 - d0) * Math.log(b / a)) / (b - a);
      }
      return total;
    }, speeds);
    expect((await car(page)).duration).toBeCloseTo(expected, 6);
    await page.click('[data-action=play]');
    // After the first frame (which starts the car's clock), the car's time follows the page's
    // clock within a frame all the way round, and the lap ends when it reaches the closed form.
    await page.clock.runFor(100);
    const start = await car(page);
    let ran = 0;
    while (ran + 500 < expected * 1000 - 300) {
      await page.clock.runFor(500);
      ran += 500;
      expect(Math.abs((await car(page)).time - start.time - ran / 1000)).toBeLessThanOrEqual(1 / 60 + 1e-6);
    }
    while ((await car(page)).playing && ran < 60000) {
      await page.clock.runFor(16);
      ran += 16;
    }
    const end = await car(page);
    expect(end.time).toBeCloseTo(expected, 6);
    // it stopped in the frame the lap was due in (found within the 16 ms steps taken)
    expect(Math.abs(start.time + ran / 1000 - expected)).toBeLessThanOrEqual(1 / 60 + 0.016 + 1e-6);
    expect((await car(page)).fraction).toBe(1);
  });

  test('limits on the zig-zag: on its tightest turn the measured speed is √(maxLateral / κ) within 2 %', async ({ page }) => {
    await openApp(page);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('zigzag'));
    // Lateral acceleration the only limit that binds on the turns: fast, with hard brakes.
    const limits = { kind: 'limits', maxSpeed: 5000, maxLateral: 600, maxAccel: 100000, maxDecel: 100000 };
    await set(page, { car: { timing: limits, loop: 'once', fraction: 0 } });
    const turn = await page.evaluate(async () => {
      const { createPath } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      const path = createPath(s.points, s);
      let best = { d: 0, k: 0 };
      for (let i = 1; i < 20000; i++) {
        const d = (path.length * i) / 20000;
        const k = Math.abs(path.curvatureAt(d));
        if (k > best.k) best = { d, k };
      }
      return { ...best, length: path.length };
    });
    const bound = Math.sqrt(600 / turn.k);
    await page.click('[data-action=play]');
    let nearest = { gap: Infinity, speed: 0, limit: '' };
    for (let ran = 0; ran < 30000; ran += 16) {
      await page.clock.runFor(16);
      const c = await car(page);
      if (!c.playing) break;
      const gap = Math.abs(c.distance - turn.d);
      if (gap < nearest.gap && c.actualSpeed > 0) nearest = { gap, speed: c.actualSpeed, limit: c.limit };
    }
    // The speed measured over a frame (≈ bound / 60 px) around the turn's apex
    expect(nearest.gap).toBeLessThan(bound / 60);
    expect(Math.abs(nearest.speed - bound) / bound).toBeLessThanOrEqual(0.02);
    expect(nearest.limit).toBe('lateral');
  });

  test('ping-pong replays the timing backwards on the way back, the car turned round', async ({ page }) => {
    await openApp(page);
    await set(page, { car: { timing: { kind: 'eased', duration: 2, easing: 'ease-in' }, loop: 'pingpong', fraction: 0 } });
    await page.click('[data-action=play]');
    await page.clock.runFor(2016 + 500);
    const back = await car(page);
    expect(back.direction).toBe(-1);
    expect(back.time).toBeGreaterThan(0.45);
    expect(back.time).toBeLessThan(0.55);
    // 0.5 s into the return leg: where the outbound pass was 0.5 s before its end
    const outbound = await page.evaluate(
      ({ t }) => {
        const bez = (/** @type {number} */ a, /** @type {number} */ b, /** @type {number} */ s) =>
          3 * a * s * (1 - s) ** 2 + 3 * b * s * s * (1 - s) + s ** 3;
        let lo = 0;
        let hi = 1;
        for (let i = 0; i < 80; i++) {
          const mid = (lo + hi) / 2;
          if (bez(0.42, 1, mid) < t) lo = mid;
          else hi = mid;
        }
        return bez(0, 1, (lo + hi) / 2);
      },
      { t: (2 - back.time) / 2 },
    );
    expect(Math.abs(back.distance - back.length * outbound)).toBeLessThanOrEqual(1);
    // it faces back along the path
    const ahead = await page.evaluate(async (d) => {
      const { createPath } = await import('/src/spline/index.js');
      const s = /** @type {any} */ (window).cardinal.getState();
      return createPath(s.points, s).pointAt(d).angle;
    }, back.distance);
    expect(Math.cos(back.angle - ahead)).toBeCloseTo(-1, 6);
  });
});

test.describe('the Timing panel', () => {
  test('the kind and its settings are undoable edits of the work, and the car keeps its place', async ({ page }) => {
    await openApp(page);
    await page.locator('#car-progress').fill('0.3');
    await nextFrame(page);
    await page.locator('#timing-kind').selectOption('eased');
    await nextFrame(page);
    await expect(page.locator('#timing-duration')).toBeVisible();
    await expect(page.locator('#car-speed')).toBeHidden();
    await page.locator('#timing-duration').fill('6');
    await page.locator('#timing-duration').press('Enter');
    await nextFrame(page);
    let c = await car(page);
    expect(c.timing).toEqual({ kind: 'eased', duration: 6, easing: 'ease-in-out' });
    expect(c.duration).toBe(6);
    expect(c.fraction).toBeCloseTo(0.3, 9);
    await page.click('[data-action=undo]');
    await nextFrame(page);
    c = await car(page);
    expect(c.timing).toEqual({ kind: 'eased', duration: 4, easing: 'ease-in-out' });
    await page.click('[data-action=undo]');
    await nextFrame(page);
    c = await car(page);
    expect(c.timing).toEqual({ kind: 'constant', speed: 200 });
    expect(c.fraction).toBeCloseTo(0.3, 9);
    await expect(page.locator('#timing-kind')).toHaveValue('constant');
  });

  test('a refused value says why in the page’s language and changes nothing', async ({ page }) => {
    await openApp(page, '?lang=zh');
    await set(page, { car: { timing: { kind: 'limits' } } });
    await nextFrame(page);
    await page.locator('#timing-maxLateral').fill('-5');
    await page.locator('#timing-maxLateral').press('Enter');
    await nextFrame(page);
    await expect(page.locator('#status')).toContainText('横向加速度上限');
    expect((await car(page)).timing.maxLateral).toBe(800);
    await expect(page.locator('#timing-maxLateral')).toHaveValue('800');
    const refused = await page.evaluate(() => {
      try {
        /** @type {any} */ (window).cardinal.setState({ car: { timing: { kind: 'eased', easing: 'cubic-bezier(2, 0, 1, 1)' } } });
        return '';
      } catch (e) {
        return String(/** @type {Error} */ (e).message);
      }
    });
    expect(refused).toBe('easing: cubic-bezier x1 must be in [0, 1], got 2');
    expect((await car(page)).timing.kind).toBe('limits');
  });

  test('the easing picker: a named curve in one click, a handle dragged makes a cubic-bezier', async ({ page }) => {
    await openApp(page);
    await set(page, { car: { timing: { kind: 'eased' } } });
    await nextFrame(page);
    await page.click('.easing-choice[data-easing="ease-out"]');
    await nextFrame(page);
    expect((await car(page)).timing.easing).toBe('ease-out');
    await expect(page.locator('.easing-choice[data-easing="ease-out"]')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('#timing-easing')).toHaveValue('ease-out');
    // ease-out is cubic-bezier(0, 0, 0.58, 1): drag its second handle to about (0.3, 1.2)
    const handle = page.locator('.easing-handle[data-handle="2"]');
    const from = await handle.boundingBox();
    const frame = await page.locator('.easing-frame').boundingBox();
    if (!from || !frame) throw new Error('no picker');
    await page.mouse.move(from.x + from.width / 2, from.y + from.height / 2);
    await page.mouse.down();
    await page.mouse.move(frame.x + 0.3 * frame.width, frame.y - 0.2 * frame.height, { steps: 5 });
    await page.mouse.up();
    await nextFrame(page);
    const easing = (await car(page)).timing.easing;
    const [x1, y1, x2, y2] = /cubic-bezier\(([^)]*)\)/.exec(easing)?.[1].split(',').map(Number) ?? [];
    expect([x1, y1]).toEqual([0, 0]);
    expect(x2).toBeCloseTo(0.3, 1);
    expect(y2).toBeCloseTo(1.2, 1);
    // the arrow keys move a focused handle by 0.01
    await handle.focus();
    await page.keyboard.press('ArrowLeft');
    await nextFrame(page);
    expect((await car(page)).timing.easing).toBe(`cubic-bezier(0, 0, ${Math.round((x2 - 0.01) * 100) / 100}, ${y2})`);
    // the drag and the nudge were one step; the click on a named curve one of its own
    await page.click('[data-action=undo]');
    await nextFrame(page);
    expect((await car(page)).timing.easing).toBe('ease-out');
    await page.click('[data-action=undo]');
    await nextFrame(page);
    expect((await car(page)).timing).toEqual({ kind: 'eased', duration: 4, easing: 'ease-in-out' });
  });

  test('keys: the selected point’s own speed, and each knot’s speed on the canvas', async ({ page }) => {
    await openApp(page);
    await set(page, { car: { timing: { kind: 'keys', speed: 150 } } });
    await nextFrame(page);
    // Nothing selected: the field says how to give a point its own speed.
    await expect(page.locator('[data-timing="knotSpeed"] > .hint')).toBeVisible();
    const p = (await state(page)).points[1];
    const at = await page.evaluate((q) => /** @type {any} */ (window).cardinal.toScreen(q), p);
    const box = await page.locator('#stage').boundingBox();
    if (!box) throw new Error('no stage');
    await page.mouse.click(box.x + at.x, box.y + at.y);
    await nextFrame(page);
    expect((await state(page)).selected).toBe(1);
    await page.locator('#timing-knot-speed-number').fill('420');
    await page.locator('#timing-knot-speed-number').press('Enter');
    await nextFrame(page);
    const c = await car(page);
    expect(c.timing.speeds[1]).toBe(420);
    expect(c.timing.speeds[0]).toBe(150);
    expect((await state(page)).points[1].speed).toBe(420);
    await page.click('[data-action="knot.speed.reset"]');
    await nextFrame(page);
    expect((await car(page)).timing.speeds[1]).toBe(150);
  });
});

test.describe('seeing the timing', () => {
  test('plots, equal-time ticks and speed colours on the zig-zag under limits (screenshots)', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 900 });
    await openApp(page);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('zigzag'));
    await set(page, {
      view: { showTimeTicks: true, tickStep: 0.25, showSpeed: true },
      car: { timing: { kind: 'limits' }, loop: 'once', fraction: 0 },
    });
    await page.click('[data-action=play]');
    await page.clock.runFor(3000);
    await page.click('[data-action=play]');
    await nextFrame(page);
    await expect(page.locator('#stage')).toHaveScreenshot('timing-ticks-speed.png');
    const plots = page.locator('.plots');
    await plots.scrollIntoViewIfNeeded();
    await expect(plots).toHaveScreenshot('timing-plots.png');
    // a click on s(t) at its middle puts the car at about half the duration
    const c = await car(page);
    const dist = await page.locator('#distance-plot').boundingBox();
    if (!dist) throw new Error('no plot');
    await page.mouse.click(dist.x + 40 + (dist.width - 50) / 2, dist.y + dist.height / 2);
    await nextFrame(page);
    const moved = await car(page);
    // the axis runs over whole ticks past the duration, so half the box is half the axis
    expect(moved.time).toBeGreaterThan(0);
    expect(moved.time).not.toBeCloseTo(c.time, 2);
  });
});
