import { EXAMPLES } from '../state/examples.js';
import { CHOICES, SLIDERS, TOGGLES } from './controls.js';
import { h } from './dom.js';
import { explain } from './explain.js';
import { fileSection } from './fileSection.js';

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
 * @property {(key: string) => void} [changing] a control is being changed (grain: show the samples)
 */

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {(state: import('../state/store.js').State) => void} Updater */

/**
 * Builds the control panel's sections from the tables in controls.js. Inputs only call
 * handlers; `update` writes the state back into every control after every change, accepted
 * or refused (so undo moves the sliders, and a refused value springs back).
 * @param {T} t
 * @param {PanelHandlers} on
 * @param {(n: number) => string} number formats a count in the page's language (20,000)
 */
export function createPanel(t, on, number) {
  /** @type {Updater[]} */
  const updaters = [];
  const sliders = SLIDERS.map((row) => slider(t, row, on, updaters));
  const choices = Object.fromEntries(CHOICES.map((row) => [row.key, choice(t, row, on, updaters)]));
  const toggles = Object.fromEntries(TOGGLES.map((row) => [row.key, toggle(t, row, on, updaters)]));
  const button = (/** @type {string} */ key, /** @type {() => void} */ handler, attrs = {}) => {
    const b = h('button', { type: 'button', 'data-action': key, text: t(key), ...attrs });
    b.addEventListener('click', handler);
    return b;
  };
  const undo = button('undo', on.undo, { title: 'Ctrl+Z' });
  const redo = button('redo', on.redo, { title: 'Ctrl+Shift+Z' });
  const file = fileSection(t, on, button, number);
  const byScope = (/** @type {string} */ scope) => CHOICES.filter((r) => r.scope === scope).map((r) => choices[r.key]);
  const togglesOf = (/** @type {string} */ scope) => TOGGLES.filter((r) => r.scope === scope).map((r) => toggles[r.key]);

  const sections = {
    curve: h('section', {}, [
      h('h2', { text: t('section.curve') }),
      ...sliders,
      ...togglesOf('doc'),
      ...byScope('doc'),
      button('generate', on.generate),
    ]),
    show: h('section', {}, [h('h2', { text: t('section.show') }), ...byScope('view'), ...togglesOf('view')]),
    edit: editSection(t, on, button, [undo, redo]),
    file: file.element,
  };
  return {
    sections,
    showShareLink: file.showShareLink,
    /** @param {import('../state/store.js').State} state @param {boolean} canUndo @param {boolean} canRedo */
    update(state, canUndo, canRedo) {
      for (const u of updaters) u(state);
      undo.disabled = !canUndo;
      redo.disabled = !canRedo;
    },
  };
}

/** A row's label, with its "?" explanation when it has one. @param {T} t @param {{ help?: string }} row */
function labelled(t, row, /** @type {HTMLElement} */ label) {
  if (!row.help) return { head: label, text: null };
  const { button, text } = explain(t, row.help, label.textContent ?? '');
  return { head: h('div', { class: 'label-row' }, [label, button]), text };
}

/** @param {T} t @param {(typeof SLIDERS)[number]} row @param {PanelHandlers} on @param {Updater[]} updaters */
function slider(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const input = h('input', { id, type: 'range', min: row.min, max: row.max, step: row.step, 'data-key': row.key });
  const readout = h('output', { for: id, class: 'readout', 'data-readout': row.key });
  input.addEventListener('input', () => {
    on.changing?.(row.key);
    on.setOption(row.key, Number(input.value));
  });
  updaters.push((state) => {
    const value = /** @type {number} */ (/** @type {Record<string, unknown>} */ (state.doc)[row.key]);
    if (Number(input.value) !== value) input.value = String(value);
    readout.textContent = value.toFixed(row.digits);
  });
  const { head, text } = labelled(t, row, h('label', { for: id }, [t(`${row.key}.label`), ' ', readout]));
  return h('div', { class: 'field' }, [head, text, input, row.hint ? h('div', { class: 'hint', text: t(row.hint) }) : null]);
}

/** @param {T} t @param {(typeof CHOICES)[number]} row @param {PanelHandlers} on @param {Updater[]} updaters */
function choice(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const options = /** @type {readonly (string | number)[]} */ (row.options);
  const select = h(
    'select',
    { id, 'data-key': row.key },
    options.map((value) => h('option', { value: String(value), text: t(`${row.key}.${value}`) })),
  );
  select.addEventListener('change', () => {
    const value = typeof options[0] === 'number' ? Number(select.value) : select.value;
    if (row.scope === 'doc') on.setOption(row.key, value);
    else on.setView({ [row.key]: value });
  });
  updaters.push((state) => {
    const source = row.scope === 'doc' ? state.doc : state.view;
    const value = String(/** @type {Record<string, unknown>} */ (source)[row.key]);
    if (select.value !== value) select.value = value;
  });
  const { head, text } = labelled(t, row, h('label', { for: id, text: t(`${row.key}.label`) }));
  return h('div', { class: 'field' }, [head, text, select]);
}

/** @param {T} t @param {(typeof TOGGLES)[number]} row @param {PanelHandlers} on @param {Updater[]} updaters */
function toggle(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const box = h('input', { id, type: 'checkbox', 'data-key': row.key });
  const why = row.disabledHint ? h('div', { class: 'hint', id: `${id}-why`, hidden: true }) : null;
  box.addEventListener('change', () => {
    if (row.scope === 'doc') on.setOption(row.key, box.checked);
    else on.setView({ [row.key]: box.checked });
  });
  updaters.push((state) => {
    const source = row.scope === 'doc' ? state.doc : state.view;
    const off = row.minPoints !== undefined && state.doc.points.length < row.minPoints;
    // Below its minimum the setting does not act, and the box shows what the curve does.
    box.checked = !off && Boolean(/** @type {Record<string, unknown>} */ (source)[row.key]);
    if (!why) return;
    // Written only when it changes: this runs every frame, and a DOM write costs a layout.
    if (box.disabled === off) return;
    box.disabled = off;
    why.hidden = !off;
    why.textContent = off ? t(row.disabledHint ?? '', { n: row.minPoints ?? 0 }) : '';
    if (off) box.setAttribute('aria-describedby', why.id);
    else box.removeAttribute('aria-describedby');
  });
  const label = h('label', { for: id, text: t(row.label) });
  const { head, text } = labelled(t, row, h('span', { class: 'toggle' }, [box, label]));
  return h('div', { class: 'toggle-row' }, [head, text, why]);
}

/**
 * @param {T} t @param {PanelHandlers} on
 * @param {(key: string, handler: () => void, attrs?: object) => HTMLButtonElement} button
 * @param {HTMLButtonElement[]} undoRedo
 */
function editSection(t, on, button, undoRedo) {
  const exampleSelect = h(
    'select',
    { id: 'ctl-example' },
    Object.keys(EXAMPLES).map((name) => h('option', { value: name, text: t(`example.${name}`) })),
  );
  return h('section', {}, [
    h('h2', { text: t('section.edit') }),
    h('div', { class: 'row' }, [...undoRedo, button('clear', on.clear)]),
    h('div', { class: 'field' }, [
      h('label', { for: 'ctl-example', text: t('example.label') }),
      h('div', { class: 'row' }, [exampleSelect, button('example.load', () => on.loadExample(exampleSelect.value))]),
    ]),
    h('p', { class: 'hint', text: t('help') }),
  ]);
}
