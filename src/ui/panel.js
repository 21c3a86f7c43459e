import { subscript } from '../render/drawGuides.js';
import { EXAMPLES } from '../state/examples.js';
import { controlsOf } from './controls.js';
import { h } from './dom.js';
import { explain } from './explain.js';
import { fileSection } from './fileSection.js';
import { positionField } from './positionField.js';

/**
 * @typedef {object} PanelHandlers
 * @property {(key: string, value: unknown) => void} setOption a curve setting (undoable)
 * @property {(index: number, key: string, value: number | undefined, mergeKey?: string | null) => void} setPointOption
 *   a point's own value (undoable); undefined: the point uses the curve's again
 * @property {(index: number, axis: 'x' | 'y', value: number | undefined) => void} setPosition a
 *   point's typed x or y, world units (one undoable edit); undefined: the field held no number
 * @property {(patch: Record<string, unknown>) => void} setView a display setting
 * @property {() => void} undo
 * @property {() => void} redo
 * @property {() => void} clear
 * @property {(name: string) => void} loadExample
 * @property {(key: string) => void} exportAs runs an export row of src/export/formats.js
 * @property {(file: File, key?: string) => void} importFile reads a file with an import row
 * @property {(name: string, options?: Record<string, unknown>) => Promise<import('../export/formats.js').ExportFile | null>} makeFile
 *   makes an export's file without handing it over (the export dialog shows it)
 * @property {(file: import('../export/formats.js').ExportFile) => void} download offers a file as a download
 * @property {(text: string) => Promise<boolean>} copyText puts text on the clipboard; false when refused
 * @property {(name: string) => { exact: boolean, reasons: string[] } | null} codeVerdict whether a
 *   code format's library draws the current curve exactly
 * @property {import('./importDialog.js').ImportHandlers['fitSteps']} fitSteps fits an SVG path in steps, changing nothing
 * @property {import('./importDialog.js').ImportHandlers['readSvg']} readSvg an SVG file's shapes
 * @property {import('./importDialog.js').ImportHandlers['applyFit']} applyFit makes a fit the work (undoable)
 * @property {import('./importDialog.js').ImportHandlers['curve']} curve the curve's settings a fit uses
 * @property {() => number} sketchTolerance the Sketch tool's tolerance, px on screen
 * @property {(px: number) => void} setSketchTolerance
 * @property {(key: string) => void} [changing] a control is being changed (grain: show the samples)
 */

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {(state: import('../state/store.js').State) => void} Updater */
/** @typedef {import('./controls.js').ControlRow} Row */

/** The sections built from control rows, in the panel's order. */
const ROW_SECTIONS = Object.freeze(['curve', 'show']);

/**
 * Builds the control panel's sections: "curve" and "show" from the control rows (controls.js),
 * grouped by their section and sorted by their order; "edit" and "file" around them. Inputs
 * only call handlers; `update` writes the state back into every control after every change,
 * accepted or refused (so undo moves the sliders, and a refused value springs back).
 * @param {T} t
 * @param {PanelHandlers} on
 * @param {(n: number) => string} number formats a count in the page's language (20,000)
 */
export function createPanel(t, on, number) {
  /** @type {Updater[]} */
  const updaters = [];
  const button = (/** @type {string} */ key, /** @type {() => void} */ handler, attrs = {}) => {
    const b = h('button', { type: 'button', 'data-action': key, text: t(key), ...attrs });
    b.addEventListener('click', handler);
    return b;
  };
  const undo = button('undo', on.undo, { title: 'Ctrl+Z' });
  const redo = button('redo', on.redo, { title: 'Ctrl+Shift+Z' });
  const file = fileSection(t, on, button, number);
  /** @type {Record<string, HTMLElement>} */
  const sections = {};
  for (const section of ROW_SECTIONS) {
    const rows = controlsOf(section).map((row) => BUILDERS[row.kind](t, row, on, updaters));
    sections[section] = h('section', {}, [h('h2', { text: t(`section.${section}`) }), ...rows]);
  }
  sections.edit = editSection(t, on, button, [undo, redo]);
  sections.file = file.element;
  return {
    sections,
    showShareLink: file.showShareLink,
    /** Opens "Import SVG path", with a file's shapes when given. @param {Blob & { name?: string }} [svg] */
    openImport: (svg) => file.importDialog.open(svg),
    /** @param {import('../state/store.js').State} state @param {boolean} canUndo @param {boolean} canRedo */
    update(state, canUndo, canRedo) {
      for (const u of updaters) u(state);
      undo.disabled = !canUndo;
      redo.disabled = !canRedo;
    },
  };
}

/**
 * The value a row shows: from the document or the view.
 * @param {import('../state/store.js').State} state @param {Row} row
 */
const current = (state, row) => /** @type {Record<string, unknown>} */ (row.scope === 'view' ? state.view : state.doc)[row.key];

