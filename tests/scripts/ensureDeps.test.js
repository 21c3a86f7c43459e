import { spawnSync } from 'node:child_process';
import { chmodSync, copyFileSync, existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterEach, describe, expect, it } from 'vitest';
import { depsUpToDate, lockMatchesManifest } from '../../scripts/depsUpToDate.mjs';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const readJson = (path) => JSON.parse(readFileSync(join(repo, path), 'utf8'));

const manifest = { name: 'app', version: '1.0.0', devDependencies: { a: '^1.0.0', c: '^3.0.0' } };
/** A lockfile as npm writes it: a root entry, a dev tree with one nested copy, two optional binaries. */
const lock = {
  lockfileVersion: 3,
  packages: {
    '': { name: 'app', version: '1.0.0', devDependencies: { a: '^1.0.0', c: '^3.0.0' } },
    'node_modules/a': { version: '1.2.0', dev: true, dependencies: { b: '^2.0.0' } },
    'node_modules/b': { version: '2.1.0', dev: true },
    'node_modules/c': { version: '3.0.1', dev: true, dependencies: { b: '^1.0.0' }, peerDependencies: { p: '*' } },
    'node_modules/c/node_modules/b': { version: '1.9.0', dev: true },
    'node_modules/p': { version: '5.0.0', dev: true, peer: true },
    'node_modules/bin-linux-x64': { version: '1.0.0', dev: true, optional: true, os: ['linux'], cpu: ['x64'] },
    'node_modules/bin-darwin-arm64': { version: '1.0.0', dev: true, optional: true, os: ['darwin'], cpu: ['arm64'] },
  },
};
/** What npm ci writes for that lockfile on linux-x64: no root entry, no darwin binary. */
function hiddenFor(l, drop = ['', 'node_modules/bin-darwin-arm64']) {
  const packages = structuredClone(l.packages);
  for (const location of drop) delete packages[location];
  return { name: 'app', version: '1.0.0', lockfileVersion: 3, requires: true, packages };
}
/** @param {(packages: Record<string, any>) => void} edit */
function hiddenWith(edit) {
  const hidden = hiddenFor(lock);
  edit(hidden.packages);
  return hidden;
}

describe('depsUpToDate', () => {
  it('accepts what npm ci installs: no root entry, no optional package for another platform', () => {
    expect(depsUpToDate(lock, hiddenFor(lock))).toEqual({ ok: true, reason: '' });
    expect(depsUpToDate(lock, hiddenFor(lock, ['']))).toEqual({ ok: true, reason: '' });
  });

  it('accepts an absent optional or devOptional package, but not one at another version', () => {
    const devOptional = structuredClone(lock);
    devOptional.packages['node_modules/d'] = { version: '1.0.0', devOptional: true };
    expect(depsUpToDate(devOptional, hiddenFor(lock)).ok).toBe(true);
    const wrong = hiddenWith((p) => (p['node_modules/bin-darwin-arm64'] = { version: '0.9.0', optional: true }));
    expect(depsUpToDate(lock, wrong)).toEqual({ ok: false, reason: 'node_modules/bin-darwin-arm64 is 0.9.0, locked at 1.0.0' });
  });

  it.each([
    ['a dev package', 'node_modules/b'],
    ['a nested copy', 'node_modules/c/node_modules/b'],
    ['a peer package', 'node_modules/p'],
  ])('asks for an install when %s is missing', (_, location) => {
    expect(
      depsUpToDate(
        lock,
        hiddenWith((p) => delete p[location]),
      ),
    ).toEqual({ ok: false, reason: `${location} is not installed` });
  });

  it('asks for an install when a version differs, at the top or nested', () => {
    const top = hiddenWith((p) => (p['node_modules/a'].version = '1.1.0'));
    expect(depsUpToDate(lock, top)).toEqual({ ok: false, reason: 'node_modules/a is 1.1.0, locked at 1.2.0' });
    const nested = hiddenWith((p) => (p['node_modules/c/node_modules/b'].version = '2.1.0'));
    expect(depsUpToDate(lock, nested).reason).toBe('node_modules/c/node_modules/b is 2.1.0, locked at 1.9.0');
  });

  it('compares the package behind an alias and the target of a link', () => {
    const l = structuredClone(lock);
    l.packages['node_modules/alias'] = { name: 'real', version: '1.0.0', dev: true };
    l.packages['node_modules/ws'] = { resolved: 'packages/ws', link: true };
    const hidden = hiddenFor(l);
    expect(depsUpToDate(l, hidden).ok).toBe(true);
    hidden.packages['node_modules/alias'].name = 'other';
    expect(depsUpToDate(l, hidden).reason).toBe('node_modules/alias is other, locked as real');
    const moved = hiddenFor(l);
    moved.packages['node_modules/ws'].resolved = 'elsewhere/ws';
    expect(depsUpToDate(l, moved).reason).toBe('node_modules/ws should link to packages/ws');
  });

  it('ignores packages installed beyond the lockfile and extraneous lockfile entries', () => {
    const extra = hiddenWith((p) => (p['node_modules/left-over'] = { version: '1.0.0' }));
    expect(depsUpToDate(lock, extra).ok).toBe(true);
    const l = structuredClone(lock);
    l.packages['node_modules/gone'] = { version: '1.0.0', extraneous: true };
    expect(depsUpToDate(l, hiddenFor(lock)).ok).toBe(true);
  });

  it('asks for an install when either file has no packages map', () => {
    expect(depsUpToDate(lock, /** @type {any} */ ({ lockfileVersion: 3 })).ok).toBe(false);
    expect(depsUpToDate(/** @type {any} */ ({ lockfileVersion: 1, dependencies: {} }), hiddenFor(lock)).ok).toBe(false);
  });

  it("finds this repository's node_modules in step with its package-lock.json", () => {
    const result = depsUpToDate(readJson('package-lock.json'), readJson('node_modules/.package-lock.json'));
    expect(result).toEqual({ ok: true, reason: '' });
  });
});

