// The page the report's figures are made in (scripts/figures.mjs), and what every figure needs:
// a state to show, a caption printed in the image, a shot of the canvas or of a panel's plot,
// and several shots composed into one image. Words printed in the figures are in WORDS, in
// both of the reports' languages.
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { DEFAULT_VIEW } from '../../src/state/document.js';

/** The words the figures print themselves (the page's own words come from its translations). */
export const WORDS = Object.freeze({
  en: {
    tension: 'τ = {v}',
    catmullRom: 'τ = 0 (Catmull–Rom)',
    compare: 'current τ = 0.4, and the ghosts of five tensions',
    grain: 'grain {v}, drawn as the polyline of its samples',
    duplicate: 'duplicate: p₋₁ = p₀, |m₀| = (1 − τ)/2 · |p₁ − p₀|',
    reflect: 'reflect: p₋₁ = 2p₀ − p₁, |m₀| = (1 − τ) · |p₁ − p₀|',
    open: 'open, τ = 0.5',
    closed: 'closed, τ = 0.5',
    uniform: 'uniform, α = 0, τ = 0',
    centripetal: 'centripetal, α = 0.5, τ = 0',
    arriving: 'arriving {v}°',
    leaving: 'leaving {v}°',
    g1: 'τ = 1 at p{k}: P′ = 0 on both sides (C¹), the heading turns {v}° (not G¹)',
    screenAngles: 'headings in screen angles (y down), degrees',
    comb: 'curvature comb, τ = 0.5',
    ticks: 'τ = 0.5: ticks at equal steps of u and at equal arc length',
    local: '{family}: p{k} dragged',
    families: 'B-spline, natural spline and Cardinal (τ = 0.5) on the same points',
    kb: 'Kochanek–Bartels: p₂ with c = {c}, b = {b}, t = 0.5',
    kbGhost: 'the Cardinal ghost is the same with c = b = 0',
    shape: 'an irregular closed shape: τ = 0.3',
    heading: 'atan2(dy, dx) of the tangent',
    labHeading: "the lab's slope × 20°",
    at: 't = {v} s',
    atSpeed: '{v} px/s',
    byArc: 'by arc length',
    lab: "the lab's N samples per frame (here N = 1)",
    jumps: 'τ = 1: the heading jumps',
    speedTitle: 'speed measured on screen, both set to 100 px/s, grain 10',
    speedAxis: 'v (px/s)',
    distanceAxis: 's (px)',
    kappaTitle: 'curvature κ(s) of the road',
    kappaAxis: 'κ (1/px)',
    timing_constant: 'constant: 200 px/s',
    timing_eased: 'eased: 6 s, ease-in-out',
    timing_keys: 'keys: 120 and 320 px/s at alternate points',
    timing_limits: 'limits: 400 px/s top, 800 px/s² sideways, ±300 px/s² along',
    exportDialog: 'the CSS export, as the export dialog shows it (offset-path and @keyframes)',
    exportPage: 'exported page, halfway; ring: the app’s car; at most {v} px apart',
    blending: 'blending functions, τ = {v}',
  },
  zh: {
    tension: 'τ = {v}',
    catmullRom: 'τ = 0（Catmull–Rom）',
    compare: '当前 τ = 0.4，以及五种张力的对比曲线',
    grain: 'grain {v}，按采样点连成折线',
    duplicate: '复制：p₋₁ = p₀，|m₀| = (1 − τ)/2 · |p₁ − p₀|',
    reflect: '反射：p₋₁ = 2p₀ − p₁，|m₀| = (1 − τ) · |p₁ − p₀|',
    open: '开放，τ = 0.5',
    closed: '闭合，τ = 0.5',
    uniform: '均匀，α = 0，τ = 0',
    centripetal: '向心，α = 0.5，τ = 0',
    arriving: '到达 {v}°',
    leaving: '离开 {v}°',
    g1: 'τ = 1，p{k} 处：两侧 P′ = 0（C¹），朝向转过 {v}°（不是 G¹）',
    screenAngles: '朝向为屏幕角度（y 轴向下），单位为度',
    comb: '曲率梳，τ = 0.5',
    ticks: 'τ = 0.5：按 u 等步长和按弧长等间隔的刻度',
    local: '{family}：拖动 p{k}',
    families: '同一组点上的 B 样条、自然样条和 Cardinal 样条（τ = 0.5）',
    kb: 'Kochanek–Bartels：p₂ 取 c = {c}，b = {b}，t = 0.5',
    kbGhost: 'Cardinal 对比曲线即 c = b = 0 时的同一条曲线',
    shape: '不规则的闭合形状：τ = 0.3',
    heading: '切向量的 atan2(dy, dx)',
    labHeading: '实验原代码的 斜率 × 20°',
    at: 't = {v} 秒',
    atSpeed: '{v} 像素/秒',
    byArc: '按弧长',
    lab: '实验原法：每帧 N 个采样点（此处 N = 1）',
    jumps: 'τ = 1：朝向在此跳变',
    speedTitle: '屏幕上实测的速度，设定速度均为 100 像素/秒，grain 10',
    speedAxis: 'v（像素/秒）',
    distanceAxis: 's（像素）',
    kappaTitle: '道路的曲率 κ(s)',
    kappaAxis: 'κ（1/像素）',
    timing_constant: '匀速：200 像素/秒',
    timing_eased: '缓动：6 秒，ease-in-out',
    timing_keys: '逐点速度：各点交替为 120 和 320 像素/秒',
    timing_limits: '物理限制：最高 400 像素/秒，侧向 800 像素/秒²，纵向 ±300 像素/秒²',
    exportDialog: '导出对话框中的 CSS 导出代码（offset-path 与 @keyframes）',
    exportPage: '导出的页面（行至一半）；红圈：程序中的小车（24 个时刻中最大相距 {v} 像素）',
    blending: '混合函数，τ = {v}',
  },
});

