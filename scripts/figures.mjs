// npm run figures: every figure of docs/report.*.md, made by driving the real page in
// headless Chromium (the automation handle, a fixed 1280×720 viewport at DPR 2, the clock
// controlled so that the car's frames are the same every time), once in English
// (docs/figures/) and once in Chinese (docs/figures/zh/, the page opened with ?lang=zh). With no
// argument it also writes the results table into both reports (scripts/report/resultsTable.mjs);
// with a folder as the first argument it writes only the figures, there.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, findChromium } from './findChromium.mjs';
import { carFigures, plotFigures } from './report/figurePlots.mjs';
import { curveFigures, familyFigures } from './report/figureCurves.mjs';
import { carGif, exportFigure, timingFigures } from './report/figureMotion.mjs';
import { createFigurePage } from './report/figurePage.mjs';
import { FIGURE_CANVAS, withResults } from './report/resultsTable.mjs';

/** A heart with a cusp at each end, as a drawing program writes it (relative curves). */
const HEART =
  'M 320 120 c -30 -70 -150 -60 -150 30 c 0 70 90 110 150 190 c 60 -80 150 -120 150 -190 c 0 -90 -120 -100 -150 -30 z';

const root = fileURLToPath(new URL('..', import.meta.url));
const docs = join(root, 'docs');
const out = process.argv[2] ? resolve(process.argv[2]) : join(docs, 'figures');

const server = await createServer({ root, server: { port: 0, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? 'http://127.0.0.1:5173/';
const browser = await chromium.launch({
  executablePath: process.env.PLAYWRIGHT_CHROMIUM_PATH || findChromium()?.path,
  args: CHROMIUM_ARGS,
});
const written = [];

try {
  for (const lang of /** @type {const} */ (['en', 'zh'])) {
    const dir = lang === 'en' ? out : join(out, 'zh');
    mkdirSync(dir, { recursive: true });
    const fig = await createFigurePage(browser, url, lang, dir);
    const size = await fig.page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
      return { width: c.clientWidth, height: c.clientHeight };
    });
    // The results table measures the road laid out in this canvas: they must agree.
    if (size.width !== FIGURE_CANVAS.width || size.height !== FIGURE_CANVAS.height) {
      throw new Error(
        `the figures' canvas is ${size.width} × ${size.height}, resultsTable.mjs assumes ${FIGURE_CANVAS.width} × ${FIGURE_CANVAS.height}`,
      );
    }
    await fig.screenshot();
    await curveFigures(fig);
    await familyFigures(fig);
    await plotFigures(fig);
    await carFigures(fig);
    await timingFigures(fig);
    await exportFigure(fig, browser);
    await carGif(fig);
    if (lang === 'en') await importFigure(fig);
    written.push(...fig.written.map((name) => (lang === 'en' ? name : `zh/${name}`)));
    await fig.page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
if (!process.argv[2]) {
  for (const lang of /** @type {const} */ (['en', 'zh'])) {
    const file = join(docs, `report.${lang}.md`);
    writeFileSync(file, withResults(readFileSync(file, 'utf8'), lang));
  }
  console.log('results table written into docs/report.en.md and docs/report.zh.md');
}
console.log(`${written.length} figures in ${out}: ${written.join(', ')}`);

/**
 * The README's import figure: an SVG shape in the dialog, the path (grey) under the fewest knots
 * within 1 px.
 * @param {import('./report/figurePage.mjs').FigurePage} fig
 */
async function importFigure(fig) {
  const { page } = fig;
  await page.evaluate(() => /** @type {any} */ (window).cardinal.loadExample('road'));
  await page.click('[data-action="importPath.open"]');
  await page.fill('#import-d', HEART);
  await page.clock.runFor(300);
  // no pointer over a button: its hover look would differ from run to run
  await page.mouse.move(1, 1);
  await fig.elementShot('#import-dialog', 'import-fit.png', 'css');
  await page.click('[data-action="import.cancel"]');
}
