import { readFileSync } from 'node:fs';
import { expect, nextFrame, openApp, state, test } from './fixtures.js';

test('a reload restores the work', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({
      points: [
        { x: 100, y: 100 },
        { x: 300, y: 250 },
        { x: 500, y: 120 },
      ],
      tension: 0.8,
      grain: 7,
    }),
  );
  await page.clock.runFor(1000); // past the autosave interval
  const saved = await state(page);
  await page.reload();
  await page.waitForFunction(() => 'cardinal' in window);
  await nextFrame(page);
  const restored = await state(page);
  expect(restored.points).toEqual(saved.points);
  expect(restored).toMatchObject({ tension: 0.8, grain: 7 });
  await expect(page.locator('#status')).toHaveText('Restored your last work');
});

test('corrupt saved data is ignored with a notice and the example loads', async ({ page }) => {
  await page.addInitScript(() =>
    localStorage.setItem('cardinal-path-studio', '{"format":"cardinal-path-studio","version":1,"points":[{"x":"oops"}]}'),
  );
  await openApp(page);
  await expect(page.locator('#status')).toContainText('The saved work could not be read (points[0].x is not a finite number');
  expect((await state(page)).points.length).toBeGreaterThanOrEqual(6);
});

test('a failing save shows a warning and the work stays in memory', async ({ page }) => {
  await page.addInitScript(() => {
    Storage.prototype.setItem = function () {
      throw new DOMException('full', 'QuotaExceededError');
    };
  });
  await openApp(page);
  await page.locator('#ctl-tension').fill('0.1');
  await page.clock.runFor(1000);
  await expect(page.locator('#status')).toHaveText('Could not save (storage is full): your work is kept in this tab only.');
  expect((await state(page)).tension).toBe(0.1);
});

test('a bad import file shows the message and changes nothing', async ({ page }) => {
  await openApp(page);
  const before = await state(page);
  await page.locator('#import-file').setInputFiles({
    name: 'bad.json',
    mimeType: 'application/json',
    buffer: Buffer.from('{"format":"cardinal-path-studio","version":1,"points":[{"x":1,"y":2},{"x":"NaN","y":3}]}'),
  });
  await expect(page.locator('#status')).toHaveText(
    'Import failed: points[1].x is not a finite number (got "NaN"). Your work is unchanged.',
  );
  expect(await state(page)).toEqual(before);
  const png = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0]);
  await page.locator('#import-file').setInputFiles({ name: 'picture.json', mimeType: 'application/json', buffer: png });
  await expect(page.locator('#status')).toHaveText(
    'Import failed: this is a PNG image, not a JSON file. Your work is unchanged.',
  );
  expect(await state(page)).toEqual(before);
});

test('JSON export and import round-trip the work and its settings', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({
      tension: 0.3,
      closed: true,
      ends: 'reflect',
      alpha: 1,
      view: { showSamples: true },
    }),
  );
  const saved = await state(page);
  const download = page.waitForEvent('download');
  await page.click('[data-action="export.json"]');
  const file = await (await download).path();
  await page.click('[data-action=clear]');
  await page.locator('#ctl-tension').fill('0.9');
  await page.locator('#import-file').setInputFiles(file);
  await expect(page.locator('#status')).toContainText('Imported ');
  const back = await state(page);
  expect(back.points).toEqual(saved.points);
  expect(back).toMatchObject({ tension: 0.3, closed: true, ends: 'reflect', alpha: 1, view: { showSamples: true } });
});

test('a JSON file dropped on the canvas is imported', async ({ page }) => {
  await openApp(page);
  const json = JSON.stringify({
    format: 'cardinal-path-studio',
    version: 1,
    points: [
      { x: 10, y: 10 },
      { x: 200, y: 200 },
    ],
    tension: 0.4,
    grain: 9,
  });
  const transfer = await page.evaluateHandle((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'dropped.json', { type: 'application/json' }));
    return dt;
  }, json);
  await page.locator('#stage').dispatchEvent('drop', { dataTransfer: transfer });
  await expect(page.locator('#status')).toHaveText('Imported dropped.json — your previous work is in Recent');
  expect(await state(page)).toMatchObject({
    points: [
      { x: 10, y: 10 },
      { x: 200, y: 200 },
    ],
    tension: 0.4,
    grain: 9,
  });
});

test('SVG and PNG export produce the curve', async ({ page }) => {
  await openApp(page);
  let download = page.waitForEvent('download');
  await page.click('[data-action="export.svg"]');
  const svg = await (await download).createReadStream();
  let text = '';
  for await (const chunk of svg) text += chunk;
  expect(text).toContain('<path d="M');
  expect(text.match(/<circle/g)?.length).toBe((await state(page)).points.length);
  download = page.waitForEvent('download');
  await page.click('[data-action="export.png"]');
  expect((await download).suggestedFilename()).toBe('cardinal-path.png');
});

