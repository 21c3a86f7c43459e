import { expect, nextFrame, openApp, state, test } from './fixtures.js';

/** @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial */
const set = (page, partial) => page.evaluate((p) => /** @type {any} */ (window).cardinal.setState(p), partial);

/** The autosaved record, parsed. @param {import('@playwright/test').Page} page */
const saved = (page) => page.evaluate(() => JSON.parse(localStorage.getItem('cardinal-path-studio') ?? 'null'));

/**
 * Writes a save as another tab would, `dt` ms from this page's clock.
 * @param {import('@playwright/test').Page} page @param {Record<string, unknown>} doc @param {number} dt
 */
const otherTabSaves = (page, doc, dt) =>
  page.evaluate(
    ({ doc, dt }) => {
      const value = { format: 'cardinal-path-studio', version: 2, grain: 20, closed: false, ends: 'duplicate', alpha: 0, ...doc };
      localStorage.setItem('cardinal-path-studio', JSON.stringify({ ...value, extra: {} }));
      localStorage.setItem('cardinal-path-studio:saved', JSON.stringify({ tab: 'other', revision: 99, at: Date.now() + dt }));
    },
    { doc, dt },
  );

/** Two tabs of one browser (one localStorage), each opened on the app. @param {import('@playwright/test').BrowserContext} context */
async function twoTabs(context) {
  const tabs = [await context.newPage(), await context.newPage()];
  for (const tab of tabs) await openApp(tab);
  return tabs;
}

/** @param {import('@playwright/test').Page} page */
const recent = (page) => page.evaluate(() => /** @type {any} */ (window).cardinal.recent());

const THREE = [
  { x: 100, y: 100 },
  { x: 300, y: 250 },
  { x: 500, y: 120 },
];

/** Hides the page as a switch to another tab would, then shows it again. @param {import('@playwright/test').Page} page */
async function hideAndShow(page) {
  await page.evaluate(() => {
    for (const value of ['hidden', 'visible']) {
      Object.defineProperty(document, 'visibilityState', { value, configurable: true });
      document.dispatchEvent(new Event('visibilitychange'));
    }
  });
}

