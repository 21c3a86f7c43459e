// Finds a Chromium for Playwright, in the order the README promises:
// PLAYWRIGHT_CHROMIUM_PATH / CHROME_PATH, a system Chrome or Chromium, Playwright's own download.
import { execFileSync } from 'node:child_process';
import { accessSync, constants, existsSync } from 'node:fs';
import { createRequire } from 'node:module';

const SYSTEM_PATHS = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/snap/bin/chromium',
  '/opt/google/chrome/chrome',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
];

/** @param {string} file */
function executable(file) {
  try {
    accessSync(file, constants.X_OK);
    return true;
  } catch {
    return false;
  }
}

/** @returns {{ path: string, source: string } | null} */
export function findChromium() {
  for (const name of ['PLAYWRIGHT_CHROMIUM_PATH', 'CHROME_PATH']) {
    const value = process.env[name];
    if (value && executable(value)) return { path: value, source: name };
  }
  for (const file of SYSTEM_PATHS) if (executable(file)) return { path: file, source: 'system' };
  try {
    const require = createRequire(import.meta.url);
    const { chromium } = require('playwright-core');
    const file = chromium.executablePath();
    if (file && existsSync(file)) return { path: file, source: "Playwright's download" };
  } catch {
    // playwright-core not installed yet, or no browser downloaded: fall through
  }
  return null;
}

/** @param {string} file */
export function chromiumVersion(file) {
  try {
    // stderr is dropped: Debian's wrapper script prints shell noise there on large-memory machines
    return execFileSync(file, ['--version'], { encoding: 'utf8', timeout: 30000, stdio: ['ignore', 'pipe', 'ignore'] }).trim();
  } catch {
    return 'version unknown';
  }
}

/** Launch arguments that headless Chromium needs as root and with no network. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];
