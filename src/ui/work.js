import { sameDoc } from '../state/document.js';

/**
 * Replacing the current work — a share link, an example, an import, Clear, a Recent entry — is
 * one undoable edit, and the work it replaced goes into Recent first, so that nothing a user
 * made is ever one click from gone. The page says what happened.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {ReturnType<typeof import('../state/recent.js').createRecent>} deps.recent
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {(text: string) => void} deps.notify
 * @param {() => void} deps.onRecentChange the Recent list changed (redraw its panel)
 */
export function createWork({ store, recent, t, notify, onRecentChange }) {
  const { actions } = store;
  /** The documents that a replacement brought in: undoing one keeps it in Recent, not only on the redo stack. */
  const brought = new WeakSet();
  let previous = store.getState().doc;
  store.subscribe((state, change) => {
    if (change.kind === 'doc' && change.via === 'undo' && brought.has(previous) && recent.push(previous, state.view, 'undone')) {
      onRecentChange();
    }
    previous = state.doc;
  });

  /**
   * @param {import('../state/document.js').Doc} next validated
   * @param {string} reason 'link' | 'example' | 'import' | 'clear' | 'recent'
   * @param {Record<string, string | number>} [vars] for the message (the file's name)
   * @param {Partial<import('../state/document.js').View>} [view] display settings that come with it
   * @returns {boolean} whether the replaced work was kept in Recent
   */
  function replace(next, reason, vars = {}, view) {
    const { doc, view: current } = store.getState();
    const changes = !sameDoc(doc, next);
    const kept = changes && recent.push(doc, current, reason);
    if (changes) {
      actions.loadDoc(next);
      brought.add(store.getState().doc);
    }
    if (view) actions.setView(view);
    if (kept) onRecentChange();
    const lost = changes && !kept && doc.points.length > 0;
    notify(lost ? t('work.notKept', { what: t(`work.${reason}`, vars) }) : t(`work.${reason}${kept ? '.kept' : ''}`, vars));
    return kept;
  }

  return {
    replace,
    /** @returns {{ savedAt: number, points: number, reason: string, tension: number, closed: boolean }[]} newest first */
    list: () =>
      recent.list().map((e) => ({
        savedAt: e.savedAt,
        points: e.doc.points.length,
        reason: e.reason,
        tension: e.doc.tension,
        closed: e.doc.closed,
      })),
    /**
     * Reopens Recent entry `index` as one undoable edit; the work it replaces goes into Recent too.
     * @param {number} index 0 = newest
     * @param {(ms: number) => string} [date] formats the entry's date for the message
     */
    openRecent(index, date = (ms) => new Date(ms).toLocaleString()) {
      const entry = recent.get(index);
      replace(entry.doc, 'recent', { date: date(entry.savedAt) }, entry.view);
    },
  };
}
