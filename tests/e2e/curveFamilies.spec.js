// The curve families in the page: the select switches the curve (one undo step), the canvas and
// the matrix panel follow, and the car and the exports use the family's curve.
import { buildSpline, createPath } from '../../src/spline/index.js';
import { curvePixels, expect, nextFrame, openApp, pointOnCurve, state, test, toPage } from './fixtures.js';

test('switching the family redraws the curve, explains it in the matrix panel, and is one undo step', async ({ page }) => {
  await openApp(page);
  const before = await state(page);
  const drawn = async () => {
    await nextFrame(page);
    return page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.getElementById('stage')).toDataURL());
  };
  const cardinal = await drawn();
  await page.selectOption('#ctl-curve', 'b-spline');
  const bSpline = await drawn();
  expect(bSpline === cardinal, 'the B-spline is drawn').toBe(false);
  expect(await curvePixels(page)).toBeGreaterThan(500);
  await expect(page.locator('[data-matrix="formula"]')).toContainText('M');
  await expect(page.locator('[data-matrix="s"]')).toContainText('no tension enters it');
  await expect(page.locator('[data-matrix="mc"] td').first()).toHaveText('−0.167');
  // What the B-spline does not use is disabled, and says so; its ends it uses.
  await expect(page.locator('#ctl-tension')).toBeDisabled();
  await expect(page.locator('#ctl-alpha')).toBeDisabled();
  await expect(page.locator('#ctl-ends')).toBeEnabled();
  await expect(page.locator('#ctl-tension-doc-family')).toHaveText('The uniform B-spline does not use this setting.');
  // The exported SVG is the B-spline, which starts near p₀, not on it.
  const s = await state(page);
  const svg = await page.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('svg'));
  const [, mx, my] = /<path[^>]* d="M\s*([-\d.]+)[ ,]([-\d.]+)/.exec(svg.text) ?? [];
  const coeffs = buildSpline(s.points, { ...s, curve: 'b-spline' }).coeffs;
  expect(Number(mx)).toBeCloseTo(coeffs[3], 1);
  expect(Number(my)).toBeCloseTo(coeffs[7], 1);
  expect(Math.hypot(coeffs[3] - s.points[0].x, coeffs[7] - s.points[0].y)).toBeGreaterThan(5);

  await page.selectOption('#ctl-curve', 'natural');
  const natural = await drawn();
  expect(natural === bSpline, 'the natural spline is drawn').toBe(false);
  await expect(page.locator('[data-matrix="s"]')).toContainText('every point moves every segment');
  await expect(page.locator('[data-matrix="mc"]')).toBeHidden();
  await expect(page.locator('#ctl-ends')).toBeDisabled();
  // τ's ghosts would be the curve itself, and the natural spline has no phantom points.
  await expect(page.locator('#ctl-compare')).toBeDisabled();
  await expect(page.locator('#ctl-showPhantoms')).toBeDisabled();
  // The car drives the natural spline: its length is the natural spline's.
  const length = await page.evaluate(() => /** @type {any} */ (window).cardinal.getState().car.length);
  expect(length).toBeCloseTo(createPath(s.points, { ...s, curve: 'natural' }).length, 0);

  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  expect((await state(page)).curve).toBe('cardinal');
  await nextFrame(page);
  await expect(page.locator('#ctl-tension')).toBeEnabled();
  await expect(page.locator('#ctl-tension-doc-family')).toBeHidden();
  expect((await state(page)).points).toEqual(before.points);
  expect((await drawn()) === natural, 'the Cardinal is drawn again').toBe(false);
});

test('the matrix panel plots the blending functions and reads their weights at the u under the pointer', async ({ page }) => {
  await openApp(page);
  await expect(page.locator('[data-matrix="weights"]')).toHaveText('Hover the curve to read the four weights at that u.');
  const on = await toPage(page, await pointOnCurve(page, 1, 0.5));
  await page.mouse.move(on.x, on.y);
  await nextFrame(page);
  // τ = 0.5 at u = 0.5: −s/8, (4 − s)/8 … with s = 0.25 gives −0.031, 0.531, 0.531, −0.031.
  await expect(page.locator('[data-matrix="weights"]')).toHaveText(
    /^u = 0\.5\d*: pₖ₋₁ −0\.03\d*, pₖ 0\.53\d*, pₖ₊₁ 0\.53\d*, pₖ₊₂ −0\.03\d*$/,
  );
  await page.selectOption('#ctl-curve', 'natural');
  await nextFrame(page);
  await expect(page.locator('[data-matrix="basis"]')).toBeHidden();
});

