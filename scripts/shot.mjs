// Dev helper: node scripts/shot.mjs URL out.png [width height dpr] — a headless screenshot.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './findChromium.mjs';

const [url, out, w = '1280', hgt = '720', dpr = '1'] = process.argv.slice(2);
const browser = await chromium.launch({ executablePath: findChromium()?.path, args: CHROMIUM_ARGS });
const page = await browser.newPage({ viewport: { width: +w, height: +hgt }, deviceScaleFactor: +dpr });
const errors = [];
page.on('pageerror', (e) => errors.push(e.message));
page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
await page.goto(url);
await page.waitForTimeout(500);
if (process.env.SHOT_EVAL) await page.evaluate(process.env.SHOT_EVAL);
await page.waitForTimeout(Number(process.env.SHOT_WAIT ?? 200));
await page.screenshot({ path: out });
console.log(errors.length ? 'errors: ' + errors.join(' | ') : 'no errors');
await browser.close();
