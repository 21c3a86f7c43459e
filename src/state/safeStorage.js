/**
 * A getter for a Storage that never throws: storage may be disabled (a SecurityError on
 * access, as in some private modes), and that must read as "no storage", not break the editor.
 * @param {() => Storage | null} getStorage may throw
 * @returns {() => Storage | null}
 */
export function safeStorage(getStorage) {
  return () => {
    try {
      return getStorage();
    } catch {
      return null;
    }
  };
}
