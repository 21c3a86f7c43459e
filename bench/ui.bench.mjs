// npm run bench:ui: frame times in headless Chromium at 1280×720 while a point is dragged, with
// 1 000 and 10 000 control points at grain 20, while a point is dragged at zoom 4, and while a
// 20 000-point path is panned at zoom 0.1. Per frame it reports the main-thread work (the
// pointer handler plus the app's frame callback, from the page's User Timing entries) and the
// interval between animation frames; medians and 95th percentiles. Then 5 s of the road example
// playing, at DPR 1 and 2: main-thread task, script and layout time and the frame callbacks;
// the JS heap of a 20 000-point session after a collection; the single file's start from file://.
// --only <word> runs the rows whose label has it (playback, memory, single file, 20000…).
// npm run bench:ui -- --compare <git-ref>: the page at <git-ref> (its index.html, src/ and
// assets/, extracted with `git archive` and served by a second Vite server) against the working
// tree, each row measured old, new, old, new… in one run, printing the ratio new / old of the
// medians: above 1 the new page is slower.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, symlinkSync } from 'node:fs';
import os from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, findChromium } from '../scripts/findChromium.mjs';

const compareAt = process.argv.indexOf('--compare');
const ref = compareAt >= 0 ? process.argv[compareAt + 1] : null;
if (compareAt >= 0 && (!ref || ref.startsWith('--'))) throw new Error('usage: npm run bench:ui -- --compare <git-ref>');
const ROUNDS = Number(process.env.BENCH_ROUNDS || 3);
// --only <word>: the rows (and playback lines) whose label contains it, e.g. --only playback.
const onlyAt = process.argv.indexOf('--only');
const only = onlyAt >= 0 ? String(process.argv[onlyAt + 1] ?? '') : '';
const wanted = (/** @type {string} */ label) => label.includes(only);

const MOVES = 240;
/** The guides a drag is measured with in the performance issue's rows. */
const GUIDES = { showSamples: true, showPolygon: true, showTangents: true };
/**
 * The rows: how many points, the path's size (1: the canvas; 10: ten canvases wide, for the
 * zoomed-out pan), the zoom, and what the pointer does (drag the middle point, or pan with the
 * middle button).
 */
