import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const docs = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'docs');
const reports = ['report.en.md', 'report.zh.md'].map((name) => ({ name, text: readFileSync(join(docs, name), 'utf8') }));

/** @param {string} text */
const figures = (text) => [...text.matchAll(/\]\((figures\/[^)]+\.png)\)/g)].map((m) => m[1]);

describe('the reports', () => {
  it.each(reports)('$name references only figures that exist', ({ text }) => {
    const refs = figures(text);
    expect(refs.length).toBeGreaterThanOrEqual(18);
    for (const ref of refs) expect(existsSync(join(docs, ref)), ref).toBe(true);
  });

  it('have the same figures in both languages', () => {
    expect(figures(reports[1].text)).toEqual(figures(reports[0].text));
  });

  it.each(reports)('$name links to source lines that hold the quoted code', ({ text }) => {
    const links = [...text.matchAll(/\[`([^`]+)`\]\((\.\.\/src\/[^)#]+)#L(\d+)\)/g)];
    expect(links.length).toBeGreaterThanOrEqual(20);
    for (const [, code, file, line] of links) {
      const lines = readFileSync(join(docs, file), 'utf8').split('\n');
      expect(lines[Number(line) - 1] ?? '', `${file}#L${line}`).toContain(code);
    }
  });
});
