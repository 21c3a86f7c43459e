import { META_KEY } from '../state/storage.js';

/** Autosave at most this often while editing (ms); leaving the page saves at once. */
export const SAVE_INTERVAL = 300;

/**
 * @typedef {'theirsKept' | 'mineKept'} Conflict what a save found when another tab had saved
 *   since this one last looked: their work went to Recent and this tab's is current
 *   ('theirsKept'), or theirs was newer and this tab's work went to Recent ('mineKept')
 */

/**
 * Saves the work on every change: throttled to one write per SAVE_INTERVAL while editing, and
 * at once when the page is hidden or left, but only if this tab changed something since its
 * last save, so a stale tab never writes. Every save carries the tab and a revision. A tab
 * that has nothing unsaved follows another tab's save (it adopts the newer work, so it is not
 * stale any more); a tab that has unsaved changes when it finds a revision it has not seen
 * keeps the newer of the two as the current work and puts the other into Recent, so no tab
 * silently overwrites another.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {ReturnType<typeof import('../state/storage.js').createStorage>} deps.storage
 * @param {{ push: (doc: import('../state/document.js').Doc, view: import('../state/document.js').View, reason: string) => boolean }} deps.recent
 * @param {Window} deps.win
 * @param {Document} deps.page the DOM document (its visibility)
 * @param {() => Record<string, unknown>} deps.extra other settings to save (language, car)
 * @param {(code: string) => void} deps.onFailure called once when saving starts failing, with the
 *   storage's code ('storage.full', 'storage.unavailable', 'storage.refused')
 * @param {(doc: import('../state/document.js').Doc, view: import('../state/document.js').View) => void} deps.adopt
 *   shows another tab's newer work here (this tab had nothing unsaved)
 * @param {(conflict: Conflict) => void} deps.onConflict a save met another tab's newer save
 * @param {() => number} [deps.now] the clock, ms since 1970
 * @returns {{ saveNow: () => boolean, markChanged: (viewOnly?: boolean) => void, tab: string }} saveNow: whether
 *   the work in this tab is now the saved work (false: storage failed)
 */
export function startAutosave({ store, storage, recent, win, page, extra, onFailure, adopt, onConflict, now = Date.now }) {
  const tab = Math.random().toString(36).slice(2, 10) + now().toString(36);
  let seen = storage.meta().revision;
  let timer = 0;
  let failing = false;
  let dirty = false;
  /** Something other than the view moved since the last save: the work itself changed. */
  let workDirty = false;
  let adopting = false;
  let changedAt = 0;

  /** @param {number} stored the revision in storage now */
  function write(stored) {
    const { doc, view } = store.getState();
    const meta = { tab, revision: Math.max(seen, stored) + 1, at: now(), changedAt };
    const result = storage.save(doc, view, extra(), meta);
    if (!result.ok && !failing) onFailure(result.code);
    failing = !result.ok;
    if (result.ok) {
      seen = meta.revision;
      workDirty = false;
    } else dirty = true;
    return result.ok;
  }

  function saveNow() {
    win.clearTimeout(timer);
    timer = 0;
    if (!dirty) return !failing;
    dirty = false;
    const stored = storage.meta();
    if (stored.revision === seen || stored.tab === tab) return write(stored.revision);
    // Only this tab's view moved (a pan, a zoom): another tab's save is newer work, and a view is
    // no reason to overwrite it or to count a conflict. This tab shows theirs at its own view.
    if (!workDirty) {
      follow(stored.revision);
      return true;
    }
    // Another tab saved since this one last did, and both changed: nobody's work is dropped.
    const theirs = storage.load();
    const { doc, view } = store.getState();
    // Newer means edited later (a save comes up to SAVE_INTERVAL after its edit).
    if ((stored.changedAt ?? stored.at) > changedAt && theirs.status === 'ok') {
      // Theirs stays the current work, and this tab shows it (Undo goes back to this tab's,
      // which is also in Recent): what a tab shows is what a reload restores.
      recent.push(doc, view, 'otherTab');
      seen = stored.revision;
      show(theirs.doc, theirs.view);
      onConflict('mineKept');
      return true;
    }
    if (theirs.status === 'ok') recent.push(theirs.doc, theirs.view, 'otherTab');
    const ok = write(stored.revision);
    if (ok) onConflict('theirsKept');
    return ok;
  }

  /** Shows the saved work of revision `revision` (another tab's) here, when it reads. @param {number} revision */
  function follow(revision) {
    const theirs = storage.load();
    if (theirs.status !== 'ok') return;
    seen = revision;
    show(theirs.doc, theirs.view);
  }

  /** Shows another tab's work here without counting it as this tab's change. @param {import('../state/document.js').Doc} doc @param {import('../state/document.js').View} view */
  function show(doc, view) {
    adopting = true;
    try {
      adopt(doc, view);
    } finally {
      adopting = false;
    }
  }

  /** @param {boolean} [viewOnly] only the camera moved: saved, but not an edit to weigh against another tab's */
  const markChanged = (viewOnly = false) => {
    dirty = true;
    if (!viewOnly) {
      workDirty = true;
      changedAt = now();
    }
    if (!timer) timer = win.setTimeout(saveNow, SAVE_INTERVAL);
  };
  store.subscribe((_, change) => {
    // The car's motion and the selection are not work to keep; its settings are, and the view.
    if (!adopting && change.kind !== 'ui' && change.kind !== 'car') markChanged(change.kind === 'camera');
  });
  saveOnLeaving(win, page, saveNow);
  win.addEventListener('storage', (e) => {
    if (e.key !== META_KEY || e.newValue === null || workDirty) return;
    const stored = storage.meta();
    if (stored.revision !== seen) follow(stored.revision);
  });
  return { saveNow, markChanged, tab };
}

/**
 * Leaving the page or hiding it (a tab switch, a phone's home button) saves at once.
 * @param {Window} win @param {Document} page @param {() => void} saveNow
 */
function saveOnLeaving(win, page, saveNow) {
  win.addEventListener('pagehide', saveNow);
  page.addEventListener('visibilitychange', () => {
    if (page.visibilityState === 'hidden') saveNow();
  });
}
