import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { resultsMarkdown, resultsTable, TABLE_BEGIN, TABLE_END, withResults } from '../../scripts/report/resultsTable.mjs';

const docs = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'docs');

describe('the reports’ results table', () => {
  const rows = resultsTable();

  it.each(/** @type {const} */ (['en', 'zh']))('in report.%s.md is what the script computes now', (lang) => {
    const text = readFileSync(join(docs, `report.${lang}.md`), 'utf8');
    const start = text.indexOf(TABLE_BEGIN);
    const end = text.indexOf(TABLE_END);
    expect(start).toBeGreaterThan(0);
    expect(text.slice(start + TABLE_BEGIN.length + 1, end)).toBe(resultsMarkdown(lang, rows));
    expect(withResults(text, lang)).toBe(text);
  });

  it('measures what the reports say of it', () => {
    const s = (/** @type {number} */ tension) => (1 - tension) / 2;
    // the largest distance from the control polygon in proportion to s
    for (const r of rows) expect(r.fromPolygon).toBeCloseTo((rows[0].fromPolygon * s(r.tension)) / s(0), 6);
    // the arc length falls as τ grows, towards the polygon's
    for (let i = 1; i < rows.length; i++) expect(rows[i].length).toBeLessThan(rows[i - 1].length);
    // G¹ below τ = 1; at τ = 1 a corner, and κ = 0 on straight segments
    for (const r of rows.slice(0, -1)) expect(r.headingJump).toBeLessThan(1e-6);
    const straight = rows[rows.length - 1];
    expect(straight.tension).toBe(1);
    expect(straight.headingJump).toBeGreaterThan(30);
    expect(straight.maxCurvature).toBeLessThan(1e-6);
    // the tighter curve turns more sharply near its points
    for (let i = 1; i < rows.length - 1; i++) expect(rows[i].maxCurvature).toBeGreaterThan(rows[i - 1].maxCurvature);
  });

  it('refuses a report without its markers, instead of dropping the table', () => {
    expect(() => withResults('# no table here', 'en')).toThrow(/markers/);
  });
});
