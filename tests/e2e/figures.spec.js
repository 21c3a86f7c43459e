import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';

test('npm run figures makes every figure both reports reference, in each one’s language', async () => {
  test.setTimeout(300000);
  const out = mkdtempSync(join(tmpdir(), 'cps-figures-'));
  const reports = ['docs/report.en.md', 'docs/report.zh.md'];
  const before = reports.map((r) => readFileSync(r, 'utf8'));
  /** @returns {string[]} every file under docs/figures with its size and time, to see that none changed */
  const figureFiles = () =>
    readdirSync('docs/figures', { recursive: true, withFileTypes: true })
      .filter((e) => e.isFile())
      .map((e) => join(e.parentPath, e.name))
      .map((f) => `${f} ${statSync(f).size} ${statSync(f).mtimeMs}`)
      .sort();
  const figuresBefore = figureFiles();
  try {
    execFileSync(process.execPath, ['scripts/figures.mjs', out], { stdio: 'pipe', timeout: 290000 });
    for (const report of reports) {
      const refs = [...readFileSync(report, 'utf8').matchAll(/\]\(figures\/([^)]+\.(?:png|gif))\)/g)].map((m) => m[1]);
      expect(refs.length).toBeGreaterThan(20);
      for (const name of [...refs, 'screenshot.png']) {
        expect(existsSync(join(out, name)), name).toBe(true);
        // a real PNG or GIF, not an empty file
        const head = readFileSync(join(out, name)).subarray(0, 6).toString('latin1');
        expect(head, name).toMatch(name.endsWith('.gif') ? /^GIF89a$/ : /^.PNG/);
      }
      // the animated figure: many frames, and within the megabyte
      const gif = readFileSync(join(out, refs.find((r) => r.endsWith('.gif')) ?? 'car.gif'));
      expect(gif.length).toBeLessThan(1024 * 1024);
      expect(gif.toString('latin1').split('\x21\xf9\x04').length - 1).toBeGreaterThan(50);
    }
    // With a folder given, the script writes figures only: the reports are not touched.
    expect(reports.map((r) => readFileSync(r, 'utf8'))).toEqual(before);
    expect(figureFiles()).toEqual(figuresBefore);
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});
