/**
 * Creates an element. Text goes in as textContent, never as markup, so user data cannot
 * inject anything.
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {Record<string, string | number | boolean | undefined>} [attrs] attributes; `text` sets textContent
 * @param {(Node | string | null | undefined | false)[]} [children]
 * @returns {HTMLElementTagNameMap[K]}
 */
export function h(tag, attrs = {}, children = []) {
  const el = document.createElement(tag);
  for (const [name, value] of Object.entries(attrs)) {
    if (value === undefined || value === false) continue;
    if (name === 'text') el.textContent = String(value);
    else el.setAttribute(name, value === true ? '' : String(value));
  }
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    el.append(child);
  }
  return el;
}

/**
 * Writes an element's text only when it differs: panels are written every frame while the car
 * drives, and each DOM write costs a layout.
 * @param {Element} el @param {string} text
 * @returns {boolean} whether it was written
 */
export function setText(el, text) {
  if (el.textContent === text) return false;
  el.textContent = text;
  return true;
}