test.describe('never lose work', () => {
  test('copying a share link leaves the address bar alone, so a reload restores later edits', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openApp(page);
    const address = page.url();
    await set(page, { points: THREE, tension: 0.15 });
    await page.click('[data-action=share]');
    await expect(page.locator('#status')).toHaveText('Share link copied');
    expect(page.url()).toBe(address);
    const link = await page.evaluate(() => navigator.clipboard.readText());
    expect(link).toContain('#path=');
    await set(page, { tension: 0.7 });
    await page.clock.runFor(1000);
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect(await state(page)).toMatchObject({ points: THREE, tension: 0.7 });
  });

  test('when the clipboard is refused the link is shown to copy by hand, and the address bar is unchanged', async ({ page }) => {
    await page.addInitScript(() => {
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new DOMException('denied', 'NotAllowedError')) },
      });
    });
    await openApp(page);
    const address = page.url();
    await page.click('[data-action=share]');
    const field = page.locator('#share-link');
    await expect(field).toBeVisible();
    expect(await field.inputValue()).toContain('#path=');
    expect(page.url()).toBe(address);
  });

  test("opening someone's link keeps your work: undo, Recent, and a reload restores the link's path", async ({
    page,
    browser,
  }) => {
    // Someone else's path, as a link.
    const other = await browser.newContext();
    const theirs = await other.newPage();
    await openApp(theirs);
    await set(theirs, { points: [THREE[0], THREE[2]], tension: 0.9 });
    const link = await theirs.evaluate(() => /** @type {any} */ (window).cardinal.shareLink());
    await other.close();

    await openApp(page);
    await set(page, { points: THREE, tension: 0.2 });
    await page.clock.runFor(1000);
    await page.goto(link);
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    await expect(page.locator('#status')).toHaveText('Opened a shared path — your previous work is in Recent');
    expect(await state(page)).toMatchObject({ tension: 0.9, canUndo: true });
    expect((await state(page)).points).toHaveLength(2);
    expect(new URL(page.url()).hash).toBe('');
    const list = await recent(page);
    expect(list[0]).toMatchObject({ points: 3, tension: 0.2 });
    expect(typeof list[0].savedAt).toBe('number');

    // The link's path is now the current work: a reload restores it, not the link.
    await page.clock.runFor(1000);
    expect((await saved(page)).tension).toBe(0.9);
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect(await state(page)).toMatchObject({ tension: 0.9 });

    // Recent reopens the previous work, as one undoable edit.
    await page.evaluate(() => /** @type {any} */ (window).cardinal.openRecent(0));
    expect(await state(page)).toMatchObject({ points: THREE, tension: 0.2, canUndo: true });
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect((await state(page)).tension).toBe(0.9);
  });

  test('a link opened in the same tab (only the hash changes) is taken in, and undo brings the work back', async ({ page }) => {
    await openApp(page);
    await set(page, { points: THREE, tension: 0.2 });
    const link = await page.evaluate(() => /** @type {any} */ (window).cardinal.shareLink());
    await set(page, { tension: 0.6 });
    await page.clock.runFor(1000);
    await page.goto(link);
    await nextFrame(page);
    expect((await state(page)).tension).toBe(0.2);
    expect(new URL(page.url()).hash).toBe('');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect((await state(page)).tension).toBe(0.6);
  });

  test('an example, Clear and an import each keep the work they replace in Recent', async ({ page }) => {
    await openApp(page);
    await set(page, { points: THREE, tension: 0.2 });
    await page.selectOption('#ctl-example', 'zigzag');
    await page.click('[data-action="example.load"]');
    const zigzag = (await state(page)).points.length;
    await expect(page.locator('#status')).toHaveText('Loaded the example — your previous work is in Recent');
    await page.locator('#import-file').setInputFiles({
      name: 'two.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify({ format: 'cardinal-path-studio', version: 1, points: [THREE[0], THREE[1]] })),
    });
    await expect(page.locator('#status')).toHaveText('Imported two.json — your previous work is in Recent');
    await page.click('[data-action=clear]');
    await expect(page.locator('#status')).toHaveText('Cleared — your previous work is in Recent (or press Undo)');
    expect((await state(page)).points).toHaveLength(0);
    const list = await recent(page);
    expect(list.map((/** @type {any} */ e) => e.points)).toEqual([2, zigzag, 3]);
    expect(list.map((/** @type {any} */ e) => e.reason)).toEqual(['clear', 'import', 'example']);
    // The panel lists them with a thumbnail, newest first.
    const items = page.locator('[data-recent] button');
    await expect(items).toHaveCount(3);
    await expect(items.nth(2)).toContainText('3 points');
    expect(await page.locator('[data-recent] canvas').count()).toBe(3);
    await items.nth(2).click();
    expect(await state(page)).toMatchObject({ points: THREE, tension: 0.2 });
  });

  test('Recent keeps the last 10, newest first, and stays within the storage', async ({ page }) => {
    await openApp(page);
    for (let i = 0; i < 12; i++) {
      await set(page, { points: [{ x: 10 + i, y: 10 }, ...THREE] });
      await page.click('[data-action=clear]');
    }
    const list = await recent(page);
    expect(list).toHaveLength(10);
    expect(list[0].points).toBe(4);
    const firsts = await page.evaluate(() =>
      JSON.parse(localStorage.getItem('cardinal-path-studio:recent') ?? '[]').map((/** @type {any} */ e) => e.doc.points[0].x),
    );
    expect(firsts).toEqual([21, 20, 19, 18, 17, 16, 15, 14, 13, 12]);
  });

  test('a stale tab does not save over newer work when it is hidden or closed', async ({ context }) => {
    const [a, b] = await twoTabs(context);
    await set(b, { points: THREE, tension: 0.9 });
    await b.clock.runFor(1000);
    expect((await saved(b)).tension).toBe(0.9);
    await hideAndShow(a);
    await a.close({ runBeforeUnload: true });
    expect((await saved(b)).tension).toBe(0.9);
    expect((await saved(b)).points).toEqual(THREE);
  });

  // Two tabs saving within the same 300 ms cannot be staged with two real pages: they share one
  // clock, and localStorage reaches the other page a moment later. So the other tab's save is
  // written into this page's storage while it has unsaved changes (no storage event fires for
  // a page's own writes), at a time before or after this tab's change.
  test('when both changed, the newer (this tab) is the current work and the other goes to Recent', async ({ page }) => {
    await openApp(page);
    await set(page, { tension: 0.1 });
    await otherTabSaves(page, { points: THREE, tension: 0.9 }, -1000);
    await page.clock.runFor(1000);
    expect((await saved(page)).tension).toBe(0.1);
    expect((await recent(page))[0]).toMatchObject({ points: 3, tension: 0.9, reason: 'otherTab' });
    await expect(page.locator('#status')).toHaveText(
      'Another tab had saved changes too: its version is in Recent, and this tab’s is the current work.',
    );
  });

  test('when both changed and the other tab’s edit is the later, it stays the current work, shown here, and this tab’s goes to Recent', async ({
    page,
  }) => {
    await openApp(page);
    await set(page, { tension: 0.1 });
    await otherTabSaves(page, { points: THREE, tension: 0.9 }, +1000);
    await page.clock.runFor(1000);
    expect(await saved(page)).toMatchObject({ points: THREE, tension: 0.9 });
    expect((await recent(page))[0]).toMatchObject({ tension: 0.1, reason: 'otherTab' });
    await expect(page.locator('#status')).toHaveText(
      'Another tab saved a later edit: it stays the current work and is shown here; this tab’s version is in Recent (Undo brings it back).',
    );
    // The tab shows what a reload would restore, and Undo brings this tab's version back.
    expect(await state(page)).toMatchObject({ points: THREE, tension: 0.9 });
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect((await state(page)).tension).toBe(0.1);
  });

  test('a tab that changed nothing follows the other tab, so it is never stale', async ({ context }) => {
    const [a, b] = await twoTabs(context);
    await set(b, { points: THREE, tension: 0.9 });
    await b.clock.runFor(1000);
    await expect(a.locator('#status')).toContainText('Another tab saved newer work');
    expect(await state(a)).toMatchObject({ points: THREE, tension: 0.9 });
    // An edit in a builds on b's work: nothing is pushed aside.
    await set(a, { grain: 7 });
    await a.clock.runFor(1000);
    expect(await saved(a)).toMatchObject({ points: THREE, tension: 0.9, grain: 7 });
    expect(await recent(a)).toEqual([]);
  });

  test('a link opened in a new tab over saved work: the saved work is in Recent, Undo brings it back', async ({ context }) => {
    const mine = await context.newPage();
    await openApp(mine);
    await set(mine, { points: THREE, tension: 0.2 });
    await mine.clock.runFor(1000);
    const link = (await mine.evaluate(() => /** @type {any} */ (window).cardinal.shareLink())).replace(
      /#.*/,
      '#' +
        (await mine.evaluate(async () =>
          (await import('/src/state/share.js'))
            .encodeShare(
              (await import('/src/state/document.js')).makeDoc(
                [
                  { x: 5, y: 5 },
                  { x: 400, y: 300 },
                ],
                { tension: 0.8 },
              ),
            )
            .slice(1),
        )),
    );
    await mine.close();
    const page = await context.newPage();
    await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
    await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
    await page.goto(link);
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    await expect(page.locator('#status')).toHaveText('Opened a shared path — your previous work is in Recent');
    expect(await state(page)).toMatchObject({ tension: 0.8, canUndo: true });
    expect(new URL(page.url()).hash).toBe('');
    expect((await saved(page)).tension).toBe(0.8);
    expect((await recent(page))[0]).toMatchObject({ points: 3, tension: 0.2, reason: 'link' });
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect(await state(page)).toMatchObject({ points: THREE, tension: 0.2 });
    // The undone link's path is not only on the redo stack: it is in Recent.
    expect((await recent(page))[0]).toMatchObject({ points: 2, tension: 0.8, reason: 'undone' });
  });

  test('with the storage refusing, an opened link stays in the address bar (its only copy)', async ({ page }) => {
    await page.addInitScript(() => {
      Storage.prototype.setItem = function () {
        throw new DOMException('full', 'QuotaExceededError');
      };
    });
    await openApp(page);
    const link = await page.evaluate(() => /** @type {any} */ (window).cardinal.shareLink());
    await page.goto('about:blank');
    await page.goto(link);
    await page.waitForFunction(() => 'cardinal' in window);
    await nextFrame(page);
    expect(new URL(page.url()).hash).toContain('#path=');
    await expect(page.locator('#status')).toContainText('Could not save (storage is full)');
  });

  test('the language chosen is kept across a reload, also when the address says ?lang=', async ({ page }) => {
    await openApp(page);
    await page.click('[data-action=lang]');
    await page.clock.runFor(500);
    expect(new URL(page.url()).searchParams.get('lang')).toBe('zh');
    await page.reload();
    await page.waitForFunction(() => 'cardinal' in window);
    await expect(page.locator('html')).toHaveAttribute('lang', 'zh-CN');
    await page.goto('/');
    await page.waitForFunction(() => 'cardinal' in window);
    await expect(page.locator('html')).toHaveAttribute('lang', 'zh-CN');
  });

  test('reopening Recent work from the keyboard keeps the focus in the list', async ({ page }) => {
    await openApp(page);
    await set(page, { points: THREE, tension: 0.2 });
    await page.click('[data-action=clear]');
    await page.locator('[data-recent] button').first().focus();
    await page.keyboard.press('Enter');
    expect((await state(page)).points).toEqual(THREE);
    expect(await page.evaluate(() => document.activeElement?.closest('[data-recent]') !== null)).toBe(true);
  });

  test('reopening Recent work and undoing it leaves the entry in Recent', async ({ page }) => {
    await openApp(page);
    await set(page, { points: THREE, tension: 0.2 });
    await page.click('[data-action=clear]');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.openRecent(0));
    expect((await state(page)).points).toEqual(THREE);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.undo());
    expect((await state(page)).points).toEqual([]);
    expect((await recent(page)).map((/** @type {any} */ e) => e.points)).toContain(3);
    const message = await page.evaluate(() => {
      try {
        /** @type {any} */ (window).cardinal.openRecent(5);
        return 'opened';
      } catch (e) {
        return /** @type {Error} */ (e).message;
      }
    });
    expect(message).toBe('recent index must be an integer in [0, 0], got 5');
  });
});

test('a first frame that throws still leaves the panel to work with', async ({ page, errors }) => {
  // The canvas's first curve stroke throws, once: the frame fails, the page goes on.
  await page.addInitScript(() => {
    const proto = CanvasRenderingContext2D.prototype;
    const original = proto.bezierCurveTo;
    proto.bezierCurveTo = function () {
      proto.bezierCurveTo = original;
      throw new Error('a first frame that fails');
    };
  });
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto('/?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  // The paused clock hands the frame's exception back to the test that ran it.
  await expect(page.clock.runFor(50)).rejects.toThrow('a first frame that fails');
  await page.clock.runFor(50);
  await expect(page.locator('#ctl-tension')).toBeVisible();
  // Nothing else went wrong.
  expect(errors).toEqual([]);
  // The next frames draw: the panel's controls act on the curve.
  await page.locator('#ctl-tension').fill('0.8');
  await page.locator('#ctl-tension').dispatchEvent('change');
  await nextFrame(page);
  expect((await state(page)).tension).toBe(0.8);
});
