import { deserialize, serialize } from './document.js';

/** The localStorage key; the version inside the value is checked on load. */
export const STORAGE_KEY = 'cardinal-path-studio';

/**
 * Autosave and restore through a Storage (localStorage). Every access is guarded: storage may
 * be disabled, full or shared with another tab, and none of that may break the editor.
 * @param {() => Storage | null} getStorage returns the storage; may throw (disabled storage)
 */
export function createStorage(getStorage) {
  /** @returns {Storage | null} */
  function storage() {
    try {
      return getStorage();
    } catch {
      return null;
    }
  }

  return {
    /**
     * @returns {{ status: 'empty' } | { status: 'ok', doc: import('./document.js').Doc, view: import('./document.js').View, extra: Record<string, unknown> }
     *   | { status: 'corrupt', reason: string }}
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
        return { status: 'corrupt', reason: e instanceof SyntaxError ? 'not valid JSON' : /** @type {Error} */ (e).message };
      }
    },

    /**
     * @param {import('./document.js').Doc} doc @param {import('./document.js').View} view
     * @param {Record<string, unknown>} [extra] other saved settings (language, car)
     * @returns {{ ok: true } | { ok: false, reason: string }}
     */
    save(doc, view, extra = {}) {
      const s = storage();
      if (!s) return { ok: false, reason: 'storage is not available' };
      try {
        s.setItem(STORAGE_KEY, JSON.stringify({ ...serialize(doc, view), extra }));
        return { ok: true };
      } catch (e) {
        const name = /** @type {Error} */ (e)?.name;
        return { ok: false, reason: name === 'QuotaExceededError' ? 'storage is full' : 'storage refused the data' };
      }
    },
  };
}
