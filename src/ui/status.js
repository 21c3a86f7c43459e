/** How long a message stays in the status line, ms. */
export const STATUS_MS = 8000;

/**
 * The status line: a live region that screen readers read out; a message stays STATUS_MS.
 * @param {HTMLElement} element
 * @param {Window} win
 * @returns {(text: string) => void}
 */
export function createStatus(element, win) {
  let timer = 0;
  return (text) => {
    element.textContent = text;
    win.clearTimeout(timer);
    timer = win.setTimeout(() => (element.textContent = ''), STATUS_MS);
  };
}