test('Kochanek–Bartels: the global c and b, a point’s own t, c, b and its corner are one undo step each', async ({ page }) => {
  await openApp(page);
  await page.selectOption('#ctl-curve', 'kochanek-bartels');
  await nextFrame(page);
  await expect(page.locator('#ctl-continuity')).toBeEnabled();
  await expect(page.locator('#ctl-alpha-doc-family')).toHaveText('The Kochanek–Bartels spline does not use this setting.');
  await page.locator('#ctl-bias').fill('0.4');
  await nextFrame(page);
  expect((await state(page)).bias).toBe(0.4);
  const p2 = (await state(page)).points[2];
  const at = await toPage(page, p2);
  await page.mouse.click(at.x, at.y);
  await nextFrame(page);
  await expect(page.locator('[data-knot-field="continuity"]')).toBeVisible();
  await page.locator('[data-action="knot.continuity.preset"]').click();
  await nextFrame(page);
  expect((await state(page)).points[2].continuity).toBe(-1);
  await expect(page.locator('[data-matrix="s"]')).toContainText('c = −1');
  await page.locator('#ctl-knot-bias-number').fill('-0.5');
  await page.locator('#ctl-knot-bias-number').press('Enter');
  await nextFrame(page);
  expect((await state(page)).points[2]).toMatchObject({ continuity: -1, bias: -0.5 });
  // The corner: the heading jumps at p₂, where the comb's list says so.
  await page.locator('#ctl-showComb').check();
  await nextFrame(page);
  await expect(page.locator('[data-plot="joints"] li')).toHaveText([
    /^At p₂ \(\d+°\) the curve arrives and leaves in different directions/,
  ]);
  await page.locator('#ctl-showComb').uncheck();
  // Each was its own step: the own b, the corner, the global b, the family.
  for (const expected of [
    { bias: undefined, continuity: -1 },
    { bias: undefined, continuity: undefined },
  ]) {
    await page.keyboard.press('Control+z');
    await nextFrame(page);
    const p = (await state(page)).points[2];
    expect([p.bias, p.continuity]).toEqual([expected.bias, expected.continuity]);
  }
  await page.keyboard.press('Control+z');
  expect((await state(page)).bias).toBe(0);
  await page.keyboard.press('Control+z');
  expect((await state(page)).curve).toBe('cardinal');
  await nextFrame(page);
  await expect(page.locator('#ctl-knot-continuity')).toBeDisabled();
});

test('the curvature comb lists the joints where the heading jumps, and the plots follow the toggles', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 1 }));
  await page.locator('#ctl-showComb').check();
  await nextFrame(page);
  await expect(page.locator('[data-plot="curvature"]')).toBeVisible();
  await expect(page.locator('[data-plot="param-speed"]')).toBeHidden();
  const joints = page.locator('[data-plot="joints"] li');
  // One sentence for the kind, every interior joint in it with its turn.
  await expect(joints).toHaveCount(1);
  await expect(joints.first()).toContainText('the tangent vanishes');
  const named = (await joints.first().textContent())?.match(/p[₀-₉]+ \(\d+°\)/g) ?? [];
  expect(named.length).toBe((await state(page)).points.length - 2);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.setState({ tension: 0.5 }));
  await nextFrame(page);
  await expect(joints).toHaveText(['No joint turns by more than 0.5°: the direction does not visibly jump.']);
  await page.locator('#ctl-showParam').check();
  await nextFrame(page);
  await expect(page.locator('[data-plot="param-speed"]')).toBeVisible();
  expect((await state(page)).view).toMatchObject({ showComb: true, showParam: true, combScale: 2000 });
});