/**
 * @typedef {object} FigurePage
 * @property {import('@playwright/test').Page} page
 * @property {'en' | 'zh'} lang
 * @property {string[]} written the figures made so far, file names
 * @property {(key: keyof typeof WORDS.en, vars?: Record<string, string | number>) => string} word
 * @property {(partial?: Record<string, unknown>, example?: string) => Promise<void>} show
 * @property {(lines: string[], corner?: 'top' | 'bottom') => Promise<void>} stamp a caption in the canvas's left corner
 * @property {(name: string, scale?: 'css' | 'device') => Promise<void>} canvasShot
 * @property {(selector: string, name: string | null, scale?: 'css' | 'device') => Promise<Buffer>} elementShot
 * @property {(name: string, images: Buffer[], options: { columns: number, width: number, captions?: string[] }) => Promise<void>} compose
 * @property {() => Promise<void>} screenshot
 * @property {(name: string, bytes: Buffer) => void} save writes a figure made some other way
 */

/**
 * Opens the app for the figures of one language, the clock stopped.
 * @param {import('@playwright/test').Browser} browser @param {string} url the dev server
 * @param {'en' | 'zh'} lang @param {string} dir where the figures go
 * @returns {Promise<FigurePage>}
 */
export async function createFigurePage(browser, url, lang, dir) {
  const page = await browser.newPage({
    viewport: { width: 1280, height: 720 },
    deviceScaleFactor: 2,
    locale: lang === 'zh' ? 'zh-CN' : 'en-US',
  });
  page.on('pageerror', (e) => {
    throw e;
  });
  await page.clock.install({ time: new Date('2026-01-01T00:00:00Z') });
  await page.clock.pauseAt(new Date('2026-01-01T00:00:01Z'));
  await page.goto(`${url}?lang=${lang}`);
  await page.waitForFunction(() => 'cardinal' in window);
  await page.clock.runFor(100);
  /** @type {string[]} */
  const written = [];
  const save = (/** @type {string} */ name, /** @type {Buffer} */ png) => {
    writeFileSync(join(dir, name), png);
    written.push(name);
  };
  /** @type {FigurePage} */
  const fig = {
    page,
    lang,
    written,
    word: (key, vars = {}) => WORDS[lang][key].replace(/\{(\w+)\}/g, (_, k) => String(vars[k])),
    show: (partial = {}, example = 'road') => show(page, partial, example),
    stamp: (lines, corner = 'bottom') => stamp(page, lines, corner),
    async canvasShot(name, scale = 'css') {
      save(name, await page.locator('#stage').screenshot({ scale }));
    },
    async elementShot(selector, name, scale = 'device') {
      const target = page.locator(selector).first();
      await target.scrollIntoViewIfNeeded();
      const png = await target.screenshot({ scale });
      if (name) save(name, png);
      return png;
    },
    save,
    async compose(name, images, options) {
      save(name, await compose(page, images, options));
    },
    async screenshot() {
      await show(page, { view: { showCar: true } }, 'road');
      await page.evaluate(() =>
        /** @type {any} */ (window).cardinal.setState({ car: { fraction: 0, playing: true, speed: 200, mode: 'arc' } }),
      );
      await page.clock.runFor(2400);
      await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
      await page.clock.runFor(50);
      save('screenshot.png', await page.screenshot({ scale: 'css' }));
      // The other figures are the canvas: the view's buttons in its corner are the page's, not
      // the curve's. (Hidden through the CSSOM, which the page's Content-Security-Policy allows.)
      await page.evaluate(() => {
        /** @type {HTMLElement} */ (document.querySelector('.view-tools')).style.display = 'none';
      });
    },
  };
  return fig;
}

