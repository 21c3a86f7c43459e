// `npm test`: make sure a Chromium is there, print which one once, then run the unit tests
// (Vitest) and the browser tests (Playwright). Dependencies were installed by ensure-deps.mjs.
import { execSync, spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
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
const steps = [
  ['vitest', ['run', ...args]],
  ['playwright', ['test']],
];
let failed = false;
for (const [bin, binArgs] of steps) {
  const result = spawnSync('npx', ['--no-install', bin, ...binArgs], { stdio: 'inherit', env });
  if (result.status !== 0) failed = true;
}
process.exit(failed ? 1 : 0);
