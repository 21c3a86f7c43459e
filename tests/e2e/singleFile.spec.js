import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, nextFrame, test, curvePixels } from './fixtures.js';

let dir = '';
test.beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'cps-build-'));
  execFileSync(process.execPath, ['scripts/build.mjs', dir], { stdio: 'pipe', timeout: 120000 });
});
test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

test('the single-file build works from file:// with no server', async ({ page }) => {
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto(pathToFileURL(join(dir, 'cardinal-path-studio.html')).href + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  await nextFrame(page);
  const inked = await curvePixels(page);
  expect(inked).toBeGreaterThan(1000);
  await page.click('[data-action=play]');
  await page.clock.runFor(1000);
  const car = await page.evaluate(() => /** @type {any} */ (window).cardinal.getState().car);
  expect(car.distance).toBeGreaterThan(180);
  // everything came from the one file (and data: URLs inside it)
  expect(requests.filter((u) => !u.startsWith('file://') && !u.startsWith('data:'))).toEqual([]);
});
