// npm run bench:ui: frame times in headless Chromium at 1280×720 while a point is dragged,
// with 1 000 and 10 000 control points at grain 20. Per frame it reports the main-thread work
// (the pointer handler plus the app's frame callback, from the page's User Timing entries)
// and the interval between animation frames; medians and 95th percentiles.
import os from 'node:os';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, findChromium } from '../scripts/findChromium.mjs';

const MOVES = 240;
const server = await createServer({ server: { port: 0, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5173/';
const found = findChromium();
const browser = await chromium.launch({ executablePath: found?.path, args: CHROMIUM_ARGS });
console.log(`UI benchmark — ${found?.path}, ${os.cpus().length} × ${os.cpus()[0]?.model}, viewport 1280×720, DPR 1`);

/** @param {number[]} values @param {number} q */
const quantile = (values, q) => {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

for (const n of [1000, 10000]) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  if (process.env.BENCH_VIEW) await page.addInitScript((v) => (globalThis.__benchView = JSON.parse(v)), process.env.BENCH_VIEW);
  await page.goto(url + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  const result = await page.evaluate(
    async ({ n, moves }) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      const w = c.clientWidth,
        h = c.clientHeight;
      // A Lissajous figure: n points spread over the canvas, every one on screen.
      const points = Array.from({ length: n }, (_, i) => {
        const t = (i / n) * 2 * Math.PI;
        return { x: w / 2 + (w / 2 - 30) * Math.sin(3 * t), y: h / 2 + (h / 2 - 30) * Math.sin(4 * t + 0.5) };
      });
      const cardinal = /** @type {any} */ (window).cardinal;
      cardinal.setState({ points, grain: 20, view: globalThis.__benchView ?? {} });
      const frame = () => new Promise((r) => requestAnimationFrame(r));
      await frame();
      await frame();
      const k = Math.floor(n / 2);
      const rect = c.getBoundingClientRect();
      const p = points[k];
      const ev = (type, x, y) =>
        new PointerEvent(type, {
          clientX: rect.left + x,
          clientY: rect.top + y,
          pointerId: 7,
          pointerType: 'mouse',
          button: 0,
          buttons: 1,
          bubbles: true,
          isPrimary: true,
        });
      c.dispatchEvent(ev('pointerdown', p.x, p.y));
      performance.clearMeasures();
      const intervals = [];
      let last = await frame();
      for (let i = 1; i <= moves; i++) {
        c.dispatchEvent(ev('pointermove', p.x + 40 * Math.sin(i / 10), p.y + 40 * Math.cos(i / 13)));
        const now = /** @type {number} */ (await frame());
        intervals.push(now - last);
        last = now;
      }
      c.dispatchEvent(ev('pointerup', p.x, p.y));
      const input = performance.getEntriesByName('cps:drag-input').map((e) => e.duration);
      const frames = performance.getEntriesByName('cps:frame').map((e) => e.duration);
      const work = frames.map((f, i) => f + (input[i] ?? 0));
      return { work, intervals, moved: cardinal.getState().points.length === n, count: frames.length };
    },
    { n, moves: MOVES },
  );
  const fmt = (v) => v.toFixed(2).padStart(6);
  console.log(
    `${String(n).padStart(6)} points, grain 20: frame work p50 ${fmt(quantile(result.work, 0.5))} ms, p95 ${fmt(quantile(result.work, 0.95))} ms` +
      ` | rAF interval p50 ${fmt(quantile(result.intervals, 0.5))} ms, p95 ${fmt(quantile(result.intervals, 0.95))} ms (${result.count} frames)`,
  );
  await page.close();
}
await browser.close();
await server.close();
