import { EXAMPLES } from '../state/examples.js';
import { LIMITS } from '../state/limits.js';
import { CHOICES, SLIDERS, TOGGLES } from './controls.js';
import { h } from './dom.js';

/**
 * @typedef {object} PanelHandlers
 * @property {(key: string, value: unknown) => void} setOption a curve setting (undoable)
 * @property {(patch: Record<string, unknown>) => void} setView a display setting
 * @property {() => void} undo
 * @property {() => void} redo
 * @property {() => void} clear
 * @property {() => void} generate
 * @property {(name: string) => void} loadExample
 * @property {() => void} exportJson
 * @property {() => void} exportSvg
 * @property {() => void} exportPng
 * @property {(file: File) => void} importFile
 * @property {() => void} share
 * @property {() => void} switchLanguage
 */

/**
 * Builds the control panel from the tables in controls.js. Inputs only call handlers; `update`
 * writes the state back into them (so undo moves the sliders too).
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {PanelHandlers} on
 * @returns {{ element: HTMLElement, update: (state: import('../state/store.js').State, canUndo: boolean, canRedo: boolean) => void,
 *   showShareLink: (url: string) => void }}
 */
export function createPanel(t, on) {
  /** @type {((state: import('../state/store.js').State) => void)[]} */
  const updaters = [];

  const sliders = SLIDERS.map((row) => {
    const id = `ctl-${row.key}`;
    const input = h('input', { id, type: 'range', min: row.min, max: row.max, step: row.step, 'data-key': row.key });
    const readout = h('output', { for: id, class: 'readout', 'data-readout': row.key });
    input.addEventListener('input', () => on.setOption(row.key, Number(input.value)));
    updaters.push((state) => {
      const value = /** @type {number} */ (/** @type {Record<string, unknown>} */ (state.doc)[row.key]);
      if (Number(input.value) !== value) input.value = String(value);
      readout.textContent = value.toFixed(row.digits);
    });
    return h('div', { class: 'field' }, [
      h('label', { for: id }, [t(`${row.key}.label`), ' ', readout]),
      input,
      row.hint ? h('div', { class: 'hint', text: t(row.hint) }) : null,
    ]);
  });

  const choices = CHOICES.map((row) => {
    const id = `ctl-${row.key}`;
    const select = h(
      'select',
      { id, 'data-key': row.key },
      row.options.map((value) => h('option', { value: String(value), text: t(`${row.key}.${value}`) })),
    );
    select.addEventListener('change', () => {
      const raw = select.value;
      const value = typeof row.options[0] === 'number' ? Number(raw) : raw;
      if (row.scope === 'doc') on.setOption(row.key, value);
      else on.setView({ [row.key]: value });
    });
    updaters.push((state) => {
      const source = row.scope === 'doc' ? state.doc : state.view;
      const value = String(/** @type {Record<string, unknown>} */ (source)[row.key]);
      if (select.value !== value) select.value = value;
    });
    return h('div', { class: 'field' }, [h('label', { for: id, text: t(`${row.key}.label`) }), select]);
  });

  const toggles = TOGGLES.map((row) => {
    const id = `ctl-${row.key}`;
    const box = h('input', { id, type: 'checkbox', 'data-key': row.key });
    box.addEventListener('change', () => {
      if (row.scope === 'doc') on.setOption(row.key, box.checked);
      else on.setView({ [row.key]: box.checked });
    });
    updaters.push((state) => {
      const source = row.scope === 'doc' ? state.doc : state.view;
      box.checked = Boolean(/** @type {Record<string, unknown>} */ (source)[row.key]);
    });
    return h('div', { class: 'toggle' }, [box, h('label', { for: id, text: t(row.label) })]);
  });

  const button = (/** @type {string} */ key, /** @type {() => void} */ handler, attrs = {}) => {
    const b = h('button', { type: 'button', 'data-action': key, text: t(key), ...attrs });
    b.addEventListener('click', handler);
    return b;
  };
  const undo = button('undo', on.undo, { title: 'Ctrl+Z' });
  const redo = button('redo', on.redo, { title: 'Ctrl+Shift+Z' });

  const exampleSelect = h(
    'select',
    { id: 'ctl-example' },
    Object.keys(EXAMPLES).map((name) => h('option', { value: name, text: t(`example.${name}`) })),
  );
  const fileInput = h('input', { type: 'file', accept: 'application/json,.json', id: 'import-file', class: 'visually-hidden' });
  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    if (file) on.importFile(file);
    fileInput.value = '';
  });

  // Shown when the clipboard refuses the link: selectable, for copying by hand.
  const shareField = h('input', { id: 'share-link', type: 'text', readonly: true, 'aria-label': t('share.field') });
  const shareRow = h('div', { class: 'field', hidden: true }, [
    h('label', { for: 'share-link', text: t('share.field') }),
    shareField,
  ]);

  const [curveToggle, ...viewToggles] = toggles;
  const element = h('div', { class: 'panel-body' }, [
    h('section', {}, [
      h('h2', { text: t('section.curve') }),
      ...sliders,
      curveToggle,
      choices[0],
      choices[1],
      button('generate', on.generate),
    ]),
    h('section', {}, [h('h2', { text: t('section.show') }), choices[2], ...viewToggles]),
    h('section', {}, [
      h('h2', { text: t('section.edit') }),
      h('div', { class: 'row' }, [undo, redo, button('clear', on.clear)]),
      h('div', { class: 'field' }, [
        h('label', { for: 'ctl-example', text: t('example.label') }),
        h('div', { class: 'row' }, [exampleSelect, button('example.load', () => on.loadExample(exampleSelect.value))]),
      ]),
      h('p', { class: 'hint', text: t('help') }),
    ]),
    h('section', {}, [
      h('h2', { text: t('section.file') }),
      h('div', { class: 'row wrap' }, [
        button('export.json', on.exportJson),
        button('export.svg', on.exportSvg),
        button('export.png', on.exportPng),
        h('label', { for: 'import-file', class: 'button', role: 'button', tabindex: 0, text: t('import.json') }),
        fileInput,
        button('share', on.share),
      ]),
      shareRow,
      h('p', {
        class: 'hint',
        text: t('limits', { points: LIMITS.maxPoints, samples: LIMITS.maxSamples, coord: LIMITS.maxCoordinate }),
      }),
    ]),
  ]);
  const importLabel = /** @type {HTMLElement} */ (element.querySelector('label[for="import-file"]'));
  importLabel.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      fileInput.click();
    }
  });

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
    update(state, canUndo, canRedo) {
      for (const u of updaters) u(state);
      undo.disabled = !canUndo;
      redo.disabled = !canRedo;
    },
  };
}
