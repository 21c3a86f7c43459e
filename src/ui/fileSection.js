import { EXPORT_FORMATS } from '../export/formats.js';
import { LIMITS } from '../state/limits.js';
import { h } from './dom.js';
import { createExportDialog } from './exportDialog.js';
import { createImportDialog } from './importDialog.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {import('./panel.js').PanelHandlers} PanelHandlers */

/**
 * The File section: one control per row of EXPORT_FORMATS that belongs here (the document's own
 * files, an import, the share link), in the table's order: a button for an export, a file picker
 * for an import; then the button that opens "Import SVG path", the one that opens "Export / copy as code" (every other row: the motion,
 * the frames, the code), the field that shows a share link to copy by hand, and the limits.
 * @param {T} t
 * @param {Pick<PanelHandlers, 'exportAs' | 'importFile' | 'makeFile' | 'download' | 'copyText' | 'codeVerdict' | 'fitSteps' | 'readSvg' | 'applyFit' | 'curve'>} on
 *   what the rows call (src/ui/fileActions.js does it)
 * @param {(key: string, handler: () => void, attrs?: object) => HTMLButtonElement} button
 * @param {(n: number) => string} number
 */
export function fileSection(t, on, button, number) {
  const { exportAs, importFile } = on;
  const here = EXPORT_FORMATS.filter((row) => row.kind === 'import' || row.group === 'document' || row.group === 'link');
  const dialog = createExportDialog(t, on);
  const importDialog = createImportDialog(t, on);
  const controls = here.flatMap((row) =>
    row.kind === 'import'
      ? filePicker(t, row, (file) => importFile(file, row.key))
      : [button(row.key, () => exportAs(row.key), { text: t(row.label) })],
  );
  controls.push(
    button('importPath.open', () => void importDialog.open(), { 'aria-haspopup': 'dialog' }),
    button('exportDialog.open', () => void dialog.open(), { 'aria-haspopup': 'dialog' }),
  );
  // Shown when the clipboard refuses the link: selectable, for copying by hand.
  const shareField = h('input', { id: 'share-link', type: 'text', readonly: true });
  const shareRow = h('div', { class: 'field', hidden: true }, [
    h('label', { for: 'share-link', text: t('share.field') }),
    shareField,
  ]);
  const limits = { points: number(LIMITS.maxPoints), samples: number(LIMITS.maxSamples), coord: number(LIMITS.maxCoordinate) };
  const element = h('section', {}, [
    h('h2', { text: t('section.file') }),
    h('div', { class: 'row wrap' }, controls),
    shareRow,
    h('p', { class: 'hint', 'data-limits': '', text: t('limits', limits) }),
    dialog.element,
    importDialog.element,
  ]);
  return {
    element,
    dialog,
    importDialog,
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

/**
 * An import's control: a label styled as a button, which is its one Tab stop, and the hidden
 * file input it opens (out of the Tab order).
 * @param {T} t @param {import('../export/formats.js').ImportRow} row @param {(file: File) => void} open
 * @returns {HTMLElement[]}
 */
function filePicker(t, row, open) {
  const input = h('input', { type: 'file', accept: row.accept, id: row.inputId, class: 'visually-hidden', tabindex: -1 });
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) open(file);
    input.value = '';
  });
  const label = h('label', { for: row.inputId, class: 'button', role: 'button', tabindex: 0, text: t(row.label) });
  label.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      input.click();
    }
  });
  return [label, input];
}
