import { deserialize, serialize } from './document.js';
import { safeStorage } from './safeStorage.js';
import { UserError, valueOf } from './userError.js';

/** The localStorage key of the Recent list, beside the autosave's. */
export const RECENT_KEY = 'cardinal-path-studio:recent';

/** How many replaced works Recent keeps; the oldest is dropped first. */
export const RECENT_MAX = 10;

/**
 * @typedef {object} RecentEntry
 * @property {number} savedAt when it was replaced, ms since 1970 (Date.now())
 * @property {string} reason what replaced it: 'link' | 'example' | 'import' | 'clear' | 'recent' | 'otherTab'
 * @property {import('./document.js').Doc} doc
 * @property {import('./document.js').View} view
 */

/**
 * The "Recent work" list: every work that something replaced (a share link, an example, an
 * import, Clear, another tab), newest first, kept in storage so it survives a reload. Saving
 * drops the oldest entries until the list fits the storage; entries that no longer read (a
 * damaged or foreign value) are passed over, never thrown.
 * @param {() => Storage | null} getStorage may throw (disabled storage)
 * @param {() => number} [now] the clock, ms
 */
export function createRecent(getStorage, now = () => Date.now()) {
  const storage = safeStorage(getStorage);

  /** @returns {{ savedAt: number, reason: string, doc: unknown }[]} the stored entries, unchecked */
  function readRaw() {
    try {
      const value = JSON.parse(storage()?.getItem(RECENT_KEY) ?? '[]');
      return Array.isArray(value) ? value.filter((e) => e && typeof e === 'object') : [];
    } catch {
      return [];
    }
  }

  /**
   * Writes the list, dropping its oldest entries until it fits the storage; never fewer than
   * `least` entries (a new entry that does not fit with those leaves the stored list as it was).
   * @param {unknown[]} raw newest first @param {number} least
   * @returns {boolean} whether it was written
   */
  function writeRaw(raw, least) {
    const s = storage();
    if (!s) return false;
    if (raw.length === 0) {
      try {
        s.removeItem(RECENT_KEY);
        return true;
      } catch {
        return false;
      }
    }
    for (let keep = raw.length; keep >= Math.max(1, least); keep--) {
      try {
        s.setItem(RECENT_KEY, JSON.stringify(raw.slice(0, keep)));
        return true;
      } catch {
        // too large for what is left of the storage: drop the oldest and try again
      }
    }
    return false;
  }

  /** @returns {RecentEntry[]} */
  function list() {
    /** @type {RecentEntry[]} */
    const out = [];
    for (const e of readRaw()) {
      try {
        const { doc, view } = deserialize(e.doc);
        out.push({ savedAt: Number(e.savedAt) || 0, reason: String(e.reason ?? ''), doc, view });
      } catch {
        // an entry from another version or damaged by hand: not shown, not thrown
      }
    }
    return out;
  }

  return {
    list,
    /**
     * Keeps a work that is about to be replaced, as the newest entry (an equal older entry
     * moves up rather than being kept twice). Empty work is not kept: there is nothing to lose.
     * @param {import('./document.js').Doc} doc @param {import('./document.js').View} view
     * @param {string} reason
     * @returns {boolean} whether it is now in the list (false: empty, or the storage is full)
     */
    push(doc, view, reason) {
      if (doc.points.length === 0) return false;
      const value = serialize(doc, view);
      const raw = readRaw().filter((e) => !sameWork(e.doc, value));
      return writeRaw([{ savedAt: now(), reason, doc: value }, ...raw].slice(0, RECENT_MAX), 1);
    },
    /**
     * Entry `index`, to reopen. It stays in the list: if the reopening is undone, the work is
     * still here.
     * @param {number} index 0 = newest
     * @returns {RecentEntry}
     * @throws {RangeError} when there is no such entry
     */
    get(index) {
      const entries = list();
      if (entries.length === 0) throw new UserError('recent.empty', {}, 'there is no recent work to open');
      if (!Number.isInteger(index) || index < 0 || index >= entries.length) {
        throw new UserError(
          'recent.badIndex',
          { max: entries.length - 1, index: valueOf(index) },
          `recent index must be an integer in [0, ${entries.length - 1}], got ${index}`,
        );
      }
      return entries[index];
    },
    /**
     * Drops the oldest entry, to make room for the current work's autosave, which matters more.
     * @returns {boolean} whether there was one to drop
     */
    dropOldest() {
      const raw = readRaw();
      if (raw.length === 0) return false;
      return writeRaw(raw.slice(0, -1), 0);
    },
  };
}

/** @param {unknown} a a stored serialized work @param {ReturnType<typeof serialize>} b */
function sameWork(a, b) {
  if (!a || typeof a !== 'object') return false;
  const { view: _va, ...docA } = /** @type {Record<string, unknown>} */ (a);
  const { view: _vb, ...docB } = b;
  return JSON.stringify(docA) === JSON.stringify(docB);
}
