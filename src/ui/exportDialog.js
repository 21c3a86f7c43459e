import { EXPORT_FORMATS } from '../export/formats.js';
import { h } from './dom.js';
import { errorText } from './errorText.js';
import { createLivePreview } from './livePreview.js';

/** @typedef {import('../export/formats.js').ExportRow} ExportRow */
/** @typedef {import('../export/formats.js').ExportFile} ExportFile */
/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * @typedef {object} DialogHandlers what the dialog asks of the page (src/ui/fileActions.js does it)
 * @property {(name: string, options?: Record<string, unknown>) => Promise<ExportFile | null>} makeFile
 * @property {(file: ExportFile) => void} download
 * @property {(text: string) => Promise<boolean>} copyText false: refused, shown to copy by hand
 * @property {(name: string) => { exact: boolean, reasons: string[] } | null} codeVerdict whether a
 *   code format's library draws the current curve exactly, and if not why (message keys)
 */

/** The dialog's groups, in its order: every row of EXPORT_FORMATS that exports. */
const GROUPS = Object.freeze(['motion', 'frames', 'code', 'document', 'link']);

/** The motion formats that take a page or a snippet (an animated SVG is always itself). */
const PAGED = Object.freeze(['css', 'waapi', 'gsap', 'anime', 'lottie']);
/** The motion formats whose snippet moves an element the user names (Lottie's is its JSON). */
const SELECTED = Object.freeze(['css', 'waapi', 'gsap', 'anime']);

/**
 * The options the formats take, one row each: the control, its default, which formats take it
 * and, as things stand, whether it means anything. A row here is the whole of adding an option
 * to the dialog (its label in both languages).
 * @type {ReadonlyArray<{ key: string, type: 'checkbox' | 'text' | 'number', value: boolean | string | number,
 *   min?: number, max?: number, takes: (row: ExportRow, values: Record<string, unknown>) => boolean }>}
 */
const DIALOG_OPTIONS = Object.freeze([
  { key: 'page', type: 'checkbox', value: true, takes: (r) => PAGED.includes(String(r.name)) },
  {
    key: 'responsive',
    type: 'checkbox',
    value: false,
    takes: (r, o) => r.name === 'svg-smil' || (PAGED.includes(String(r.name)) && o.page === true),
  },
  { key: 'selector', type: 'text', value: '.car', takes: (r, o) => SELECTED.includes(String(r.name)) && o.page === false },
  { key: 'fps', type: 'number', value: 60, min: 1, max: 240, takes: (r) => r.group === 'frames' },
]);

/** The rows the dialog lists: every export with a name. */
const rows = () => /** @type {ExportRow[]} */ (EXPORT_FORMATS.filter((r) => 'name' in r && GROUPS.includes(r.group)));

/**
 * "Export / copy as code": a modal dialog that lists the formats, shows the chosen one's text
 * (selectable), copies it (or selects it to copy by hand when the clipboard refuses) or downloads
 * it, and plays a motion export live under the page's Content-Security-Policy.
 * @param {T} t @param {DialogHandlers} on
 */
export function createExportDialog(t, on) {
  const select = h('select', { id: 'export-format' }, formatOptions(t));
  const optionsBox = h('div', { class: 'export-options' });
  const code = h('pre', { class: 'export-code', id: 'export-code', tabindex: 0, 'aria-label': t('exportDialog.code') });
  // A picture (PNG) is shown, not read: the policy lets blob: images in.
  const picture = h('img', { class: 'export-picture', id: 'export-picture', alt: t('exportDialog.picture'), hidden: true });
  const note = h('p', { class: 'hint', id: 'export-note', role: 'status' });
  const preview = createLivePreview(t);
  const copy = h('button', { type: 'button', 'data-action': 'export.copy', text: t('exportDialog.copy') });
  const save = h('button', { type: 'button', 'data-action': 'export.download', text: t('exportDialog.download') });
  const close = h('button', { type: 'button', 'data-action': 'export.close', text: t('exportDialog.close') });
  const dialog = /** @type {HTMLDialogElement} */ (
    h('dialog', { id: 'export-dialog', class: 'export-dialog', 'aria-labelledby': 'export-dialog-title' }, [
      h('h2', { id: 'export-dialog-title', text: t('exportDialog.title') }),
      h('div', { class: 'field' }, [h('label', { for: 'export-format', text: t('exportDialog.format') }), select]),
      optionsBox,
      code,
      picture,
      note,
      preview.element,
      h('div', { class: 'row wrap' }, [copy, save, close]),
    ])
  );
  /** @type {Record<string, unknown>} */
  const values = Object.fromEntries(DIALOG_OPTIONS.map((o) => [o.key, o.value]));
  /** @type {ExportFile | null} */
  let file = null;
  let asked = 0;

  const row = () => rows().find((r) => r.name === select.value) ?? rows()[0];
  const optionsFor = (/** @type {ExportRow} */ r) =>
    Object.fromEntries(shownOptions(r, values).map((o) => [o.key, values[o.key]]));
  const ui = { code, picture, copy, save };
  const refresh = async () => {
    const r = row();
    const options = optionsFor(r);
    showOptions(optionsBox, optionControls(t, r, values, refresh));
    const mine = ++asked;
    const current = () => mine === asked;
    try {
      const made = await on.makeFile(/** @type {string} */ (r.name), options);
      if (!current()) return;
      file = made;
      showFile(ui, made);
      note.textContent = r.group === 'code' ? codeNote(t, on.codeVerdict(/** @type {string} */ (r.name))) : '';
      if (r.group === 'motion') await preview.show(r, options, on.makeFile, current);
      else preview.hide();
    } catch (e) {
      if (!current()) return;
      // Nothing to hand over after a refusal: no file rather than the last format's.
      file = null;
      showFile(ui, null);
      preview.hide();
      note.textContent = t('exportDialog.failed', { reason: errorText(t, e) });
    }
  };
  select.addEventListener('change', refresh);
  copy.addEventListener('click', async () => {
    if (!file?.text) return;
    if (await on.copyText(file.text)) note.textContent = t('exportDialog.copied');
    else {
      selectText(code);
      note.textContent = t('exportDialog.copyByHand');
    }
  });
  save.addEventListener('click', () => file && on.download(file));
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => {
    // A file still being made is not shown in a closed dialog; a picture's address is let go.
    asked++;
    preview.hide();
    showPicture(picture, undefined);
  });
  return {
    element: dialog,
    /** Opens the dialog on the current work. @returns {Promise<void>} done when its text is shown */
    open() {
      if (!dialog.open) dialog.showModal?.();
      select.focus();
      return refresh();
    },
  };
}

