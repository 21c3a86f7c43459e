// npm run figures: every figure of docs/report.*.md, made by driving the real page in
// headless Chromium (the automation handle, a fixed 1280×720 viewport, the clock controlled so
// that the car's frames are the same every time). Output: docs/figures/*.png, or the folder
// given as the first argument.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { DEFAULT_VIEW } from '../src/state/document.js';
import { CHROMIUM_ARGS, findChromium } from './findChromium.mjs';

/** A heart with a cusp at each end, as a drawing program writes it (relative curves). */
const HEART =
  'M 320 120 c -30 -70 -150 -60 -150 30 c 0 70 90 110 150 190 c 60 -80 150 -120 150 -190 c 0 -90 -120 -100 -150 -30 z';

const root = fileURLToPath(new URL('..', import.meta.url));
const out = process.argv[2] ? resolve(process.argv[2]) : join(root, 'docs', 'figures');
mkdirSync(out, { recursive: true });

const server = await createServer({ root, server: { port: 0, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5173/';
const browser = await chromium.launch({
  executablePath: process.env.PLAYWRIGHT_CHROMIUM_PATH || findChromium()?.path,
  args: CHROMIUM_ARGS,
});
const written = [];

try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1, locale: 'en-US' });
  page.on('pageerror', (e) => {
    throw e;
  });
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto(url + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);

  /** Applies a state (from the example road, the car hidden) and lets the page draw it. */
  const show = async (partial, example = 'road') => {
    await page.evaluate(
      ({ partial, example, view }) => {
        const c = /** @type {any} */ (window).cardinal;
        c.loadExample(example);
        c.setState({ tension: 0.5, grain: 20, closed: example === 'racetrack', ends: 'duplicate', alpha: 0 });
        c.setState({ view });
        c.setState(partial);
        // A figure shows the curve, not the toast that says an example was loaded.
        /** @type {HTMLElement} */ (document.getElementById('status')).textContent = '';
      },
      // every figure starts from the default view, without the car unless it asks for it
      { partial, example, view: { ...DEFAULT_VIEW, showCar: false } },
    );
    await page.clock.runFor(50);
  };
  const canvasShot = async (name) => {
    const file = join(out, name);
    await page.locator('#stage').screenshot({ path: file });
    written.push(name);
  };

  // The app as a user first sees it, with the car on its way.
  await show({ view: { showCar: true } });
  await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0, playing: true, speed: 200, mode: 'arc' } }),
  );
  await page.clock.runFor(2400);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
  await page.clock.runFor(50);
  await page.screenshot({ path: join(out, 'screenshot.png') });
  written.push('screenshot.png');
  // The other figures are the canvas: the view's buttons in its corner are the page's, not the
  // curve's. (Hidden through the CSSOM, which the page's Content-Security-Policy allows.)
  await page.evaluate(() => {
    /** @type {HTMLElement} */ (document.querySelector('.view-tools')).style.display = 'none';
  });

  for (const tension of [0, 0.2, 0.5, 0.8, 1]) {
    await show({ tension });
    await canvasShot(`tension-${tension}.png`);
  }
  await show({ view: { compare: true } });
  await canvasShot('compare.png');
  for (const grain of [5, 20, 45]) {
    await show({ grain, view: { showSamples: true } });
    await canvasShot(`grain-${grain}.png`);
  }
  for (const ends of ['duplicate', 'reflect']) {
    await show({ ends, view: { showPhantoms: true, showTangents: true } });
    await canvasShot(`ends-${ends}.png`);
  }
  await show({ closed: false }, 'racetrack');
  await canvasShot('racetrack-open.png');
  await show({ closed: true }, 'racetrack');
  await canvasShot('racetrack-closed.png');
  for (const [name, alpha] of [
    ['uniform', 0],
    ['centripetal', 0.5],
  ]) {
    await show({ tension: 0, alpha }, 'zigzag');
    await canvasShot(`zigzag-${name}.png`);
  }

  // The car as a strip of frames, 0.8 s apart, composed in the page from the canvas itself.
  await show({ view: { showCar: true, showPolygon: false } });
  await page.evaluate(() =>
    /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0, speed: 300, loop: 'once', mode: 'arc', size: 56 } }),
  );
  await page.clock.runFor(50);
  const frames = [];
  await page.evaluate(() => /** @type {any} */ (window).cardinal.play());
  for (let i = 0; i < 4; i++) {
    frames.push(
      await page.evaluate(() => /** @type {HTMLCanvasElement} */ (document.getElementById('stage')).toDataURL('image/png')),
    );
    await page.clock.runFor(800);
  }
  await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
  const strip = await page.evaluate(async (urls) => {
    const images = await Promise.all(
      urls.map(
        (u) =>
          new Promise((ok) => {
            const img = new Image();
            img.onload = () => ok(img);
            img.src = u;
          }),
      ),
    );
    const scale = 0.5;
    const w = images[0].width * scale;
    const h = images[0].height * scale;
    const c = document.createElement('canvas');
    c.width = w * 2 + 8;
    c.height = h * 2 + 8;
    const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, c.width, c.height);
    images.forEach((img, i) => {
      const x = (i % 2) * (w + 8);
      const y = Math.floor(i / 2) * (h + 8);
      ctx.drawImage(img, x, y, w, h);
      ctx.fillStyle = '#111827';
      ctx.font = '16px sans-serif';
      ctx.fillText(`t = ${(i * 0.8).toFixed(1)} s`, x + 10, y + 22);
    });
    return c.toDataURL('image/png');
  }, frames);
  writeFileSync(join(out, 'car-strip.png'), Buffer.from(strip.split(',')[1], 'base64'));
  written.push('car-strip.png');

  // The speed plot after a lap, by arc length and by the lab's stepping, at grain 10.
  for (const mode of ['arc', 'lab']) {
    await show({ grain: 10, view: { showCar: true } });
    await page.evaluate(
      (m) =>
        /** @type {any} */ (window).cardinal.setState({
          car: { fraction: 0, speed: m === 'arc' ? 200 : 100, loop: 'once', mode: m, playing: false },
        }),
      mode,
    );
    await page.click('[data-action=reset]');
    await page.evaluate(() => /** @type {any} */ (window).cardinal.play());
    await page.clock.runFor(8000);
    await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
    await page.clock.runFor(50);
    await page.locator('#speed-plot').screenshot({ path: join(out, `speed-${mode}.png`) });
    written.push(`speed-${mode}.png`);
  }

  // Heading: atan2 of the analytic tangent (green) against the lab's slope × 20° (red).
  await show({ view: { showPolygon: false } });
  await page.evaluate(async () => {
    const { createPath } = await import('/src/spline/index.js');
    const s = /** @type {any} */ (window).cardinal.getState();
    const path = createPath(s.points, s);
    const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
    const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
    const arrow = (x, y, angle, color) => {
      ctx.save();
      ctx.translate(x, y);
      ctx.rotate(angle);
      ctx.strokeStyle = color;
      ctx.fillStyle = color;
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(0, 0);
      ctx.lineTo(38, 0);
      ctx.stroke();
      ctx.beginPath();
      ctx.moveTo(44, 0);
      ctx.lineTo(34, -6);
      ctx.lineTo(34, 6);
      ctx.fill();
      ctx.restore();
    };
    for (let i = 1; i < 12; i++) {
      const p = path.pointAt((path.length * i) / 12);
      const ahead = path.pointAt((path.length * i) / 12 + 2);
      const slope = (ahead.y - p.y) / (ahead.x - p.x);
      arrow(p.x, p.y, (slope * 20 * Math.PI) / 180, '#dc2626');
      arrow(p.x, p.y, p.angle, '#16a34a');
    }
    ctx.font = '16px sans-serif';
    ctx.fillStyle = '#16a34a';
    ctx.fillText('atan2(dy, dx) of the tangent', 20, 30);
    ctx.fillStyle = '#dc2626';
    ctx.fillText("the lab's slope × 20°", 20, 54);
  });
  await canvasShot('heading.png');

  // Import: an SVG shape in the dialog, the path (grey) under the fewest knots within 1 px.
  await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('road'));
  await page.click('[data-action="importPath.open"]');
  await page.fill('#import-d', HEART);
  await page.clock.runFor(300);
  await page.locator('#import-dialog').screenshot({ path: join(out, 'import-fit.png') });
  written.push('import-fit.png');
  await page.click('[data-action="import.cancel"]');
  await page.close();
} finally {
  await browser.close();
  await server.close();
}
console.log(`${written.length} figures in ${out}: ${written.join(', ')}`);
