import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';

/** @param {Buffer} pdf @returns {number} the page objects Chromium's PDF writer emits, one per page */
const pages = (pdf) => pdf.toString('latin1').match(/\/Type\s*\/Page(?![s\w])/g)?.length ?? 0;

test('npm run report:pdf prints both reports, each section on its own pages, every formula typeset', async () => {
  test.setTimeout(120000);
  const out = mkdtempSync(join(tmpdir(), 'cps-pdf-'));
  try {
    // The script stops with an error when KaTeX cannot read a formula.
    execFileSync(process.execPath, ['scripts/report-pdf.mjs', out], { stdio: 'pipe', timeout: 110000 });
    for (const lang of ['en', 'zh']) {
      const md = readFileSync(`docs/report.${lang}.md`, 'utf8');
      const sections = md.match(/^## /gm)?.length ?? 0;
      expect(sections).toBe(7);
      const pdf = readFileSync(join(out, `report.${lang}.pdf`));
      expect(pdf.subarray(0, 5).toString()).toBe('%PDF-');
      // the first section shares the title's page, every later one starts its own: a page or more each
      expect(pages(pdf)).toBeGreaterThanOrEqual(sections);
      // KaTeX's own fonts are embedded: the formulas were typeset, not printed as TeX
      expect(pdf.toString('latin1')).toMatch(/KaTeX_Main/);
      // every figure the report shows is in it (Chromium embeds an image once however often shown)
      const figures = new Set(md.match(/\]\(figures\/[^)]+\)/g));
      expect(pdf.toString('latin1').match(/\/Subtype\s*\/Image/g)?.length ?? 0).toBeGreaterThanOrEqual(figures.size);
    }
    // nothing staged in docs/: only the PDFs are written, and here into the folder given
    expect(readdirSync('docs').filter((f) => f.startsWith('.report'))).toEqual([]);
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});