const ROWS = [
  { label: 'drag', n: 1000, scale: 1, zoom: 1, gesture: 'drag' },
  { label: 'drag', n: 10000, scale: 1, zoom: 1, gesture: 'drag' },
  { label: 'drag at zoom 4', n: 1000, scale: 1, zoom: 4, gesture: 'drag' },
  { label: 'pan at zoom 0.1', n: 20000, scale: 10, zoom: 0.1, gesture: 'pan' },
  // The performance issue's drag: samples, polygon and tangents shown, at the editor's limit.
  { label: 'drag, samples, polygon, tangents', n: 1000, scale: 1, zoom: 1, gesture: 'drag', view: GUIDES },
  { label: 'drag, samples, polygon, tangents', n: 20000, scale: 1, zoom: 1, gesture: 'drag', view: GUIDES },
  // The compare overlays on: five τ ghosts and the three other families, following the drag.
  {
    label: 'drag, compare τ and families',
    n: 10000,
    scale: 1,
    zoom: 1,
    gesture: 'drag',
    view: { compare: true, compareFamilies: true },
  },
];
/** A Vite dev server of a folder (the working tree, or the old page), and its address. @param {string} [root] */
async function serve(root) {
  const server = await createServer({ root, configFile: false, server: { port: 0, host: '127.0.0.1' }, logLevel: 'error' });
  await server.listen();
  return { server, url: server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5173/' };
}

/** The page at a git ref, in a temporary folder with this checkout's node_modules. @param {string} at */
function extract(at) {
  const dir = mkdtempSync(join(os.tmpdir(), 'cps-bench-ui-'));
  const tar = execFileSync('git', ['archive', '--format=tar', at, 'index.html', 'src', 'assets'], { maxBuffer: 1 << 28 });
  execFileSync('tar', ['-x', '-C', dir], { input: tar });
  symlinkSync(resolve('node_modules'), join(dir, 'node_modules'));
  return dir;
}

const now = await serve(undefined);
const oldDir = ref ? extract(ref) : null;
const before = oldDir ? await serve(oldDir) : null;
const found = findChromium();
const browser = await chromium.launch({ executablePath: found?.path, args: CHROMIUM_ARGS });
console.log(`UI benchmark — ${found?.path}, ${os.cpus().length} × ${os.cpus()[0]?.model}, viewport 1280×720, DPR 1`);

/** @param {number[]} values @param {number} q */
const quantile = (values, q) => {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

/**
 * One row, in the page: the path, the camera (centred on the middle point), then MOVES pointer
 * moves, one per animation frame.
 * @param {{ n: number, scale: number, zoom: number, gesture: string, moves: number }} row
 */
async function inPage({ n, scale, zoom, gesture, moves }) {
  const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
  const w = c.clientWidth * scale,
    h = c.clientHeight * scale;
  // A Lissajous figure: n points spread over the path's box.
  const points = Array.from({ length: n }, (_, i) => {
    const t = (i / n) * 2 * Math.PI;
    return { x: w / 2 + (w / 2 - 30) * Math.sin(3 * t), y: h / 2 + (h / 2 - 30) * Math.sin(4 * t + 0.5) };
  });
  const cardinal = /** @type {any} */ (window).cardinal;
  const k = Math.floor(n / 2);
  const camera =
    zoom === 1 ? undefined : { x: gesture === 'pan' ? w / 2 : points[k].x, y: gesture === 'pan' ? h / 2 : points[k].y, zoom };
  cardinal.setState({ points, grain: 20, view: globalThis.__benchView ?? {}, ...(camera ? { camera } : {}) });
  const frame = () => new Promise((r) => requestAnimationFrame(r));
  await frame();
  await frame();
  const rect = c.getBoundingClientRect();
  const p = gesture === 'pan' ? { x: rect.width / 2, y: rect.height / 2 } : cardinal.toScreen(points[k]);
  const button = gesture === 'pan' ? 1 : 0;
  const ev = (type, x, y) =>
    new PointerEvent(type, {
      clientX: rect.left + x,
      clientY: rect.top + y,
      pointerId: 7,
      pointerType: 'mouse',
      button: type === 'pointermove' ? -1 : button,
      buttons: button === 1 ? 4 : 1,
      bubbles: true,
      isPrimary: true,
    });
  const before = JSON.stringify(gesture === 'pan' ? cardinal.getState().camera : cardinal.getState().points[k]);
  c.dispatchEvent(ev('pointerdown', p.x, p.y));
  const intervals = [];
  // dispatchEvent runs every listener before it returns: the input's whole cost, whichever
  // handler (the point's drag, the view's pan) takes the move. A browser delivers input after
  // the last frame's rendering, on a laid-out page: so does this (a task after the frame).
  // Dispatched straight from the frame's promise, the first listener to read the canvas's box
  // paid for laying out what the frame had just written (2.8 of 3.3 ms at 1 000 points).
  const input = [];
  const afterRendering = () => new Promise((r) => setTimeout(r, 0));
  let last = await frame();
  // The frame the press drew is not a move's: frame i and move i pair up from here.
  performance.clearMeasures();
  for (let i = 1; i <= moves; i++) {
    await afterRendering();
    const start = performance.now();
    c.dispatchEvent(ev('pointermove', p.x + 40 * Math.sin(i / 10), p.y + 40 * Math.cos(i / 13)));
    input.push(performance.now() - start);
    const now = /** @type {number} */ (await frame());
    intervals.push(now - last);
    last = now;
  }
  const after = JSON.stringify(gesture === 'pan' ? cardinal.getState().camera : cardinal.getState().points[k]);
  c.dispatchEvent(ev('pointerup', p.x, p.y));
  // A gesture that moved nothing measured nothing: no row rather than a wrong one.
  if (after === before) throw new Error(`the ${gesture} moved nothing`);
  const frames = performance.getEntriesByName('cps:frame').map((e) => e.duration);
  const work = frames.map((f, i) => f + (input[i] ?? 0));
  return { work, intervals, count: frames.length };
}

/**
 * One row in a fresh page of the page at `url`.
 * @param {string} url @param {(typeof ROWS)[number]} row
 */
async function measure(url, row) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  const view = row.view ?? (process.env.BENCH_VIEW ? JSON.parse(process.env.BENCH_VIEW) : null);
  if (view) await page.addInitScript((v) => (globalThis.__benchView = v), view);
  await page.goto(url + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  const result = await page.evaluate(inPage, { ...row, moves: MOVES });
  await page.close();
  return result;
}

/**
 * 5 s of the road example with the car playing, in a fresh page at `url`: the main thread's task,
 * script and layout time over those 5 s (Chrome DevTools Protocol Performance.getMetrics) and the
 * animation-frame callbacks that ran, counted by a wrapper installed before the page's code.
 * @param {string} url @param {number} dpr
 * @returns {Promise<{ task: number, script: number, layout: number, callbacks: number, seconds: number }>} ms, ms, ms
 */
async function playback(url, dpr) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: dpr });
  await page.addInitScript(() => {
    const raf = window.requestAnimationFrame.bind(window);
    /** @type {any} */ (window).__callbacks = 0;
    window.requestAnimationFrame = (cb) =>
      raf((t) => {
        /** @type {any} */ (window).__callbacks++;
        cb(t);
      });
  });
  await page.goto(url + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('road'));
  await page.waitForTimeout(500);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const metric = async () => Object.fromEntries((await cdp.send('Performance.getMetrics')).metrics.map((m) => [m.name, m.value]));
  const before = await metric();
  const start = await page.evaluate(() => {
    /** @type {any} */ (window).__callbacks = 0;
    /** @type {any} */ (window).cardinal.play();
    return performance.now();
  });
  await page.waitForTimeout(5000);
  const { callbacks, end } = await page.evaluate(() => ({
    callbacks: /** @type {any} */ (window).__callbacks,
    end: performance.now(),
  }));
  const after = await metric();
  await page.close();
  const ms = (/** @type {string} */ name) => (after[name] - before[name]) * 1000;
  return {
    task: ms('TaskDuration'),
    script: ms('ScriptDuration'),
    layout: ms('LayoutDuration'),
    callbacks,
    seconds: (end - start) / 1000,
  };
}