test('a share link reproduces the path and settings in a new browser', async ({ page, browser }) => {
  await openApp(page);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 0.15, grain: 12, closed: true }));
  const url = await page.evaluate(() => /** @type {any} */ (window).cardinal.shareLink());
  expect(url).toContain('#path=');
  const original = await state(page);
  const other = await browser.newContext();
  const fresh = await other.newPage();
  await fresh.goto(url);
  await fresh.waitForFunction(() => 'cardinal' in window);
  const copy = await fresh.evaluate(() => /** @type {any} */ (window).cardinal.getState());
  expect(copy).toMatchObject({ tension: 0.15, grain: 12, closed: true });
  copy.points.forEach((p, i) => {
    expect(p.x).toBeCloseTo(original.points[i].x, 1);
    expect(p.y).toBeCloseTo(original.points[i].y, 1);
  });
  await other.close();
});

test('setState rejects invalid input and changes nothing', async ({ page }) => {
  await openApp(page);
  const before = await state(page);
  const message = await page.evaluate(() => {
    try {
      /** @type {any} */ (window).cardinal.setState({ grain: 0 });
      return 'accepted';
    } catch (e) {
      return /** @type {Error} */ (e).message;
    }
  });
  expect(message).toBe('grain must be in [1, 100], got 0');
  expect(await state(page)).toEqual(before);
});

test('two tabs: a tab with nothing unsaved follows the other, and the later edit is the saved work', async ({ context }) => {
  const a = await context.newPage();
  const b = await context.newPage();
  for (const page of [a, b]) {
    await page.goto('/?lang=en');
    await page.waitForFunction(() => 'cardinal' in window);
  }
  await a.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 0.1 }));
  await expect(b.locator('#status')).toContainText('Another tab saved newer work: this tab now shows it');
  expect(await b.evaluate(() => /** @type {any} */ (window).cardinal.getState().tension)).toBe(0.1);
  await b.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 0.9 }));
  await expect(a.locator('#status')).toContainText('Another tab saved newer work: this tab now shows it');
  await b.waitForTimeout(500);
  const saved = await b.evaluate(() => JSON.parse(localStorage.getItem('cardinal-path-studio') ?? 'null'));
  expect(saved.tension).toBe(0.9);
  expect(saved.format).toBe('cardinal-path-studio');
  expect(await a.evaluate(() => /** @type {any} */ (window).cardinal.recent())).toEqual([]);
});

// What each older app saved, as getState() must report it here (the rest of the view from the fixture).
const OLDER = [
  [
    '1',
    { tension: 0.3, grain: 12, ends: 'reflect', alpha: 0.5 },
    { showNumbers: false },
    { speed: 350, loop: 'pingpong', size: 60 },
  ],
  [
    '2',
    { curve: 'cardinal', tension: 0.35, grain: 12, closed: true, ends: 'reflect', alpha: 0.5 },
    {},
    { speed: 420, loop: 'once', size: 52 },
  ],
  [
    '3',
    { curve: 'cardinal', tension: 0.4, grain: 10, closed: false, ends: 'duplicate', alpha: 1 },
    {},
    { speed: 300, loop: 'pingpong', size: 48 },
  ],
  [
    '4',
    { curve: 'cardinal', tension: 0.45, grain: 16, closed: true, ends: 'reflect', alpha: 0.5 },
    {},
    { speed: 330, loop: 'pingpong', size: 56 },
  ],
];

for (const [version, doc, view, car] of OLDER) {
  test(`an autosave and a share link made by version ${version} of the app still open`, async ({ page }) => {
    const fixture = (name) => readFileSync(new URL(`../fixtures/v${version}/${name}`, import.meta.url), 'utf8').trim();
    const then = JSON.parse(fixture('state.json'));
    await page.addInitScript((text) => {
      if (!sessionStorage.getItem('seeded')) localStorage.setItem('cardinal-path-studio', text);
      sessionStorage.setItem('seeded', '1');
    }, fixture('autosave.json'));
    await openApp(page);
    expect(await state(page)).toMatchObject({ points: then.points, ...doc, view: { ...then.view, ...view }, car });
    await page.goto('/?lang=en' + fixture('share-link.txt'));
    await page.waitForFunction(() => 'cardinal' in window);
    expect((await state(page)).points).toEqual(then.points);
  });
}
