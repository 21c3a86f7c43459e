// The report's figures of motion in time (scripts/figures.mjs): the four timing profiles, each
// with its equal-time ticks on the road and the car panel's s(t) and v(s) plots, and the CSS
// export beside the app, with its follower measured against the app's car.
import { createTiming } from '../../src/motion/createTiming.js';
import { createPath } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING, timingProfile } from '../../src/state/timingSettings.js';

/** The four timings on the road: a speed, an easing, a speed per point, physical limits. */
const TIMINGS = Object.freeze({
  constant: { kind: 'constant', speed: 200 },
  eased: { kind: 'eased', duration: 6, easing: 'ease-in-out' },
  keys: { kind: 'keys', speeds: [120, 320, 120, 320, 120, 320, 120] },
  limits: { kind: 'limits', maxSpeed: 400, maxLateral: 800, maxAccel: 300, maxDecel: 300 },
});

/**
 * The four speed profiles, one figure each: the road with equal-time ticks, s(t) and v(s).
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function timingFigures(fig) {
  for (const [kind, timing] of Object.entries(TIMINGS)) {
    await fig.show({ view: { showTimeTicks: true, tickStep: 0.25, showCar: true } });
    await fig.page.evaluate(
      (timing) => /** @type {any} */ (window).cardinal.setState({ car: { timing, loop: 'once', fraction: 0, mode: 'arc' } }),
      timing,
    );
    // One whole pass, so that the speed plot's dots are this timing's, measured on screen.
    const duration = await fig.page.evaluate(() => {
      const c = /** @type {any} */ (window).cardinal;
      c.play();
      return c.getState().car.duration;
    });
    await fig.page.clock.runFor(Math.ceil(duration * 1000) + 200);
    await fig.stamp([fig.word(/** @type {any} */ (`timing_${kind}`))]);
    const images = [
      await fig.page.locator('#stage').screenshot({ scale: 'css' }),
      await fig.elementShot('#distance-plot', null),
      await fig.elementShot('#speed-plot', null),
    ];
    await fig.compose(`timing-${kind}.png`, images, { columns: 3, width: 1800 });
  }
}

/**
 * The CSS export of the road (constant speed): the export dialog with its code, and the exported
 * page itself halfway through, with a ring where the app's car is then; the caption gives the
 * largest distance between the two over 24 moments of a pass.
 * @param {import('./figurePage.mjs').FigurePage} fig
 * @param {import('@playwright/test').Browser} browser
 */
export async function exportFigure(fig, browser) {
  await fig.show();
  await fig.page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({
      car: { timing: { kind: 'constant', speed: 200 }, loop: 'once', fraction: 0, mode: 'arc' },
    }),
  );
  const state = await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.getState());
  const doc = makeDoc(state.points, {
    tension: state.tension,
    grain: state.grain,
    closed: state.closed,
    ends: state.ends,
    alpha: state.alpha,
    timing: { ...DEFAULT_TIMING, kind: 'constant', speed: 200 },
  });
  const path = createPath(doc.points, doc);
  const timing = createTiming(path, timingProfile(doc.timing, doc.points));
  const file = await fig.page.evaluate(() => /** @type {any} */ (window).cardinal.exportAs('css'));
  const page = await browser.newPage({ viewport: { width: 1000, height: 720 }, deviceScaleFactor: 1 });
  await page.setContent(file.text);
  await page.evaluate(() => {
    for (const a of document.getAnimations()) a.pause();
  });
  let worst = 0;
  for (let i = 0; i < 24; i++) {
    const t = ((i + 0.37) / 24) * timing.duration;
    const want = path.pointAt(timing.distanceAt(t));
    const got = await followerAt(page, t * 1000);
    worst = Math.max(worst, Math.hypot(got.x - want.x, got.y - want.y));
  }
  const half = timing.duration / 2;
  const car = path.pointAt(timing.distanceAt(half));
  await followerAt(page, half * 1000);
  await page.evaluate((car) => {
    const stage = /** @type {HTMLElement} */ (document.getElementById('stage'));
    const ring = document.createElement('div');
    ring.style.cssText = `position:absolute;left:${car.x - 34}px;top:${car.y - 34}px;width:64px;height:64px;border:3px dashed #dc2626;border-radius:50%`;
    stage.append(ring);
  }, car);
  const exported = await page.locator('#stage').screenshot();
  await page.close();
  await fig.page.click('[data-action="exportDialog.open"]');
  await fig.page.selectOption('#export-format', 'css');
  await fig.page.clock.runFor(300);
  // The code (its start: the page's stylesheet with the path and the keyframes), not the whole dialog.
  const code = await fig.elementShot('#export-code', null);
  await fig.page.click('[data-action="export.close"]');
  await fig.compose('export-css.png', [code, exported], {
    columns: 1,
    width: 1200,
    captions: [fig.word('exportDialog'), fig.word('exportPage', { v: worst.toFixed(2) })],
  });
}