/** @param {Awaited<ReturnType<typeof playback>>} r */
const playbackLine = (r) =>
  `task ${r.task.toFixed(0).padStart(5)} ms (${((r.task / (r.seconds * 1000)) * 100).toFixed(1)} %), script ${r.script.toFixed(0)} ms, layout ${r.layout.toFixed(0)} ms, ` +
  `${r.callbacks} frame callbacks in ${r.seconds.toFixed(2)} s (${(r.callbacks / r.seconds).toFixed(1)}/s)`;

const fmt = (/** @type {number} */ v) => v.toFixed(2).padStart(6);
const nameOf = (/** @type {(typeof ROWS)[number]} */ row) =>
  `${String(row.n).padStart(6)} points, grain 20, ${row.label}:`.padEnd(48);
if (!before) {
  for (const row of ROWS.filter((r) => wanted(nameOf(r)))) {
    const result = await measure(now.url, row);
    console.log(
      `${nameOf(row)} frame work p50 ${fmt(quantile(result.work, 0.5))} ms, p95 ${fmt(quantile(result.work, 0.95))} ms` +
        ` | rAF interval p50 ${fmt(quantile(result.intervals, 0.5))} ms, p95 ${fmt(quantile(result.intervals, 0.95))} ms (${result.count} frames)`,
    );
  }
} else {
  console.log(`the working tree against ${ref}, ${ROUNDS} alternating rounds a row; frame work, ms (all frames of the rounds)`);
  for (const row of ROWS.filter((r) => wanted(nameOf(r)))) {
    const old = { work: /** @type {number[]} */ ([]), intervals: /** @type {number[]} */ ([]) };
    const fresh = { work: /** @type {number[]} */ ([]), intervals: /** @type {number[]} */ ([]) };
    for (let r = 0; r < ROUNDS; r++) {
      for (const [url, into] of /** @type {const} */ ([
        [before.url, old],
        [now.url, fresh],
      ])) {
        const result = await measure(url, row);
        into.work.push(...result.work);
        into.intervals.push(...result.intervals);
      }
    }
    const p = (/** @type {number[]} */ v, /** @type {number} */ q) => quantile(v, q);
    console.log(
      `${nameOf(row)} work p50 ${fmt(p(old.work, 0.5))} → ${fmt(p(fresh.work, 0.5))} (${(p(fresh.work, 0.5) / p(old.work, 0.5)).toFixed(2)}×),` +
        ` p95 ${fmt(p(old.work, 0.95))} → ${fmt(p(fresh.work, 0.95))} | interval p95 ${fmt(p(old.intervals, 0.95))} → ${fmt(p(fresh.intervals, 0.95))}`,
    );
  }
}
// Playback: 5 s of the road example with the car playing (the performance issue's first target).
for (const dpr of [1, 2]) {
  const label = `playback, road example, 1280×800, DPR ${dpr}:`.padEnd(48);
  if (!wanted(label)) continue;
  if (!before) console.log(`${label} ${playbackLine(await playback(now.url, dpr))}`);
  else {
    const old = await playback(before.url, dpr);
    const fresh = await playback(now.url, dpr);
    console.log(
      `${label} before ${playbackLine(old)}\n${''.padEnd(48)} now    ${playbackLine(fresh)} (${(fresh.task / old.task).toFixed(2)}× task)`,
    );
  }
}
// Memory: a 20 000-point session (the path set, a drag of MOVES moves, the car played for a
// second), then the JS heap after a collection (DevTools Protocol).
if (wanted('memory')) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  await page.goto(now.url + '?lang=en');
  await page.waitForFunction(() => 'cardinal' in window);
  const cdp = await page.context().newCDPSession(page);
  const heap = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    return (await cdp.send('Runtime.getHeapUsage')).usedSize / 2 ** 20;
  };
  const empty = await heap();
  await page.evaluate(inPage, { n: 20000, scale: 1, zoom: 1, gesture: 'drag', moves: MOVES });
  await page.evaluate(() => /** @type {any} */ (window).cardinal.play());
  await page.waitForTimeout(1000);
  await page.evaluate(() => /** @type {any} */ (window).cardinal.pause());
  const session = await heap();
  await page.close();
  console.log(
    `${'memory, 20 000-point session:'.padEnd(48)} JS heap after GC ${session.toFixed(1)} MB (the page alone ${empty.toFixed(1)} MB)`,
  );
}
// The single file from file:// (npm run build's dist/cardinal-path-studio.html): first
// contentful paint and the app's mark after the first frame that draws the path, over ten loads.
if (wanted('single file')) {
  const dir = mkdtempSync(join(os.tmpdir(), 'cps-bench-single-'));
  execFileSync('node', ['scripts/build.mjs', dir], { stdio: 'ignore' });
  const url = pathToFileURL(join(dir, 'cardinal-path-studio.html')).href + '?lang=en';
  const paints = [];
  const shown = [];
  for (let i = 0; i < 10; i++) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await page.goto(url);
    await page.waitForFunction(
      () =>
        performance.getEntriesByName('cps:path-shown').length > 0 &&
        performance.getEntriesByName('first-contentful-paint').length > 0,
    );
    const times = await page.evaluate(() => ({
      paint: performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? NaN,
      shown: performance.getEntriesByName('cps:path-shown')[0].startTime,
    }));
    paints.push(times.paint);
    shown.push(times.shown);
    await page.close();
  }
  rmSync(dir, { recursive: true, force: true });
  const range = (/** @type {number[]} */ v) => `${fmt(quantile(v, 0.5))} ms (${fmt(Math.min(...v))}–${fmt(Math.max(...v))})`;
  console.log(
    `${'single file from file://, 10 loads:'.padEnd(48)} first contentful paint ${range(paints)}, path on screen ${range(shown)}`,
  );
}
await browser.close();
await now.server.close();
if (before) await before.server.close();
if (oldDir) rmSync(oldDir, { recursive: true, force: true });
