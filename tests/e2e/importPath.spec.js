// cardinal.importPath in the page: an SVG path becomes the work's knots as one undoable edit,
// and bad input is refused with the page's message, changing nothing.
import { expect, nextFrame, openApp, state, test } from './fixtures.js';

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
