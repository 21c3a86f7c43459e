// Whether node_modules still matches package-lock.json, decided from npm's own record of what it
// installed: node_modules/.package-lock.json, the "hidden lockfile" that npm ci and npm install
// write after every install. Pure functions of parsed JSON (no file system), so tests can feed
// fixtures; ensure-deps.mjs reads the files. Node built-ins only: it runs before any install.

/**
 * @typedef {object} LockEntry one value of a lockfile's `packages` map
 * @property {string} [version]
 * @property {string} [name] set when the folder name is an alias (`"b": "npm:a@1"`)
 * @property {string} [resolved] for links, the folder linked to
 * @property {boolean} [link]
 * @property {boolean} [optional] only reachable through optionalDependencies
 * @property {boolean} [devOptional] optional in production, required in dev
 * @property {boolean} [extraneous]
 * @property {Record<string, string>} [dependencies]
 * @property {Record<string, string>} [devDependencies]
 * @property {Record<string, string>} [optionalDependencies]
 * @typedef {{ packages?: Record<string, LockEntry> }} Lockfile
 * @typedef {{ ok: boolean, reason: string }} Verdict reason is '' when ok
 */

/**
 * Compares package-lock.json with the hidden lockfile, location by location
 * ("node_modules/a/node_modules/b"), so a package hoisted differently counts as a difference.
 * Not compared, because npm itself leaves them out of the hidden lockfile of a complete install:
 * - the root entry "": the hidden lockfile never has one;
 * - optional entries (`optional`, `devOptional`) that are absent: npm skips optional packages for
 *   another os/cpu/libc, and tolerates optional ones that fail to build. `npm ci` would leave them
 *   out again, so installing for them would repeat on every start; a present one must match;
 * - `extraneous` entries, which npm ci removes.
 * `dev` and `peer` entries are required: every tool of this project is a devDependency, and npm
 * installs peers by default. Packages installed but not in the lockfile are no reason to install.
 * @param {Lockfile} lockJson parsed package-lock.json (lockfileVersion 2 or 3)
 * @param {Lockfile} hiddenLockJson parsed node_modules/.package-lock.json
 * @returns {Verdict}
 */
export function depsUpToDate(lockJson, hiddenLockJson) {
  const wanted = lockJson?.packages;
  const installed = hiddenLockJson?.packages;
  if (!wanted) return { ok: false, reason: 'package-lock.json has no "packages" map' };
  if (!installed) return { ok: false, reason: 'node_modules/.package-lock.json has no "packages" map' };
  for (const [location, entry] of Object.entries(wanted)) {
    if (location === '' || entry.extraneous) continue;
    const got = installed[location];
    if (!got) {
      if (entry.optional || entry.devOptional) continue;
      return { ok: false, reason: `${location} is not installed` };
    }
    const difference = entry.link ? linkDifference(entry, got) : versionDifference(entry, got);
    if (difference) return { ok: false, reason: `${location} ${difference}` };
  }
  return { ok: true, reason: '' };
}

/** @param {LockEntry} entry @param {LockEntry} got @returns {string} '' when they agree */
function linkDifference(entry, got) {
  return got.link && got.resolved === entry.resolved ? '' : `should link to ${entry.resolved}`;
}

/** @param {LockEntry} entry @param {LockEntry} got @returns {string} '' when they agree */
function versionDifference(entry, got) {
  const [name, lockedName] = [got.name ?? 'not an alias', entry.name ?? 'not an alias'];
  if (name !== lockedName) return `is ${name}, locked as ${lockedName}`;
  if (entry.version !== got.version) return `is ${got.version ?? 'of no version'}, locked at ${entry.version}`;
  return '';
}

/** The package.json fields that npm records, name and range, in the lockfile's root entry. */
const DEPENDENCY_FIELDS = /** @type {const} */ (['dependencies', 'devDependencies', 'optionalDependencies']);

/**
 * Whether package-lock.json was written for this package.json: every dependency it names is in
 * the lockfile with the same range, and nothing else. When not, the lockfile is stale (a
 * dependency was added, removed or bumped by hand), `npm ci` would refuse it, and `npm install`
 * must resolve and rewrite it.
 * @param {{ [field: string]: unknown }} packageJson parsed package.json
 * @param {Lockfile} lockJson parsed package-lock.json
 * @returns {Verdict}
 */
export function lockMatchesManifest(packageJson, lockJson) {
  const packages = lockJson?.packages;
  if (!packages) return { ok: false, reason: 'package-lock.json has no "packages" map (lockfileVersion 1?)' };
  const root = packages[''] ?? {};
  for (const field of DEPENDENCY_FIELDS) {
    const asked = /** @type {Record<string, string>} */ (packageJson[field] ?? {});
    const locked = root[field] ?? {};
    for (const [name, range] of Object.entries(asked)) {
      if (!packages[`node_modules/${name}`] || locked[name] === undefined) {
        return { ok: false, reason: `package.json's ${field} names ${name}, which package-lock.json lacks` };
      }
      if (locked[name] !== range) {
        return { ok: false, reason: `package.json asks for ${name}@${range}, package-lock.json has ${locked[name]}` };
      }
    }
    for (const name of Object.keys(locked)) {
      if (!(name in asked)) return { ok: false, reason: `package-lock.json still has ${name} in ${field}` };
    }
  }
  return { ok: true, reason: '' };
}
