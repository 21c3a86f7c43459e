// Installs dependencies when node_modules does not match package-lock.json, so that `npm start`
// and `npm test` work on a fresh clone by themselves, and cost nothing after a plain `npm ci`.
// It asks npm's own record of the install (node_modules/.package-lock.json) rather than a stamp
// of its own, which an install by hand would not write. Node built-ins only: it runs before
// anything is installed. Prints nothing when there is nothing to do.
import { readFileSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';
import { depsUpToDate, lockMatchesManifest } from './depsUpToDate.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const HIDDEN = 'node_modules/.package-lock.json';

/**
 * @param {string} path relative to the project root
 * @returns {any} the parsed file, or null when it is missing or not JSON (both mean: install)
 */
function readJson(path) {
  try {
    return JSON.parse(readFileSync(join(root, path), 'utf8'));
  } catch {
    return null;
  }
}

/** @returns {{ ok: boolean, reason: string }} whether what is installed matches package-lock.json */
function installed() {
  const hidden = readJson(HIDDEN);
  if (!hidden) return { ok: false, reason: `${HIDDEN} is missing, so npm has installed nothing here` };
  return depsUpToDate(readJson('package-lock.json'), hidden);
}

const manifest = readJson('package.json');
if (!manifest) throw new Error(`cannot read ${join(root, 'package.json')}`);
const lock = readJson('package-lock.json');
// A stale lockfile (package.json names something it lacks) makes npm ci fail; npm install
// resolves the difference and rewrites it.
const lockState = lock ? lockMatchesManifest(manifest, lock) : { ok: false, reason: 'package-lock.json is missing' };
const state = lockState.ok ? installed() : lockState;
if (!state.ok) {
  const command = lockState.ok ? 'npm ci --no-audit --no-fund' : 'npm install --no-audit --no-fund';
  console.log(`[deps] ${state.reason}: running ${command}`);
  execSync(command, { cwd: root, stdio: 'inherit' });
  const after = installed();
  // Otherwise every later start would install again without saying why.
  if (!after.ok) {
    console.warn(
      `[deps] after ${command}, node_modules still differs from package-lock.json (${after.reason}).` +
        ' Is npm set to leave out dev, optional or peer packages (NODE_ENV=production, omit=…)?',
    );
  }
}
