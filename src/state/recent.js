import { deserialize, serialize } from './document.js';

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
  /** @returns {Storage | null} */
  function storage() {
    try {
      return getStorage();
    } catch {
      return null;
    }
  }

  /** @returns {{ savedAt: number, reason: string, doc: unknown }[]} the stored entries, unchecked */
  function readRaw() {
    try {
      const value = JSON.parse(storage()?.getItem(RECENT_KEY) ?? '[]');
      return Array.isArray(value) ? value.filter((e) => e && typeof e === 'object') : [];
    } catch {
      return [];
    }
  }

  /** @param {unknown[]} raw @returns {boolean} whether some prefix of it was written */
  function writeRaw(raw) {
    const s = storage();
    if (!s) return false;
    for (let keep = raw.length; keep >= 0; keep--) {
      try {
        if (keep === 0) s.removeItem(RECENT_KEY);
        else s.setItem(RECENT_KEY, JSON.stringify(raw.slice(0, keep)));
        return keep > 0;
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
     * Keeps a work that is about to be replaced. Empty work, and work equal to the newest
     * entry, are not kept: there is nothing to lose, or it is already there.
     * @param {import('./document.js').Doc} doc @param {import('./document.js').View} view
     * @param {string} reason
     * @returns {boolean} whether it is now in the list
     */
    push(doc, view, reason) {
      if (doc.points.length === 0) return false;
      const raw = readRaw();
      const value = serialize(doc, view);
      if (raw.length > 0 && sameWork(raw[0].doc, value)) return true;
      return writeRaw([{ savedAt: now(), reason, doc: value }, ...raw].slice(0, RECENT_MAX));
    },
    /**
     * Takes entry `index` out of the list (it becomes the current work).
     * @param {number} index 0 = newest
     * @returns {RecentEntry}
     * @throws {RangeError} when there is no such entry
     */
    take(index) {
      const entries = list();
      if (!Number.isInteger(index) || index < 0 || index >= entries.length) {
        throw new RangeError(`recent index must be an integer in [0, ${entries.length - 1}], got ${index}`);
      }
      const entry = entries[index];
      const raw = readRaw().filter((e) => !sameWork(e.doc, serialize(entry.doc, entry.view)));
      writeRaw(raw);
      return entry;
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
