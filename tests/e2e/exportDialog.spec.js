// "Export / copy as code" in the page: the dialog opens from the File section, shows the text,
// copies and downloads it, and plays a motion export live under the app's Content-Security-Policy.
import { expect, nextFrame, openApp, test } from './fixtures.js';

/** Every policy violation the page reports, from before it loads. @param {import('@playwright/test').Page} page */
async function watchPolicy(page) {
  await page.addInitScript(() => {
    /** @type {any} */ (window).__violations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      /** @type {any} */ (window).__violations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
}

/** Opens the dialog from its button in the File section. @param {import('@playwright/test').Page} page */
async function openDialog(page) {
  await page.locator('[data-action="exportDialog.open"]').click();
  await expect(page.locator('#export-dialog')).toBeVisible();
  await expect(page.locator('#export-code')).not.toBeEmpty();
}

/**
 * The preview's follower, in CSS px of the page, with its animations at `ms` (CSS) or its SVG at
 * `ms` (SMIL): the same element the exported page moves.
 */
const previewAt = (page, ms) =>
  page.evaluate((time) => {
    const root = /** @type {ShadowRoot} */ (document.getElementById('export-preview')?.shadowRoot);
    const svg = /** @type {SVGSVGElement | null} */ (
      root.querySelector('svg#follower') ? null : root.querySelector(':scope > svg')
    );
    if (svg) svg.setCurrentTime(time / 1000);
    else for (const a of root.getAnimations()) a.currentTime = time;
    const r = /** @type {Element} */ (root.getElementById('follower')).getBoundingClientRect();
    return { x: (r.left + r.right) / 2, y: (r.top + r.bottom) / 2, animations: root.getAnimations().length };
  }, ms);

test.describe('the export dialog', () => {
  test('plays the CSS export live in its own box, under the page’s policy, with nothing refused', async ({ page }) => {
    await watchPolicy(page);
    await openApp(page);
    await openDialog(page);
    await expect(page.locator('#export-format')).toHaveValue('css');
    const text = await page.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('css').then((f) => f.text));
    expect(await page.locator('#export-code').textContent()).toBe(text);
    await expect(page.locator('#export-preview-caption')).toHaveText('This export, playing.');
    const a = await previewAt(page, 0);
    const b = await previewAt(page, 1500);
    expect(a.animations).toBeGreaterThanOrEqual(1);
    expect(Math.hypot(b.x - a.x, b.y - a.y)).toBeGreaterThan(10);
    // It moves inside its box, not over the page.
    const box = await page.locator('#export-preview').boundingBox();
    for (const p of [a, b]) {
      expect(p.x).toBeGreaterThan(box.x);
      expect(p.x).toBeLessThan(box.x + box.width);
      expect(p.y).toBeGreaterThan(box.y);
      expect(p.y).toBeLessThan(box.y + box.height);
    }
    // A library's format plays as the CSS export, and says so.
    await page.selectOption('#export-format', 'gsap');
    await expect(page.locator('#export-preview-caption')).toContainText('The GSAP page loads GSAP from the address at its top');
    expect((await previewAt(page, 500)).animations).toBeGreaterThanOrEqual(1);
    expect(await page.evaluate(() => /** @type {any} */ (window).__violations)).toEqual([]);
  });

  test('plays the animated SVG by itself (SMIL), and shows the code for a library with its exactness', async ({ page }) => {
    await watchPolicy(page);
    await openApp(page);
    await openDialog(page);
    await page.selectOption('#export-format', 'svg-smil');
    await expect(page.locator('#export-code')).toContainText('<animateMotion');
    const moved = await page.evaluate(() => {
      const root = /** @type {ShadowRoot} */ (document.getElementById('export-preview')?.shadowRoot);
      const svg = /** @type {SVGSVGElement} */ (root.querySelector('svg'));
      const at = (/** @type {number} */ s) => {
        svg.setCurrentTime(s);
        const r = /** @type {Element} */ (root.getElementById('car')).getBoundingClientRect();
        return [r.left, r.top];
      };
      return [at(0.2), at(1.7)];
    });
    expect(moved[0]).not.toEqual(moved[1]);
    await page.selectOption('#export-format', 'cardinal-spline-js');
    await expect(page.locator('#export-code')).toContainText('getCurvePoints(points,');
    await expect(page.locator('#export-note')).toHaveText(/exactly this curve|Not exactly/);
    await expect(page.locator('.export-live')).toBeHidden();
    expect(await page.evaluate(() => /** @type {any} */ (window).__violations)).toEqual([]);
  });

  test('copies the text to the clipboard, downloads the file, and closes with Escape', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openApp(page);
    await openDialog(page);
    await page.selectOption('#export-format', 'json-frames');
    await expect(page.locator('#export-code')).toContainText('"fps": 60');
    await page.locator('[data-action="export.copy"]').click();
    await expect(page.locator('#export-note')).toHaveText('Copied to the clipboard.');
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    const made = await page.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('json-frames').then((f) => f.text));
    expect(copied).toBe(made);
    const download = page.waitForEvent('download');
    await page.locator('[data-action="export.download"]').click();
    expect((await download).suggestedFilename()).toBe('cardinal-path.frames.json');
    await page.keyboard.press('Escape');
    await expect(page.locator('#export-dialog')).toBeHidden();
    await expect(page.locator('[data-action="exportDialog.open"]')).toBeFocused();
  });

  test('when the clipboard is refused, the text is selected to copy by hand', async ({ page }) => {
    await page.addInitScript(() =>
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new DOMException('denied', 'NotAllowedError')) },
      }),
    );
    await openApp(page);
    await openDialog(page);
    await page.locator('[data-action="export.copy"]').click();
    await expect(page.locator('#export-note')).toContainText('the text is selected');
    const selected = await page.evaluate(() => document.getSelection()?.toString());
    // All of it (a selection's text leaves out the last line break of a <pre>).
    expect(selected?.trimEnd()).toBe((await page.locator('#export-code').textContent())?.trimEnd());
    expect(selected?.length).toBeGreaterThan(1000);
  });

  test('the tension in other libraries follows τ', async ({ page }) => {
    await openApp(page);
    await page.locator('[data-section="libraries"] > summary').click();
    await page.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 0.3, closed: true }));
    await nextFrame(page);
    await expect(page.locator('tr.call[data-library="d3"] code')).toHaveText('curveCardinalClosed.tension(0.3)');
    await expect(page.locator('tr.call[data-library="three"] code')).toHaveText(
      "CatmullRomCurve3(points, true, 'catmullrom', 0.35)",
    );
    await expect(page.locator('tr.name[data-library="three"] td').last()).toHaveText('Exactly');
  });
});
