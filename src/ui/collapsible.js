import { h } from './dom.js';

/**
 * Turns a panel section (a <section> whose first child is its <h2>) into a <details> that
 * opens and closes from its heading — keyboard and screen-reader friendly by itself — and
 * remembers whether it was open.
 * @param {HTMLElement} section
 * @param {string} id names it in the preferences and in `data-section`
 * @param {{ get: (key: string) => unknown, set: (key: string, value: unknown) => void }} prefs
 * @param {boolean} [openByDefault]
 * @returns {HTMLDetailsElement}
 */
export function collapsible(section, id, prefs, openByDefault = true) {
  const [heading, ...rest] = Array.from(section.children);
  const stored = prefs.get(`section.${id}`);
  const details = h('details', { class: `section ${section.className}`.trim(), 'data-section': id }, [
    h('summary', {}, [heading]),
    ...rest,
  ]);
  details.open = typeof stored === 'boolean' ? stored : openByDefault;
  details.addEventListener('toggle', () => prefs.set(`section.${id}`, details.open));
  return details;
}
