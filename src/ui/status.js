/** How long a message stays in the status line, ms. */
export const STATUS_MS = 8000;

/**
 * The status line: a live region that screen readers read out; a message stays STATUS_MS.
 * `withdraw(text)` takes a message down early if it is still the one shown (a refusal the user
 * has since put right).
 * @param {HTMLElement} element
 * @param {Window} win
 * @returns {((text: string) => void) & { withdraw: (text: string) => void }}
 */
export function createStatus(element, win) {
  let timer = 0;
  /** @param {string} text */
  const notify = (text) => {
    element.textContent = text;
    win.clearTimeout(timer);
    timer = win.setTimeout(() => (element.textContent = ''), STATUS_MS);
  };
  /** @param {string} text */
  const withdraw = (text) => {
    if (element.textContent !== text) return;
    element.textContent = '';
    win.clearTimeout(timer);
  };
  return Object.assign(notify, { withdraw });
}
