// npm run report:pdf: docs/report.zh.pdf and docs/report.en.pdf from the Markdown reports. The
// Markdown is rendered by markdown-it, its $…$ and $$…$$ formulas typeset by KaTeX (fonts from
// node_modules, nothing from the network), and the page printed by headless Chromium on A4 with
// page numbers; the long sections start a page. A formula KaTeX cannot read stops the
// script with its text, instead of printing it raw. Output folder: docs/, or the first argument.
import { mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from '@playwright/test';
import katex from 'katex';
import MarkdownIt from 'markdown-it';
import texmath from 'markdown-it-texmath';
import { CHROMIUM_ARGS, findChromium } from './findChromium.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const docs = join(root, 'docs');
const out = process.argv[2] ? resolve(process.argv[2]) : docs;
mkdirSync(out, { recursive: true });

const STYLE = `
@page { size: A4; margin: 18mm 16mm 20mm; }
body { font: 10.5pt/1.55 "Noto Serif", "Noto Serif CJK SC", "Noto Sans CJK SC", serif; color: #111; }
:lang(zh) body, body:lang(zh) { font-family: "Noto Serif CJK SC", "Noto Sans CJK SC", serif; }
h1 { font-size: 20pt; margin: 0 0 8pt; }
h2 { font-size: 15pt; border-bottom: 1px solid #999; padding-bottom: 3pt; break-after: avoid; }
/* The long sections start a page: 2 (principle), 4 (procedure), 5 (results), 6 (discussion). */
h2:nth-of-type(2), h2:nth-of-type(4), h2:nth-of-type(5), h2:nth-of-type(6) { break-before: page; }
h3 { font-size: 12pt; margin-top: 14pt; break-after: avoid; }
p, li { orphans: 3; widows: 3; }
img { max-width: 100%; max-height: 125mm; display: block; margin: 4pt auto; break-inside: avoid; }
/* A table of figures side by side would print them too small to read: on paper they follow one
   another, full width; their settings are printed in each image, so the table's words go. */
table:has(img), table:has(img) tbody, table:has(img) tr, table:has(img) td { display: block; border: 0; padding: 0; }
table:has(img) thead, table:has(img) td:not(:has(img)) { display: none; }
.src { font: 7.5pt "Noto Sans Mono", monospace; color: #555; }
table { border-collapse: collapse; margin: 6pt 0; font-size: 9pt; break-inside: avoid; }
th, td { border: 1px solid #bbb; padding: 2pt 5pt; vertical-align: top; }
td img { margin: 0; }
code { font: 8.5pt "Noto Sans Mono", "DejaVu Sans Mono", monospace; background: #f3f4f6; padding: 0 2pt; }
pre { background: #f3f4f6; padding: 6pt; font-size: 8.5pt; white-space: pre-wrap; break-inside: avoid; }
a { color: #1d4ed8; text-decoration: none; }
eqn, section > eqn { display: block; margin: 6pt 0; break-inside: avoid; }
.katex { font-size: 1.05em; }
`;

/**
 * The report as a printable HTML page.
 * @param {string} markdown @param {'en' | 'zh'} lang
 * @param {string[]} errors formulas KaTeX refused, with its message (appended to)
 * @returns {string}
 */
function reportHtml(markdown, lang, errors) {
  const engine = {
    /** @param {string} tex @param {object} options */
    renderToString(tex, options) {
      try {
        return katex.renderToString(tex, { ...options, throwOnError: true, strict: 'ignore' });
      } catch (e) {
        errors.push(`${tex}: ${/** @type {Error} */ (e).message}`);
        throw e;
      }
    },
  };
  const md = new MarkdownIt({ html: true, linkify: false, typographer: false }).use(texmath, {
    engine,
    delimiters: 'dollars',
  });
  const katexCss = pathToFileURL(join(root, 'node_modules', 'katex', 'dist', 'katex.min.css')).href;
  // A link to a source line means nothing on paper: the file and line are printed instead.
  const body = md
    .render(markdown)
    .replace(/<a href="\.\.\/(src\/[^"#]+)#L(\d+)">([\s\S]*?)<\/a>/g, '$3 <span class="src">$1:$2</span>');
  return `<!doctype html>
<html lang="${lang === 'zh' ? 'zh-CN' : 'en'}"><head><meta charset="utf-8">
<base href="${pathToFileURL(docs).href}/">
<link rel="stylesheet" href="${katexCss}">
<style>${STYLE}</style></head>
<body>${body}</body></html>`;
}

const FOOTER = `<div style="width:100%; font: 8pt sans-serif; color: #555; text-align: center;">
<span class="pageNumber"></span> / <span class="totalPages"></span></div>`;

const browser = await chromium.launch({
  executablePath: process.env.PLAYWRIGHT_CHROMIUM_PATH || findChromium()?.path,
  args: CHROMIUM_ARGS,
});
const written = [];
try {
  for (const lang of /** @type {const} */ (['zh', 'en'])) {
    const errors = [];
    const html = reportHtml(readFileSync(join(docs, `report.${lang}.md`), 'utf8'), lang, errors);
    if (errors.length > 0) throw new Error(`report.${lang}.md: KaTeX cannot read\n${errors.join('\n')}`);
    // Loaded as a file (its <base> is docs/, so figures/ and the KaTeX fonts load as files),
    // staged in a folder of its own: nothing is written into docs/ but the PDFs.
    const page = await browser.newPage();
    const folder = mkdtempSync(join(tmpdir(), 'cps-report-'));
    const staging = join(folder, `report.${lang}.html`);
    writeFileSync(staging, html);
    try {
      await page.goto(pathToFileURL(staging).href, { waitUntil: 'load' });
      await page.evaluate(() => document.fonts.ready);
      const file = join(out, `report.${lang}.pdf`);
      await page.pdf({
        path: file,
        format: 'A4',
        printBackground: true,
        displayHeaderFooter: true,
        headerTemplate: '<div></div>',
        footerTemplate: FOOTER,
        margin: { top: '18mm', bottom: '20mm', left: '16mm', right: '16mm' },
      });
      written.push(file);
    } finally {
      rmSync(folder, { recursive: true, force: true });
      await page.close();
    }
  }
} finally {
  await browser.close();
}
console.log(`wrote ${written.join(', ')}`);
