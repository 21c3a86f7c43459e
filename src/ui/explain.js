import { h } from './dom.js';

let count = 0;

/**
 * A small "?" button that shows a short explanation under the control it belongs to (and as
 * its tooltip), for the terms a student meets here for the first time.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {string} key the explanation's message key
 * @param {string} term what it explains, for the button's accessible name
 * @returns {{ button: HTMLButtonElement, text: HTMLElement }}
 */
export function explain(t, key, term) {
  const id = `explain-${++count}`;
  const text = h('p', { id, class: 'explain', hidden: true, text: t(key) });
  const button = h('button', {
    type: 'button',
    class: 'help',
    title: t(key),
    'aria-label': t('help.what', { term }),
    'aria-expanded': 'false',
    'aria-controls': id,
    'data-explain': key,
    text: '?',
  });
  button.addEventListener('click', () => {
    text.hidden = !text.hidden;
    button.setAttribute('aria-expanded', String(!text.hidden));
  });
  return { button, text };
}
