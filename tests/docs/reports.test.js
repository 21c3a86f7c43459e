import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const docs = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'docs');
const reports = ['report.en.md', 'report.zh.md'].map((name) => ({ name, text: readFileSync(join(docs, name), 'utf8') }));

/** @param {string} text @returns {string[]} the figures a report shows, as written */
const figures = (text) => [...text.matchAll(/\]\((figures\/[^)]+\.(?:png|gif))\)/g)].map((m) => m[1]);

/** The folder each report's figures come from: English in figures/, Chinese in figures/zh/. */
const FOLDER = { 'report.en.md': /^figures\/[^/]+$/, 'report.zh.md': /^figures\/zh\/[^/]+$/ };

describe('the reports', () => {
  it.each(reports)('$name references only figures that exist, in its own language', ({ name, text }) => {
    const refs = figures(text);
    expect(refs.length).toBeGreaterThanOrEqual(28);
    for (const ref of refs) {
      expect(existsSync(join(docs, ref)), ref).toBe(true);
      expect(ref, `${name} shows ${ref}`).toMatch(FOLDER[/** @type {keyof typeof FOLDER} */ (name)]);
    }
  });

  it('have the same figures in both languages, in the same order', () => {
    const names = (/** @type {string} */ text) => figures(text).map((f) => f.split('/').pop());
    expect(names(reports[1].text)).toEqual(names(reports[0].text));
  });

  it('have the same sections in both languages, with a lab report’s parts', () => {
    const sections = (/** @type {string} */ text) => [...text.matchAll(/^## (\d+)\. /gm)].map((m) => m[1]);
    expect(sections(reports[0].text)).toEqual(['1', '2', '3', '4', '5', '6', '7']);
    expect(sections(reports[1].text)).toEqual(sections(reports[0].text));
    for (const title of ['实验目的', '实验原理', '实验平台', '实验步骤', '实验结果', '讨论', '实验感悟']) {
      expect(reports[1].text).toMatch(new RegExp(`^## \\d\\. ${title}$`, 'm'));
    }
  });

  it.each(reports)('$name links to source lines that hold the quoted code', ({ text }) => {
    const links = [...text.matchAll(/\[`([^`]+)`\]\((\.\.\/src\/[^)#]+)#L(\d+)\)/g)];
    expect(links.length).toBeGreaterThanOrEqual(20);
    for (const [, code, file, line] of links) {
      const lines = readFileSync(join(docs, file), 'utf8').split('\n');
      expect(lines[Number(line) - 1] ?? '', `${file}#L${line}`).toContain(code);
    }
  });

  it('say tension in Chinese as 张力, naming the handout’s 张量 once as the wrong word', () => {
    const zh = reports[1].text;
    const note = /实验讲义称之为“张量”，但张量是 tensor，是另一个概念；本文统一用标准术语“张力”。/;
    expect(zh).toMatch(note);
    expect(zh.replace(note, '')).not.toContain('张量');
    expect(zh.match(/张力/g)?.length).toBeGreaterThan(10);
    for (const phrase of ['把一切整理成', '间距跟随参数', '冲过头']) expect(zh).not.toContain(phrase);
  });
});