/**
 * Writes a row's new value through its handler.
 * @param {PanelHandlers} on @param {Row} row @param {unknown} value
 */
function write(on, row, value) {
  if (row.scope === 'doc') on.setOption(row.key, value);
  else on.setView({ [row.key]: value });
}

/** A row's label, with its "?" explanation when it has one. @param {T} t @param {{ help?: string }} row */
function labelled(t, row, /** @type {HTMLElement} */ label) {
  if (!row.help) return { head: label, text: null };
  const { button, text } = explain(t, row.help, label.textContent ?? '');
  return { head: h('div', { class: 'label-row' }, [label, button]), text };
}

/** @param {T} t @param {Row} row @param {PanelHandlers} on @param {Updater[]} updaters */
function slider(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const input = h('input', { id, type: 'range', min: row.min, max: row.max, step: row.step, 'data-key': row.key });
  const readout = h('output', { for: id, class: 'readout', 'data-readout': row.key });
  input.addEventListener('input', () => {
    on.changing?.(row.key);
    write(on, row, Number(input.value));
  });
  updaters.push((state) => {
    const value = /** @type {number} */ (current(state, row));
    if (Number(input.value) !== value) input.value = String(value);
    readout.textContent = value.toFixed(row.digits);
  });
  const { head, text } = labelled(t, row, h('label', { for: id }, [t(row.label), ' ', readout]));
  const hint = row.hint ? h('div', { class: 'hint', text: t(row.hint) }) : null;
  return h('div', { class: 'field' }, [head, text, input, hint, familyGate(t, row, [input], updaters)]);
}

/**
 * A setting that the current curve family does not use (τ under the B-spline, α under the
 * natural spline): its controls disabled, and a line that says so. Written only when it changes.
 * @param {T} t @param {Row} row @param {HTMLInputElement[] | HTMLSelectElement[] | HTMLElement[]} controls
 * @param {Updater[]} updaters
 * @returns {HTMLElement | null} the line, or null for a setting every family uses
 */
function familyGate(t, row, controls, updaters) {
  const families = row.families;
  if (!families) return null;
  const note = h('div', { class: 'hint', id: `ctl-${row.key}-${row.scope}-family`, hidden: true });
  let shown = '';
  updaters.push((state) => {
    const { curve } = state.doc;
    const off = !families.includes(curve);
    const key = off ? curve : '';
    if (key === shown) return;
    shown = key;
    note.hidden = !off;
    note.textContent = off ? t('family.ignores', { family: t(`curve.${curve}`) }) : '';
    for (const c of controls) {
      /** @type {HTMLInputElement} */ (c).disabled = off;
      if (off) c.setAttribute('aria-describedby', note.id);
      else c.removeAttribute('aria-describedby');
    }
  });
  return note;
}

/** @param {T} t @param {Row} row @param {PanelHandlers} on @param {Updater[]} updaters */
function choice(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const options = /** @type {readonly (string | number)[]} */ (row.values);
  const select = h(
    'select',
    { id, 'data-key': row.key },
    options.map((value) => h('option', { value: String(value), text: t(`${row.key}.${value}`) })),
  );
  select.addEventListener('change', () => {
    write(on, row, typeof options[0] === 'number' ? Number(select.value) : select.value);
  });
  updaters.push((state) => {
    const value = String(current(state, row));
    if (select.value !== value) select.value = value;
  });
  const { head, text } = labelled(t, row, h('label', { for: id, text: t(row.label) }));
  if (row.with) withGate(row.with, select, updaters);
  return h('div', { class: 'field' }, [head, text, select, familyGate(t, row, [select], updaters)]);
}

/**
 * A setting that qualifies another (the comb's scale, the ticks' Δt) is disabled while that
 * one is off: it would change nothing a user could see. Written only when it changes. Not for a
 * row with `families` too (the family gate writes only on a family change; a table test keeps
 * the two apart).
 * @param {string} key the boolean view setting @param {HTMLSelectElement} control @param {Updater[]} updaters
 */
function withGate(key, control, updaters) {
  updaters.push((state) => {
    const off = !(/** @type {Record<string, unknown>} */ (state.view)[key]);
    if (control.disabled !== off) control.disabled = off;
  });
}

