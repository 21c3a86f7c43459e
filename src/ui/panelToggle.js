/**
 * The phone's Controls button: opens and closes the panel drawer (the body's `panel-open`
 * class), saying which in aria-expanded.
 * @param {HTMLButtonElement} button
 */
export function attachPanelToggle(button) {
  const body = button.ownerDocument.body;
  button.addEventListener('click', () => {
    const open = body.classList.toggle('panel-open');
    button.setAttribute('aria-expanded', String(open));
  });
  return {
    /** @param {string} text the button's text, in the page's language */
    setText(text) {
      button.textContent = text;
    },
  };
}
