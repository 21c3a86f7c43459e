import { safeStorage } from '../state/safeStorage.js';

/** The localStorage key of the interface's own preferences (open sections, the first-time hint). */
export const PREFS_KEY = 'cardinal-path-studio:ui';

/**
 * Small preferences of the interface, not of the work: remembered across reloads, never
 * undoable, and harmless to lose (storage disabled or full: they simply are not kept).
 * @param {() => Storage | null} getStorage may throw
 */
export function createPrefs(getStorage) {
  const storage = safeStorage(getStorage);
  /** @returns {Record<string, unknown>} */
  function read() {
    try {
      const value = JSON.parse(storage()?.getItem(PREFS_KEY) ?? '{}');
      return value && typeof value === 'object' && !Array.isArray(value) ? value : {};
    } catch {
      return {};
    }
  }
  return {
    /** @param {string} key @returns {unknown} */
    get: (key) => read()[key],
    /** @param {string} key @param {unknown} value */
    set(key, value) {
      try {
        storage()?.setItem(PREFS_KEY, JSON.stringify({ ...read(), [key]: value }));
      } catch {
        // a preference that cannot be kept is only a preference
      }
    },
  };
}
