import { LIMITS } from '../state/limits.js';
import { h } from './dom.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {import('./panel.js').PanelHandlers} PanelHandlers */

/**
 * @param {T} t @param {PanelHandlers} on
 * @param {(key: string, handler: () => void, attrs?: object) => HTMLButtonElement} button
 * @param {(n: number) => string} number
 */
export function fileSection(t, on, button, number) {
  // The label is the one Tab stop of the import; the input itself is out of the Tab order.
  const fileInput = h('input', {
    type: 'file',
    accept: 'application/json,.json',
    id: 'import-file',
    class: 'visually-hidden',
    tabindex: -1,
  });
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) on.importFile(file);
    fileInput.value = '';
  });
  const importLabel = h('label', { for: 'import-file', class: 'button', role: 'button', tabindex: 0, text: t('import.json') });
  importLabel.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      fileInput.click();
    }
  });
  // Shown when the clipboard refuses the link: selectable, for copying by hand.
  const shareField = h('input', { id: 'share-link', type: 'text', readonly: true });
  const shareRow = h('div', { class: 'field', hidden: true }, [
    h('label', { for: 'share-link', text: t('share.field') }),
    shareField,
  ]);
  const limits = { points: number(LIMITS.maxPoints), samples: number(LIMITS.maxSamples), coord: number(LIMITS.maxCoordinate) };
  const element = h('section', {}, [
    h('h2', { text: t('section.file') }),
    h('div', { class: 'row wrap' }, [
      button('export.json', on.exportJson),
      button('export.svg', on.exportSvg),
      button('export.png', on.exportPng),
      importLabel,
      fileInput,
      button('share', on.share),
    ]),
    shareRow,
    h('p', { class: 'hint', 'data-limits': '', text: t('limits', limits) }),
  ]);
  return {
    element,
    /** Shows the link in a selected text field, or hides the field for ''. @param {string} url */
    showShareLink(url) {
      shareRow.hidden = url === '';
      shareField.value = url;
      if (url) {
        shareField.focus();
        shareField.select();
      }
    },
  };
}
