/** The preference that remembers the hint was dismissed. */
const DISMISSED = 'firstHintDismissed';

/**
 * The first-time hint over the canvas ("Click to add points · drag to move · Space to play"):
 * shown until the first edit, and never again after that.
 * @param {HTMLElement} element
 * @param {import('../state/store.js').Store} store
 * @param {{ get: (key: string) => unknown, set: (key: string, value: unknown) => void }} prefs
 */
export function createFirstHint(element, store, prefs) {
  element.hidden = prefs.get(DISMISSED) === true;
  return {
    /** Starts watching for the first edit: called once the page has opened (a link it opened is no edit of the user's). */
    watch() {
      if (element.hidden) return;
      const stop = store.subscribe((_, change) => {
        if (change.kind !== 'doc' && change.kind !== 'move') return;
        element.hidden = true;
        prefs.set(DISMISSED, true);
        stop();
      });
    },
    /** @param {string} text */
    setText(text) {
      element.textContent = text;
    },
  };
}
