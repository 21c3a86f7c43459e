import { exportShareLink } from '../export/exportShareLink.js';
import { decodeShare, SHARE_PREFIX } from '../state/share.js';

/** This page's address without its hash: what a share link is made from. @param {Window} win */
export const pageAddress = (win) => win.location.href.replace(/#.*$/, '');

/**
 * Share links, both ways. Making one (the File section's share row copies it) leaves this tab's
 * address alone (a link is for others, and a reload here must restore the autosave, not the
 * link). Opening one — at load, or when only the hash changes — takes the path in as an
 * undoable replacement (the previous work goes to Recent), saves it as the current work, and
 * only then removes the hash: if the save fails, the address bar keeps the only copy.
 * @param {object} deps
 * @param {Window} deps.win
 * @param {import('../state/store.js').Store} deps.store
 * @param {ReturnType<typeof import('./work.js').createWork>} deps.work
 * @param {{ saveNow: () => boolean, markChanged: () => void }} deps.autosave
 * @param {(text: string) => void} deps.notify
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {(error: unknown) => string} deps.explain an error in the page's language
 */
export function createLinks({ win, store, work, autosave, notify, t, explain }) {
  const here = () => pageAddress(win);

  /** Saves what the link brought, then drops the hash from the address bar. */
  function settle() {
    autosave.markChanged();
    if (autosave.saveNow()) win.history.replaceState(win.history.state, '', here());
  }

  function takeLink() {
    if (!win.location.hash.startsWith(SHARE_PREFIX)) return;
    try {
      const incoming = decodeShare(win.location.hash);
      if (incoming) work.replace(incoming, 'link');
      settle();
    } catch (e) {
      notify(t('status.badLink', { reason: explain(e) }));
      win.history.replaceState(win.history.state, '', here());
    }
  }

  return {
    /** @returns {string} the share link of the current work: this page's address with the path in its hash */
    shareLink: () => exportShareLink({ doc: store.getState().doc, address: here() }).text,
    /**
     * What the page opened with (see startState), then every later hash change.
     * @param {{ incoming: import('../state/document.js').Doc | null, fromLink: boolean }} start
     */
    start({ incoming, fromLink }) {
      if (incoming) work.replace(incoming, 'link');
      if (fromLink) settle();
      win.addEventListener('hashchange', takeLink);
    },
  };
}
