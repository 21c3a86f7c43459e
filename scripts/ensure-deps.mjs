// Installs dependencies when node_modules is missing or older than the lockfile, so that
// `npm start` and `npm test` work on a fresh clone by themselves. Uses only Node built-ins:
// it runs before anything is installed.
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { execSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const root = fileURLToPath(new URL('..', import.meta.url));
const lock = join(root, 'package-lock.json');
const stamp = join(root, 'node_modules', '.cardinal-deps-stamp');

const digest = createHash('sha256')
  .update(readFileSync(join(root, 'package.json')))
  .update(existsSync(lock) ? readFileSync(lock) : '')
  .digest('hex');

const current = existsSync(stamp) ? readFileSync(stamp, 'utf8').trim() : '';
if (current !== digest) {
  const command = existsSync(lock) ? 'npm ci --no-audit --no-fund' : 'npm install --no-audit --no-fund';
  console.log(`[deps] node_modules is missing or out of date: running ${command}`);
  execSync(command, { cwd: root, stdio: 'inherit' });
  writeFileSync(stamp, digest + '\n');
}
