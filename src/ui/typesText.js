/** Inputs that take no typed characters: a checkbox, a slider, a button keep the view keys. */
const KEYLESS_INPUTS = Object.freeze(['checkbox', 'radio', 'range', 'button', 'submit', 'reset', 'color', 'file', 'image']);

/**
 * Whether a typed character is text where it lands (a text or number box, a list's type-ahead,
 * editable text): the view keys (+ − 0 F H P), Ctrl/Cmd+A and the copy and paste of points
 * leave the keys to the field there. After a click on a checkbox or a slider the focus stays on
 * it, and H must still pan, Ctrl+C still copy the points.
 * @param {EventTarget | null} target the key's target, or the focused element
 * @returns {boolean}
 */
export function typesText(target) {
  const el = /** @type {HTMLElement | null} */ (target);
  if (!el?.tagName) return false;
  if (el.tagName === 'TEXTAREA' || el.tagName === 'SELECT' || el.isContentEditable) return true;
  return el.tagName === 'INPUT' && !KEYLESS_INPUTS.includes(/** @type {HTMLInputElement} */ (el).type);
}
