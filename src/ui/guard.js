import { errorText } from './errorText.js';

/**
 * Edits from the controls that the state may refuse (a limit, a bad value): the refusal is said
 * in the page's language, and a frame is asked for, which writes the state back into every
 * control, so a slider never stays where the state is not.
 * @param {(text: string) => void} notify
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {() => void} requestFrame
 */
export function createGuard(notify, t, requestFrame) {
  /** Says why an edit was refused. @param {unknown} err */
  const refused = (err) => notify(t('status.refused', { reason: errorText(t, err) }));
  return {
    refused,
    /** Runs an edit, saying so when it is refused. @param {() => void} fn */
    guarded(fn) {
      try {
        fn();
      } catch (e) {
        refused(e);
        requestFrame();
      }
    },
  };
}