/**
 * The exported page's follower, its animations at `ms`: its centre in the stage's px (world px).
 * @param {import('@playwright/test').Page} page @param {number} ms
 * @returns {Promise<{ x: number, y: number }>}
 */
function followerAt(page, ms) {
  return page.evaluate((time) => {
    for (const a of document.getAnimations()) a.currentTime = time;
    const origin = /** @type {HTMLElement} */ (document.getElementById('stage')).getBoundingClientRect();
    const r = /** @type {HTMLElement} */ (document.getElementById('follower')).getBoundingClientRect();
    return { x: (r.left + r.right) / 2 - origin.left, y: (r.top + r.bottom) / 2 - origin.top };
  }, ms);
}

/** The animated figure: frames per second, seconds, and its width (px; the height follows). */
const GIF = Object.freeze({ fps: 12.5, seconds: 6.2, width: 470 });

/**
 * The car on the road as an animated GIF (gifenc, in the page): the canvas at 12.5 frames a
 * second over one pass at 200 px/s, scaled to half size, one palette for all frames.
 * @param {import('./figurePage.mjs').FigurePage} fig
 */
export async function carGif(fig) {
  await fig.show({ view: { showCar: true } });
  await fig.page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({
      car: { timing: { kind: 'constant', speed: 200 }, loop: 'once', fraction: 0, mode: 'arc' },
    }),
  );
  await fig.page.evaluate(async (width) => {
    const { GIFEncoder } = await import('/node_modules/gifenc/dist/gifenc.esm.js');
    /** @type {any} */ (window).figureGif = { encoder: GIFEncoder(), palette: null, width };
    /** @type {any} */ (window).cardinal.play();
  }, GIF.width);
  const frames = Math.round(GIF.fps * GIF.seconds);
  for (let i = 0; i <= frames; i++) {
    await fig.page.evaluate(async (delay) => {
      const { quantize, applyPalette } = await import('/node_modules/gifenc/dist/gifenc.esm.js');
      const gif = /** @type {any} */ (window).figureGif;
      const stage = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      const c = document.createElement('canvas');
      c.width = gif.width;
      c.height = Math.round((stage.height / stage.width) * gif.width);
      const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
      ctx.drawImage(stage, 0, 0, c.width, c.height);
      const { data } = ctx.getImageData(0, 0, c.width, c.height);
      gif.palette ??= quantize(data, 128);
      gif.encoder.writeFrame(applyPalette(data, gif.palette), c.width, c.height, { palette: gif.palette, delay });
    }, 1000 / GIF.fps);
    await fig.page.clock.runFor(1000 / GIF.fps);
  }
  const data = await fig.page.evaluate(() => {
    const gif = /** @type {any} */ (window).figureGif;
    /** @type {any} */ (window).cardinal.pause();
    gif.encoder.finish();
    const bytes = gif.encoder.bytes();
    let text = '';
    for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(text);
  });
  fig.save('car.gif', Buffer.from(data, 'base64'));
}