/**
 * Shows a file: its text to read, or its bytes as a picture; Copy for text, Download for a file
 * with a name (a link is copied, not saved); nothing for none.
 * @param {{ code: HTMLElement, picture: HTMLImageElement, copy: HTMLButtonElement, save: HTMLButtonElement }} ui
 * @param {ExportFile | null} made
 */
function showFile({ code, picture, copy, save }, made) {
  code.textContent = made?.text ?? '';
  showPicture(picture, made?.bytes);
  code.hidden = !picture.hidden;
  copy.disabled = typeof made?.text !== 'string';
  save.disabled = !made?.filename;
}

/**
 * Shows a file's bytes as a picture, or hides it when there are none; the last picture's address
 * is let go.
 * @param {HTMLImageElement} img @param {Blob | undefined} bytes
 */
function showPicture(img, bytes) {
  if (img.src.startsWith('blob:')) URL.revokeObjectURL(img.src);
  img.hidden = !bytes;
  if (bytes) img.src = URL.createObjectURL(bytes);
  else img.removeAttribute('src');
}

/** The format list, grouped. @param {T} t */
function formatOptions(t) {
  return GROUPS.map((group) =>
    h(
      'optgroup',
      { label: t(`exportDialog.group.${group}`) },
      rows()
        .filter((r) => r.group === group)
        .map((r) => h('option', { value: r.name, text: t(r.label) })),
    ),
  );
}

/**
 * The controls of the options the format takes, each changing `values` and showing the file again.
 * @param {T} t @param {ExportRow} r @param {Record<string, unknown>} values @param {() => void} changed
 */
function optionControls(t, r, values, changed) {
  return shownOptions(r, values).map((o) => {
    const id = `export-option-${o.key}`;
    const input = /** @type {HTMLInputElement} */ (
      h('input', {
        id,
        type: o.type,
        ...(o.type === 'checkbox' ? { checked: values[o.key] === true } : { value: String(values[o.key]) }),
        ...(o.min !== undefined ? { min: o.min, max: o.max, step: 1 } : {}),
      })
    );
    input.addEventListener('change', () => {
      values[o.key] = o.type === 'checkbox' ? input.checked : o.type === 'number' ? Number(input.value) : input.value;
      changed();
    });
    const label = h('label', { for: id, text: t(`exportDialog.option.${o.key}`) });
    return h(
      'div',
      { class: o.type === 'checkbox' ? 'field check' : 'field' },
      o.type === 'checkbox' ? [input, label] : [label, input],
    );
  });
}

/** The options a row takes as things stand (a selector only for a snippet). @param {ExportRow} r @param {Record<string, unknown>} values */
const shownOptions = (r, values) => DIALOG_OPTIONS.filter((o) => o.takes(r, values));

/**
 * Puts the option controls in, the focused one keeping the focus (they are made again on each
 * change: which there are depends on the others).
 * @param {HTMLElement} box @param {HTMLElement[]} controls
 */
function showOptions(box, controls) {
  const focused = box.contains(box.ownerDocument.activeElement) ? box.ownerDocument.activeElement?.id : '';
  box.replaceChildren(...controls);
  if (focused) /** @type {HTMLElement | null} */ (box.querySelector(`#${focused}`))?.focus();
}

/**
 * Whether generated code draws this very curve, and if not why, in the page's language.
 * @param {T} t @param {{ exact: boolean, reasons: string[] } | null} verdict
 */
function codeNote(t, verdict) {
  if (!verdict) return '';
  if (verdict.exact) return t('exportDialog.exact');
  return t('exportDialog.notExact', { reasons: verdict.reasons.map((r) => t(r)).join('; ') });
}

/** Selects an element's text, for copying by hand. @param {HTMLElement} el */
function selectText(el) {
  const selection = el.ownerDocument.getSelection();
  if (!selection) return;
  // Focus first: focusing may move the selection (it does in jsdom).
  el.focus();
  const range = el.ownerDocument.createRange();
  range.selectNodeContents(el);
  selection.removeAllRanges();
  selection.addRange(range);
}
