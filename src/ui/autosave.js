import { STORAGE_KEY } from '../state/storage.js';

/** Autosave at most this often while editing (ms); leaving the page saves at once. */
export const SAVE_INTERVAL = 300;

/**
 * Saves the work on every change: throttled to one write per SAVE_INTERVAL while editing, and
 * immediately when the page is hidden or left. Two tabs share one saved slot: each writes its
 * whole state, so the last writer wins and nothing is ever half one tab's and half the
 * other's; the tab that was overwritten is told.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {ReturnType<typeof import('../state/storage.js').createStorage>} deps.storage
 * @param {Window} deps.win
 * @param {Document} deps.doc
 * @param {() => Record<string, unknown>} deps.extra other settings to save (language, car)
 * @param {(reason: string) => void} deps.onFailure called once when saving starts failing
 * @param {() => void} deps.onOtherTab called when another tab saved over this one
 * @returns {{ saveNow: () => void }}
 */
export function startAutosave({ store, storage, win, doc, extra, onFailure, onOtherTab }) {
  let timer = 0;
  let failing = false;
  const saveNow = () => {
    win.clearTimeout(timer);
    timer = 0;
    const { doc: d, view } = store.getState();
    const result = storage.save(d, view, extra());
    if (!result.ok && !failing) onFailure(result.reason);
    failing = !result.ok;
  };
  store.subscribe((_, change) => {
    // The car's motion and the selection are not work to keep; its settings are.
    if (change.kind === 'ui' || change.kind === 'car') return;
    if (!timer) timer = win.setTimeout(saveNow, SAVE_INTERVAL);
  });
  win.addEventListener('pagehide', saveNow);
  doc.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') saveNow();
  });
  win.addEventListener('storage', (e) => {
    if (e.key === STORAGE_KEY && e.newValue !== null) onOtherTab();
  });
  return { saveNow };
}