/**
 * Applies a state (from an example, the car hidden) and lets the page draw it.
 * @param {import('@playwright/test').Page} page @param {Record<string, unknown>} partial
 * @param {string} example
 */
async function show(page, partial, example) {
  await page.evaluate(
    ({ partial, example, view }) => {
      const c = /** @type {any} */ (window).cardinal;
      // An example is laid out in the part of the world on screen: first the camera of a new canvas.
      const stage = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      c.setState({ camera: { x: stage.clientWidth / 2, y: stage.clientHeight / 2, zoom: 1 } });
      c.loadExample(example);
      c.setState({ tension: 0.5, grain: 20, closed: example === 'racetrack', ends: 'duplicate', alpha: 0, curve: 'cardinal' });
      c.setState({ view });
      c.setState(partial);
      // A figure shows the curve, not the toast that says an example was loaded, nor the first-time hint.
      /** @type {HTMLElement} */ (document.getElementById('status')).textContent = '';
      // nor the focus ring a click or a drag left on the canvas
      /** @type {HTMLElement | null} */ (document.activeElement)?.blur?.();
      const hint = document.getElementById('first-hint');
      if (hint) hint.style.display = 'none';
    },
    // every figure starts from the default view, without the car unless it asks for it
    { partial, example, view: { ...DEFAULT_VIEW, showCar: false } },
  );
  await page.clock.runFor(50);
}

/**
 * Prints a caption in the canvas's top-left corner, over the frame drawn last (the clock is
 * stopped, so nothing draws over it before the shot).
 * @param {import('@playwright/test').Page} page @param {string[]} lines @param {'top' | 'bottom'} corner
 */
async function stamp(page, lines, corner) {
  await page.evaluate(
    ({ lines, corner }) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
      const dpr = c.width / c.clientWidth;
      ctx.save();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.font = '600 20px system-ui, "Noto Sans CJK SC", sans-serif';
      const width = Math.max(...lines.map((l) => ctx.measureText(l).width));
      // Left: the page's legend is top right, and the corner's view buttons are hidden.
      const top = corner === 'top' ? 16 : c.clientHeight - 20 - lines.length * 28;
      ctx.fillStyle = 'rgba(255, 255, 255, 0.92)';
      ctx.fillRect(8, top - 8, width + 20, lines.length * 28 + 12);
      ctx.fillStyle = '#111827';
      ctx.textBaseline = 'top';
      lines.forEach((l, i) => ctx.fillText(l, 18, top + i * 28));
      ctx.restore();
    },
    { lines, corner },
  );
}

/**
 * Several PNGs in one image: a grid of `columns`, each cell width / columns wide (the image's
 * aspect kept), with a caption over each when given.
 * @param {import('@playwright/test').Page} page @param {Buffer[]} images
 * @param {{ columns: number, width: number, captions?: string[] }} options width in px
 * @returns {Promise<Buffer>}
 */
async function compose(page, images, { columns, width, captions = [] }) {
  const urls = images.map((b) => `data:image/png;base64,${b.toString('base64')}`);
  const data = await page.evaluate(
    async ({ urls, columns, width, captions }) => {
      const loaded = await Promise.all(
        urls.map(
          (u) =>
            new Promise((ok, fail) => {
              const img = new Image();
              img.onload = () => ok(img);
              img.onerror = () => fail(new Error('a figure part could not be read as an image'));
              img.src = u;
            }),
        ),
      );
      const gap = 16;
      const cell = (width - gap * (columns - 1)) / columns;
      const caption = captions.length > 0 ? 40 : 0;
      const heights = loaded.map((img) => (img.height * cell) / img.width);
      const rows = Math.ceil(loaded.length / columns);
      const rowHeight = Array.from({ length: rows }, (_, r) => Math.max(...heights.slice(r * columns, r * columns + columns)));
      const c = document.createElement('canvas');
      c.width = width;
      c.height = rowHeight.reduce((a, h) => a + h + caption + gap, -gap);
      const ctx = /** @type {CanvasRenderingContext2D} */ (c.getContext('2d'));
      ctx.fillStyle = '#fff';
      ctx.fillRect(0, 0, c.width, c.height);
      ctx.font = '600 26px system-ui, "Noto Sans CJK SC", sans-serif';
      ctx.fillStyle = '#111827';
      ctx.textBaseline = 'top';
      let y = 0;
      for (let r = 0; r < rows; r++) {
        for (let i = r * columns; i < Math.min(loaded.length, (r + 1) * columns); i++) {
          const x = (i % columns) * (cell + gap);
          if (captions[i]) ctx.fillText(captions[i], x + 4, y + 6);
          ctx.drawImage(loaded[i], x, y + caption, cell, heights[i]);
        }
        y += rowHeight[r] + caption + gap;
      }
      return c.toDataURL('image/png');
    },
    { urls, columns, width, captions },
  );
  return Buffer.from(data.split(',')[1], 'base64');
}
