import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';

test('npm run figures makes every figure the reports reference', async () => {
  test.setTimeout(180000);
  const out = mkdtempSync(join(tmpdir(), 'cps-figures-'));
  try {
    execFileSync(process.execPath, ['scripts/figures.mjs', out], { stdio: 'pipe', timeout: 170000 });
    const report = readFileSync('docs/report.en.md', 'utf8');
    const refs = [...report.matchAll(/\]\(figures\/([^)]+\.png)\)/g)].map((m) => m[1]);
    for (const name of [...refs, 'screenshot.png']) {
      expect(existsSync(join(out, name)), name).toBe(true);
      // a real PNG, not an empty file
      expect(readFileSync(join(out, name)).subarray(1, 4).toString()).toBe('PNG');
    }
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});
