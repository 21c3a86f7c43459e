import { errorText } from './errorText.js';

/**
 * Edits from the controls that the state may refuse (a limit, a bad value): the refusal is said
 * in the page's language, and a frame is asked for, which writes the state back into every
 * control, so a slider never stays where the state is not. An edit that then goes through takes
 * the last refusal down, if it is still shown: it no longer describes the work.
 * @param {((text: string) => void) & { withdraw?: (text: string) => void }} notify
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {() => void} requestFrame
 */
export function createGuard(notify, t, requestFrame) {
  let shown = '';
  /** Says why an edit was refused. @param {unknown} err */
  const refused = (err) => {
    shown = t('status.refused', { reason: errorText(t, err) });
    notify(shown);
  };
  return {
    refused,
    /** Runs an edit, saying so when it is refused. @param {() => void} fn */
    guarded(fn) {
      try {
        fn();
      } catch (e) {
        refused(e);
        requestFrame();
        return;
      }
      if (shown) notify.withdraw?.(shown);
      shown = '';
    },
  };
}