/** @param {T} t @param {Row} row @param {PanelHandlers} on @param {Updater[]} updaters */
function toggle(t, row, on, updaters) {
  const id = `ctl-${row.key}`;
  const box = h('input', { id, type: 'checkbox', 'data-key': row.key });
  const why = row.disabledHint ? h('div', { class: 'hint', id: `${id}-why`, hidden: true }) : null;
  box.addEventListener('change', () => write(on, row, box.checked));
  updaters.push((state) => {
    const off = row.minPoints !== undefined && state.doc.points.length < row.minPoints;
    // Below its minimum the setting does not act, and the box shows what the curve does.
    box.checked = !off && Boolean(current(state, row));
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
  return h('div', { class: 'toggle-row' }, [head, text, why, familyGate(t, row, [box], updaters)]);
}

/**
 * The selected point's own value of a per-knot option (its τ): a slider and a number, and a
 * button that gives the point back to the curve's value. Hidden while no point is selected.
 * @param {T} t @param {Row} row @param {PanelHandlers} on @param {Updater[]} updaters
 */
function knotField(t, row, on, updaters) {
  const id = `ctl-knot-${row.key}`;
  const range = { min: row.min, max: row.max, step: row.step };
  const input = h('input', { id, type: 'range', ...range, 'data-knot': row.key });
  const exact = h('input', { id: `${id}-number`, type: 'number', ...range, class: 'number', 'data-knot-number': row.key });
  const readout = h('output', { for: id, class: 'readout', 'data-readout': `knot.${row.key}` });
  const name = h('span', {});
  const reset = h('button', { type: 'button', 'data-action': `knot.${row.key}.reset`, text: t(`knot.${row.key}.reset`) });
  let index = -1;
  // Set after the box's own input: the next update writes the state back even though the box
  // has the focus (a refused or unreadable value springs back).
  let rewrite = false;
  input.addEventListener('input', () => on.setPointOption(index, row.key, Number(input.value)));
  exact.addEventListener('change', () => {
    rewrite = true;
    // Text the browser cannot read as a number reaches us as '': it is no value, and only the
    // reset button gives the point back to the global τ.
    if (exact.value !== '' && !exact.validity.badInput) on.setPointOption(index, row.key, Number(exact.value));
  });
  reset.addEventListener('click', () => on.setPointOption(index, row.key, undefined));
  // One-click values (c = −1, the corner): each its own undo step.
  const presets = (row.presets ?? []).map((p) => {
    const b = h('button', { type: 'button', 'data-action': `knot.${row.key}.preset`, 'data-value': p.value, text: t(p.label) });
    b.addEventListener('click', () => on.setPointOption(index, row.key, p.value, null));
    return b;
  });
  const field = h('div', { class: 'field knot-field', 'data-knot-field': row.key, hidden: true }, [
    h('label', { for: id }, [name, ' ', readout]),
    h('div', { class: 'row' }, [input, exact]),
    presets.length > 0 ? h('div', { class: 'row' }, [reset, ...presets]) : reset,
    h('div', { class: 'hint', text: t(/** @type {string} */ (row.hint)) }),
    familyGate(t, row, [input, exact, ...presets], updaters),
  ]);
  updaters.push((state) => {
    index = state.selected;
    if (field.hidden !== index < 0) field.hidden = index < 0;
    if (index < 0) return;
    const own = /** @type {number | undefined} */ (/** @type {Record<string, unknown>} */ (state.doc.points[index])[row.key]);
    const value = own ?? /** @type {number} */ (/** @type {Record<string, unknown>} */ (state.doc)[row.key]);
    if (Number(input.value) !== value) input.value = String(value);
    if ((rewrite || exact.ownerDocument.activeElement !== exact) && (exact.value === '' || Number(exact.value) !== value)) {
      exact.value = String(value);
    }
    rewrite = false;
    const text = t(row.label, { point: `p${subscript(index)}` });
    if (name.textContent !== text) {
      name.textContent = text;
      exact.setAttribute('aria-label', t('knot.number', { name: text }));
    }
    readout.textContent = t(own === undefined ? `knot.${row.key}.global` : `knot.${row.key}.own`, {
      value: value.toFixed(row.digits),
    });
    reset.disabled = own === undefined;
  });
  return field;
}

/** @type {Record<Row['kind'], (t: T, row: Row, on: PanelHandlers, updaters: Updater[]) => HTMLElement>} */
const BUILDERS = { slider, select: choice, checkbox: toggle, knot: knotField, position: positionField };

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
    sketchField(t, on),
    h('p', { class: 'hint', text: t('help') }),
  ]);
}

/**
 * The Sketch tool's tolerance, with what the tool does: a number kept as a preference of the
 * interface (not of the work); a value outside [0.05, 100] springs back.
 * @param {T} t @param {PanelHandlers} on
 */
function sketchField(t, on) {
  const input = /** @type {HTMLInputElement} */ (
    h('input', { id: 'ctl-sketch-tolerance', type: 'number', min: 0.05, max: 100, step: 'any', value: on.sketchTolerance() })
  );
  input.addEventListener('change', () => {
    on.setSketchTolerance(Number(input.value));
    input.value = String(on.sketchTolerance());
  });
  return h('div', { class: 'field' }, [
    h('label', { for: 'ctl-sketch-tolerance', text: t('sketch.tolerance') }),
    input,
    h('p', { class: 'hint', text: t('sketch.hint') }),
  ]);
}
