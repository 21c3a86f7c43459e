import { makeDoc, sameDoc, validateDoc } from '../state/document.js';
import { examplePoints } from '../state/examples.js';

/**
 * An example's points, laid out to fill a box (the part of the world on screen), with the
 * default settings.
 * @param {string} name road | loop | racetrack | zigzag
 * @param {{ x?: number, y?: number, width: number, height: number }} box world units; x, y its
 *   top-left (0, 0 when not given)
 */
export function exampleDoc(name, { x = 0, y = 0, width, height }) {
  const { points, closed } = examplePoints(name, width, height);
  return makeDoc(
    points.map((p) => ({ x: p.x + x, y: p.y + y })),
    { closed },
  );
}

/**
 * Replacing the current work — a share link, an example, an import, Clear, a Recent entry — is
 * one undoable edit, and the work it replaced goes into Recent first, so that nothing a user
 * made is ever one click from gone. Another tab's newer work is shown here the same way
 * (adopt, afterConflict: autosave.js decides when). The page says what happened.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {ReturnType<typeof import('../state/recent.js').createRecent>} deps.recent
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {(text: string) => void} deps.notify
 * @param {() => void} deps.onRecentChange the Recent list changed (redraw its panel)
 * @param {() => { x: number, y: number, width: number, height: number }} deps.unzoomed where an
 *   example is laid out: the canvas's size at 1×, centred on the view (world units)
 * @param {() => void} deps.fitIfHidden fits the view to the path when it is not whole on screen
 *   (after a link, an example, an import or a Recent entry replaced the work)
 * @param {(ms: number) => string} [deps.recentDate] a Recent entry's date, for the message that reopening it shows
 */
export function createWork({
  store,
  recent,
  t,
  notify,
  onRecentChange,
  unzoomed,
  fitIfHidden,
  recentDate = (ms) => new Date(ms).toLocaleString(),
}) {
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
    // Work saved before cameras existed has none: the view stays where it is, then fits if need be.
    if (view) actions.setView({ ...view, camera: view.camera ?? store.getState().view.camera });
    if (reason !== 'clear') fitIfHidden();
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
     */
    openRecent(index) {
      const entry = recent.get(index);
      replace(entry.doc, 'recent', { date: recentDate(entry.savedAt) }, entry.view);
    },
    /** Replaces the points with an example's, keeping the other settings. @param {string} name */
    loadExample(name) {
      const next = exampleDoc(name, unzoomed());
      replace(validateDoc({ ...store.getState().doc, points: next.points, closed: next.closed }), 'example');
    },
    /**
     * Shows another tab's newer work here (this tab had nothing unsaved): nothing goes to Recent,
     * and Undo goes back. @param {import('../state/document.js').Doc} doc
     * @param {import('../state/document.js').View} view
     */
    adopt(doc, view) {
      // The same work (the other tab only moved its view, or saved what this one shows) is no
      // replacement: no undo step, the redo steps and the selection stay.
      const same = sameDoc(doc, store.getState().doc);
      if (!same) actions.loadDoc(doc);
      // This window's view stays its own: the other tab's camera was for its window.
      actions.setView({ ...view, camera: store.getState().view.camera });
      if (!same) notify(t('status.adopted'));
    },
    /**
     * A save met another tab's newer save: the page says which work is current; the other one
     * is in Recent now. @param {import('./autosave.js').Conflict} kind
     */
    afterConflict(kind) {
      notify(t(`status.conflict.${kind}`));
      onRecentChange();
    },
    /** Removes every point (nothing happens when there is none). */
    clear() {
      const { doc } = store.getState();
      if (doc.points.length > 0) replace(validateDoc({ ...doc, points: [] }), 'clear');
    },
  };
}