describe('lockMatchesManifest', () => {
  it("accepts a lockfile written for the package.json, and this repository's own", () => {
    expect(lockMatchesManifest(manifest, lock)).toEqual({ ok: true, reason: '' });
    expect(lockMatchesManifest(readJson('package.json'), readJson('package-lock.json'))).toEqual({ ok: true, reason: '' });
  });

  it('finds the lockfile stale when package.json adds, bumps or removes a dependency', () => {
    const added = { ...manifest, dependencies: { e: '^1.0.0' } };
    expect(lockMatchesManifest(added, lock)).toEqual({
      ok: false,
      reason: "package.json's dependencies names e, which package-lock.json lacks",
    });
    const bumped = { ...manifest, devDependencies: { a: '^2.0.0', c: '^3.0.0' } };
    expect(lockMatchesManifest(bumped, lock).reason).toBe('package.json asks for a@^2.0.0, package-lock.json has ^1.0.0');
    const removed = { ...manifest, devDependencies: { a: '^1.0.0' } };
    expect(lockMatchesManifest(removed, lock).reason).toBe('package-lock.json still has c in devDependencies');
    expect(lockMatchesManifest(manifest, /** @type {any} */ ({ lockfileVersion: 1 })).ok).toBe(false);
  });
});

// The script itself, run in a copy of the project with a fake `npm` first on PATH that records
// its arguments and "installs" by writing the hidden lockfile for the current package-lock.json.
describe('ensure-deps.mjs', () => {
  /** @type {string[]} */
  const dirs = [];
  afterEach(() => {
    for (const dir of dirs.splice(0)) rmSync(dir, { recursive: true, force: true });
  });

  function project({ withLock = true, hidden = /** @type {object | null} */ (hiddenFor(lock)), pkg = manifest } = {}) {
    const dir = mkdtempSync(join(tmpdir(), 'ensure-deps-'));
    dirs.push(dir);
    mkdirSync(join(dir, 'scripts'));
    mkdirSync(join(dir, 'bin'));
    for (const file of ['ensure-deps.mjs', 'depsUpToDate.mjs'])
      copyFileSync(join(repo, 'scripts', file), join(dir, 'scripts', file));
    writeFileSync(join(dir, 'package.json'), JSON.stringify(pkg));
    if (withLock) writeFileSync(join(dir, 'package-lock.json'), JSON.stringify(lock));
    if (hidden) {
      mkdirSync(join(dir, 'node_modules'));
      writeFileSync(join(dir, 'node_modules', '.package-lock.json'), JSON.stringify(hidden));
    }
    const fakeNpm = [
      '#!/bin/sh',
      'echo "$@" >> npm-calls.txt',
      '[ -n "$FAKE_NPM_NOOP" ] && exit 0',
      'mkdir -p node_modules',
      '[ -f package-lock.json ] || exit 0',
      `node -e 'const l = require("./package-lock.json"); delete l.packages[""]; require("fs").writeFileSync("node_modules/.package-lock.json", JSON.stringify(l))'`,
    ].join('\n');
    writeFileSync(join(dir, 'bin', 'npm'), fakeNpm + '\n');
    chmodSync(join(dir, 'bin', 'npm'), 0o755);
    return dir;
  }

  function run(dir, extraEnv = {}) {
    const env = { ...process.env, ...extraEnv, PATH: `${join(dir, 'bin')}${delimiter}${process.env.PATH}` };
    const result = spawnSync(process.execPath, [join(dir, 'scripts', 'ensure-deps.mjs')], { cwd: dir, env, encoding: 'utf8' });
    expect(result.status).toBe(0);
    const callsFile = join(dir, 'npm-calls.txt');
    const calls = existsSync(callsFile) ? readFileSync(callsFile, 'utf8').trim().split('\n') : [];
    return { out: result.stdout, err: result.stderr, calls };
  }

  it('prints nothing and installs nothing when node_modules matches the lockfile', () => {
    expect(run(project())).toEqual({ out: '', err: '', calls: [] });
  });

  it('runs npm ci when nothing is installed or a package differs', () => {
    const fresh = run(project({ hidden: null }));
    expect(fresh.calls).toEqual(['ci --no-audit --no-fund']);
    expect(fresh.out).toContain('node_modules/.package-lock.json is missing');
    const changed = run(project({ hidden: hiddenWith((p) => (p['node_modules/a'].version = '1.0.0')) }));
    expect(changed.calls).toEqual(['ci --no-audit --no-fund']);
    expect(changed.out).toContain('node_modules/a is 1.0.0, locked at 1.2.0: running npm ci');
  });

  it('runs npm install when package.json names a package the lockfile lacks, or there is no lockfile', () => {
    const stale = run(project({ pkg: { ...manifest, dependencies: { e: '^1.0.0' } } }));
    expect(stale.calls).toEqual(['install --no-audit --no-fund']);
    expect(stale.out).toContain('names e, which package-lock.json lacks');
    expect(run(project({ withLock: false, hidden: null })).calls).toEqual(['install --no-audit --no-fund']);
  });

  it('says why when the install leaves node_modules still out of step', () => {
    const { calls, err } = run(project({ hidden: null }), { FAKE_NPM_NOOP: '1' });
    expect(calls).toEqual(['ci --no-audit --no-fund']);
    expect(err).toContain('after npm ci --no-audit --no-fund, node_modules still differs from package-lock.json');
  });
});
