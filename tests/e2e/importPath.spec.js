// Import in the page: an SVG path (from a script, a file, a drop or pasted) and a sketched stroke
// become the work's knots as one undoable edit within the tolerance they report; bad input is
// refused with the page's message, changing nothing.
import { createPath } from '../../src/spline/index.js';
import { expect, nextFrame, openApp, state, test } from './fixtures.js';

const SHAPES = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 600 400">
  <defs><path id="unused" d="M 0 0 L 5 5"/></defs>
  <g transform="translate(300 0)"><path id="wave" d="M 0 200 q 50 -120 100 0 t 100 0"/></g>
  <circle id="ring" cx="150" cy="200" r="90"/>
</svg>`;

/** The farthest a point of `from` is from the polyline `line` ([x0, y0, …]), brute force. */
function farthestFrom(from, line) {
  let worst = 0;
  for (const p of from) {
    let best = Infinity;
    for (let j = 0; j + 3 < line.length; j += 2) {
      const [ax, ay, bx, by] = [line[j], line[j + 1], line[j + 2], line[j + 3]];
      const [dx, dy] = [bx - ax, by - ay];
      const l2 = dx * dx + dy * dy;
      const u = l2 > 0 ? Math.min(1, Math.max(0, ((p.x - ax) * dx + (p.y - ay) * dy) / l2)) : 0;
      best = Math.min(best, Math.hypot(p.x - ax - u * dx, p.y - ay - u * dy));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

/** The fit the status line reports: knots, and the deviation in px. @param {string} text */
function reported(text) {
  const m = /(\d+) knots, max deviation ([\d.]+) px/.exec(text);
  if (!m) throw new Error(`no fit in "${text}"`);
  return { knots: Number(m[1]), deviation: Number(m[2]) };
}

test('cardinal.importPath fits a path as one undoable edit, and refuses a bad one changing nothing', async ({ page }) => {
  await openApp(page);
  const before = await state(page);
  const result = await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.importPath('M 100 200 A 100 100 0 1 0 300 200 A 100 100 0 1 0 100 200 Z', {
      tolerance: 1,
    }),
  );
  expect(result.knots).toBeGreaterThanOrEqual(4);
  expect(result.knots).toBeLessThanOrEqual(20);
  expect(result.maxDeviation).toBeLessThanOrEqual(1);
  await nextFrame(page);
  const after = await state(page);
  expect(after.points).toHaveLength(result.knots);
  expect(after.closed).toBe(true);
  // Every knot on the circle it came from.
  for (const p of after.points) expect(Math.abs(Math.hypot(p.x - 200, p.y - 200) - 100)).toBeLessThan(1);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
  expect((await state(page)).points).toEqual(before.points);

  const refused = await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.importPath('M 10 10 L 20 X 30').then(
      () => '',
      (e) => String(e.message),
    ),
  );
  expect(refused).toBe('the path cannot be read at character 14: param should start with 0..9 or `.`');
  expect((await state(page)).points).toEqual(before.points);
});

test('an SVG file’s chosen shape is imported from the dialog, its transform applied, within the tolerance it reports', async ({
  page,
}) => {
  await openApp(page);
  const before = await state(page);
  await page.click('[data-action="importPath.open"]');
  await page.setInputFiles('#import-svg-file', { name: 'shapes.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(SHAPES) });
  await expect(page.locator('#import-shape option')).toHaveText([/^#wave — /, /^#ring — /]);
  await page.selectOption('#import-shape', '1');
  await page.fill('#import-tolerance', '0.5');
  await page.locator('#import-tolerance').dispatchEvent('change');
  await page.clock.runFor(300);
  await expect(page.locator('#import-result')).toHaveText(/^\d+ knots, max deviation 0\.\d\d px/);
  const shown = reported(await page.textContent('#import-result'));
  await page.click('[data-action="import.apply"]');
  await nextFrame(page);
  await expect(page.locator('#import-dialog')).not.toBeVisible();
  await expect(page.locator('#status')).toHaveText(/^Imported shapes\.svg #ring: \d+ knots.*tolerance 0\.5 px.* in Recent$/);
  expect(reported(await page.textContent('#status'))).toEqual(shown);
  const after = await state(page);
  expect(after.closed).toBe(true);
  expect(after.points).toHaveLength(shown.knots);
  // The whole curve near the true circle, and every knot on it.
  const path = createPath(after.points, { tension: after.tension, closed: true });
  for (let i = 0; i < 400; i++) {
    const p = path.pointAt((path.length * i) / 400);
    expect(Math.abs(Math.hypot(p.x - 150, p.y - 200) - 90)).toBeLessThanOrEqual(shown.deviation + 0.01);
  }
  // The view fits what came in: every knot on the canvas.
  const size = await page.evaluate(() => ({
    w: document.getElementById('stage').clientWidth,
    h: document.getElementById('stage').clientHeight,
  }));
  for (const p of after.points) {
    const s = await page.evaluate((q) => /** @type {any} */ (window).cardinal.toScreen(q), p);
    expect(s.x).toBeGreaterThan(0);
    expect(s.x).toBeLessThan(size.w);
    expect(s.y).toBeGreaterThan(0);
    expect(s.y).toBeLessThan(size.h);
  }
  await page.keyboard.press('Control+z');
  expect((await state(page)).points).toEqual(before.points);
});

/**
 * Drops an SVG file on the canvas, as a user dragging it from the desktop would.
 * @param {import('@playwright/test').Page} page @param {string} text the file's content @param {string} name
 */
function dropSvg(page, text, name) {
  return page.evaluate(
    ({ text, name }) => {
      const data = new DataTransfer();
      data.items.add(new File([text], name, { type: 'image/svg+xml' }));
      document
        .getElementById('stage')
        .dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    },
    { text, name },
  );
}

test('a dropped SVG file opens the dialog with its shapes; a bad pasted path is refused in the page’s language', async ({
  page,
}) => {
  await openApp(page, '?lang=zh');
  const before = await state(page);
  await dropSvg(page, SHAPES, 'drop.svg');
  await expect(page.locator('#import-dialog')).toBeVisible();
  await expect(page.locator('#import-shape option')).toHaveCount(2);
  await page.fill('#import-d', 'M 10 10 L 20 30 X 30');
  await page.clock.runFor(300);
  await expect(page.locator('#import-result')).toHaveText(
    '无法导入：路径在第 17 个字符处无法读取：“X”不是路径命令（M、L、H、V、C、S、Q、T、A 或 Z）。',
  );
  await expect(page.locator('[data-action="import.apply"]')).toBeDisabled();
  // The dialog has the keyboard: the canvas's keys do not act behind it.
  await page.focus('[data-action="import.cancel"]');
  await page.keyboard.press('p');
  await page.keyboard.press('+');
  await expect(page.locator('[data-action="view.sketch"]')).toHaveAttribute('aria-pressed', 'false');
  expect((await state(page)).camera.zoom).toBe(before.camera.zoom);
  await page.keyboard.press('Escape');
  await expect(page.locator('#import-dialog')).not.toBeVisible();
  expect((await state(page)).points).toEqual(before.points);
});

test('an SVG dropped before the panel is built still opens the import dialog', async ({ page }) => {
  // The panel is built after the first frame; here nothing has been drawn yet (the clock is still).
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto('/?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  expect(await page.locator('#import-dialog').count()).toBe(0);
  await dropSvg(page, SHAPES, 'early.svg');
  await expect(page.locator('#import-dialog')).toBeVisible();
  await expect(page.locator('#import-shape option')).toHaveCount(2);
});

test('a sketched stroke becomes knots within the tolerance on screen, at any zoom, as one undo step', async ({ page }) => {
  await openApp(page);
  const before = await state(page);
  await page.keyboard.press('+');
  await page.keyboard.press('p');
  await expect(page.locator('[data-action="view.sketch"]')).toHaveAttribute('aria-pressed', 'true');
  const box = await page.locator('#stage').boundingBox();
  const at = (i) => ({ x: box.x + 150 + 3 * i, y: box.y + 300 + 120 * Math.sin(i / 25) + ((i * 7) % 3) - 1 });
  const stroke = [];
  await page.mouse.move(at(0).x, at(0).y);
  await page.mouse.down();
  for (let i = 0; i <= 150; i++) {
    await page.mouse.move(at(i).x, at(i).y);
    stroke.push(at(i));
  }
  await page.mouse.up();
  await nextFrame(page);
  const shown = reported(await page.textContent('#status'));
  expect(await page.textContent('#status')).toMatch(/^Sketched: .* on screen \(tolerance 3 px\)/);
  const after = await state(page);
  expect(after.points).toHaveLength(shown.knots);
  expect(shown.knots).toBeLessThan(30);
  expect(after.camera.zoom).toBeGreaterThan(1);
  // Both ways, on screen: the curve near the stroke and the stroke near the curve.
  const path = createPath(after.points, { tension: after.tension });
  const curve = [];
  for (let i = 0; i <= 600; i++) curve.push(path.pointAt((path.length * i) / 600));
  const onScreen = await page.evaluate(
    ([pts, r]) =>
      pts.map((p) => {
        const s = /** @type {any} */ (window).cardinal.toScreen(p);
        return { x: s.x + r.x, y: s.y + r.y };
      }),
    [curve, box],
  );
  const flat = (pts) => pts.flatMap((p) => [p.x, p.y]);
  expect(farthestFrom(onScreen, flat(stroke))).toBeLessThanOrEqual(shown.deviation + 0.02);
  expect(farthestFrom(stroke, flat(onScreen))).toBeLessThanOrEqual(shown.deviation + 0.02);
  expect(shown.deviation).toBeLessThanOrEqual(3);

  // Escape drops a stroke being drawn; a click draws nothing: neither changes the work.
  const sketched = await state(page);
  await page.mouse.move(box.x + 100, box.y + 100);
  await page.mouse.down();
  await page.mouse.move(box.x + 300, box.y + 200, { steps: 5 });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await page.mouse.click(box.x + 400, box.y + 150);
  await nextFrame(page);
  expect((await state(page)).points).toEqual(sketched.points);

  // A second finger mid-stroke makes it a pinch: the stroke is dropped, not fitted. A
  // double-click on a knot is two short strokes: it deletes nothing.
  await page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const r = c.getBoundingClientRect();
    const at = (id, type, x, y) =>
      c.dispatchEvent(
        new PointerEvent(type, {
          pointerId: id,
          pointerType: 'touch',
          isPrimary: id === 11,
          clientX: r.left + x,
          clientY: r.top + y,
          button: 0,
          buttons: 1,
          bubbles: true,
        }),
      );
    at(11, 'pointerdown', 100, 100);
    for (let i = 1; i <= 10; i++) at(11, 'pointermove', 100 + 20 * i, 100 + 5 * i);
    at(12, 'pointerdown', 400, 300);
    at(12, 'pointermove', 420, 320);
    at(11, 'pointerup', 300, 150);
    at(12, 'pointerup', 420, 320);
  });
  const knot = await page.evaluate((p) => /** @type {any} */ (window).cardinal.toScreen(p), sketched.points[3]);
  await page.mouse.dblclick(box.x + knot.x, box.y + knot.y);
  await nextFrame(page);
  expect((await state(page)).points).toEqual(sketched.points);

  await page.keyboard.press('Control+z');
  expect((await state(page)).points).toEqual(before.points);
  // With the tool off, a click adds a point again.
  await page.keyboard.press('p');
  await page.mouse.click(box.x + 400, box.y + 150);
  await nextFrame(page);
  expect((await state(page)).points).toHaveLength(before.points.length + 1);
});
