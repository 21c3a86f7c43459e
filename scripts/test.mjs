// `npm test`: make sure a Chromium is there, print which one once, then run the unit tests
// (Vitest) and the browser tests (Playwright). Dependencies were installed by ensure-deps.mjs.
import { execSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromiumVersion, findChromium } from './findChromium.mjs';

let found = findChromium();
if (!found) {
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  if (root && existsSync('/etc/debian_version')) {
    console.log("[test] no Chromium found: installing Debian's chromium with apt-get");
    execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', { stdio: 'inherit' });
    found = findChromium();
  }
}
if (!found) {
  console.error(
    'No Chromium found: install Chrome or Chromium (Debian: apt-get install chromium) or set PLAYWRIGHT_CHROMIUM_PATH to its executable.',
  );
  process.exit(1);
}
console.log(`[test] Chromium: ${found.path} (${chromiumVersion(found.path)}, from ${found.source})`);
const env = { ...process.env, PLAYWRIGHT_CHROMIUM_PATH: found.path };

const args = process.argv.slice(2);
const reports = mkdtempSync(join(tmpdir(), 'cps-test-'));
const unitReport = join(reports, 'vitest.json');
const browserReport = join(reports, 'playwright.json');
const steps = [
  ['vitest', ['run', '--reporter=default', '--reporter=json', `--outputFile.json=${unitReport}`, ...args], {}],
  ['playwright', ['test', '--reporter=list,json'], { PLAYWRIGHT_JSON_OUTPUT_NAME: browserReport }],
];
let failed = false;
for (const [bin, binArgs, extraEnv] of steps) {
  const result = spawnSync('npx', ['--no-install', bin, ...binArgs], { stdio: 'inherit', env: { ...env, ...extraEnv } });
  if (result.status !== 0) failed = true;
}

// One closing line for both suites, in the plain form CI reads: "tests: N passed, N failed".
const counts = { passed: 0, failed: 0 };
try {
  const unit = JSON.parse(readFileSync(unitReport, 'utf8'));
  counts.passed += unit.numPassedTests;
  counts.failed += unit.numFailedTests;
} catch {
  failed = true;
}
try {
  const { stats } = JSON.parse(readFileSync(browserReport, 'utf8'));
  counts.passed += stats.expected + stats.flaky;
  counts.failed += stats.unexpected;
} catch {
  failed = true;
}
rmSync(reports, { recursive: true, force: true });
if (counts.passed === 0) failed = true;
console.log(`tests: ${counts.passed} passed, ${counts.failed} failed`);
process.exit(failed ? 1 : 0);
