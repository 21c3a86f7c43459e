import { deserialize, serialize } from './document.js';
import { safeStorage } from './safeStorage.js';
import { UserError } from './userError.js';

/** The localStorage key; the version inside the value is checked on load. */
export const STORAGE_KEY = 'cardinal-path-studio';

/**
 * Which tab saved the work, when, and as which revision: a small key of its own, so that a
 * tab can check before saving that nobody saved since it last looked, without reading the
 * whole work. Saves older than this key have no meta: revision 0.
 */
export const META_KEY = 'cardinal-path-studio:saved';

/**
 * @typedef {{ tab: string, revision: number, at: number, changedAt?: number }} SaveMeta
 *   at: when it was saved, changedAt: when its last edit was made (ms since 1970)
 */

/** Where saved data that could not be read is kept, before anything saves over it. */
export const UNREADABLE_KEY = 'cardinal-path-studio:unreadable';

/**
 * Autosave and restore through a Storage (localStorage). Every access is guarded: storage may
 * be disabled, full or shared with another tab, and none of that may break the editor.
 * @param {() => Storage | null} getStorage returns the storage; may throw (disabled storage)
 * @param {{ makeRoom?: () => boolean }} [options] `makeRoom` frees some space (drops the
 *   oldest Recent entry) when the storage is full; false when there is nothing left to drop
 */
export function createStorage(getStorage, { makeRoom = () => false } = {}) {
  const storage = safeStorage(getStorage);

  return {
    /**
     * @returns {{ status: 'empty' } | { status: 'ok', doc: import('./document.js').Doc, view: import('./document.js').View, extra: Record<string, unknown> }
     *   | { status: 'corrupt', reason: string, error?: unknown }} reason in English; error for the UI's words
     */
    load() {
      const s = storage();
      if (!s) return { status: 'empty' };
      let text;
      try {
        text = s.getItem(STORAGE_KEY);
      } catch {
        return { status: 'empty' };
      }
      if (text === null) return { status: 'empty' };
      try {
        const value = JSON.parse(text);
        const { doc, view } = deserialize(value);
        const extra = value && typeof value.extra === 'object' && value.extra !== null ? value.extra : {};
        return { status: 'ok', doc, view, extra };
      } catch (e) {
        // Kept aside: the next save overwrites the slot, and the data may be from a newer version.
        try {
          if (s.getItem(UNREADABLE_KEY) === null) s.setItem(UNREADABLE_KEY, text);
        } catch {
          // no room for the copy: the message still says the saved work was not read
        }
        const error = e instanceof SyntaxError ? new UserError('file.notJson', {}, 'not valid JSON') : e;
        return { status: 'corrupt', reason: /** @type {Error} */ (error).message, error };
      }
    },

    /** @returns {SaveMeta} the last save's tab, revision and time; revision 0 when unknown */
    meta() {
      try {
        const value = JSON.parse(storage()?.getItem(META_KEY) ?? 'null');
        if (value && typeof value.tab === 'string' && Number.isInteger(value.revision) && Number.isFinite(value.at)) {
          const changedAt = Number.isFinite(value.changedAt) ? value.changedAt : value.at;
          return { tab: value.tab, revision: value.revision, at: value.at, changedAt };
        }
      } catch {
        // unreadable meta reads as "unknown", like a save from before it existed
      }
      return { tab: '', revision: 0, at: 0 };
    },

    /**
     * @param {import('./document.js').Doc} doc @param {import('./document.js').View} view
     * @param {Record<string, unknown>} [extra] other saved settings (language, car)
     * @param {SaveMeta} [meta] who saves, written after the work
     * @returns {{ ok: true } | { ok: false, reason: string, code: string }} reason in English; code
     *   for the UI's words ('storage.full', 'storage.unavailable', 'storage.refused')
     */
    save(doc, view, extra = {}, meta) {
      const s = storage();
      if (!s) return { ok: false, reason: 'storage is not available', code: 'storage.unavailable' };
      const text = JSON.stringify({ ...serialize(doc, view), extra });
      for (;;) {
        try {
          s.setItem(STORAGE_KEY, text);
          if (meta) s.setItem(META_KEY, JSON.stringify(meta));
          return { ok: true };
        } catch (e) {
          const full = /** @type {Error} */ (e)?.name === 'QuotaExceededError';
          // The current work comes first: Recent gives way to it, oldest entry first.
          if (full && makeRoom()) continue;
          return full
            ? { ok: false, reason: 'storage is full', code: 'storage.full' }
            : { ok: false, reason: 'storage refused the data', code: 'storage.refused' };
        }
      }
    },
  };
}
