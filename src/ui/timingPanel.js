import { labSamplesPerFrame } from '../car/labStepping.js';
import { subscript } from '../render/drawGuides.js';
import { KNOT_SPEED, TIMING_SETTING, TIMING_SETTINGS } from '../state/timingSettings.js';
import { h, setText } from './dom.js';
import { createEasingPicker } from './easingPicker.js';

/**
 * @typedef {object} TimingHandlers
 * @property {(patch: Record<string, unknown>, merge?: boolean) => void} setTiming one undoable edit,
 *   validated; merge false for a step of its own (a choice, a typed value), true for a drag
 * @property {(index: number, speed: number | undefined, merge?: boolean) => void} setKnotSpeed a
 *   point's own speed (px/s), or undefined to give it the timing's; merge false for a typed value
 */

/**
 * The Timing part of the car panel, built from the settings table (timingSettings.js): the
 * kind, then the settings that kind uses, with their units — the speed as a slider (it is the
 * lab's N in lab mode), the eased duration and easing (with a curve to drag), the selected
 * point's own speed under 'keys', the four limits as numbers. A typed value applies on Enter or
 * when the field is left, as an undo step of its own; a refused one (text that is no number
 * too) is said and springs back. This runs every frame while the car drives: the DOM is
 * written only where something changed.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {TimingHandlers} on
 */
export function createTimingPanel(t, on) {
  /** @type {((state: import('../state/store.js').State, lab: boolean) => void)[]} */
  const updaters = [];
  const kind = h(
    'select',
    { id: 'timing-kind' },
    (TIMING_SETTING.kind.values ?? []).map((k) => h('option', { value: k, text: t(`timing.kind.${k}`) })),
  );
  kind.addEventListener('change', () => on.setTiming({ kind: kind.value }, false));
  const kindField = h('div', { class: 'field', 'data-timing': 'kind' }, [
    h('label', { for: 'timing-kind', text: t(TIMING_SETTING.kind.label) }),
    kind,
  ]);
  updaters.push((state, lab) => {
    if (kind.value !== state.doc.timing.kind) kind.value = state.doc.timing.kind;
    kindField.hidden = lab;
  });
  const fields = TIMING_SETTINGS.filter((r) => r.key !== 'kind').map((row) => {
    const build = row.key === 'speed' ? speedField : row.type === 'easing' ? easingField : numberField;
    const field = build(t, row, on, updaters);
    updaters.push((state, lab) => {
      const shown =
        row.key === 'speed'
          ? lab || row.kinds.includes(state.doc.timing.kind)
          : !lab && row.kinds.includes(state.doc.timing.kind);
      if (field.hidden === shown) field.hidden = !shown;
    });
    return field;
  });
  const knot = knotSpeedField(t, on, updaters);
  const element = h('div', { class: 'timing', role: 'group', 'aria-label': t('timing.group') }, [
    h('h3', { text: t('timing.group') }),
    kindField,
    ...fields,
    knot,
  ]);
  return {
    element,
    /** @param {import('../state/store.js').State} state @param {boolean} lab the lab's stepping is on */
    update(state, lab) {
      for (const u of updaters) u(state, lab);
    },
  };
}

/** @typedef {import('../state/timingSettings.js').TimingRow} Row */
/** @typedef {(state: import('../state/store.js').State, lab: boolean) => void} Updater */
/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * The speed slider: px/s of the constant timing (and of the points without their own under
 * 'keys'); in lab mode the same slider sets the lab's N samples per frame, N = ⌈speed / 100⌉.
 * @param {T} t @param {Row} row @param {TimingHandlers} on @param {Updater[]} updaters
 */
function speedField(t, row, on, updaters) {
  const input = h('input', { id: 'car-speed', type: 'range', min: row.min, max: row.max, step: row.step });
  input.addEventListener('input', () => on.setTiming({ speed: Number(input.value) }));
  const out = h('output', { for: 'car-speed', class: 'readout' });
  const label = h('span', { 'data-speed-label': '' });
  const labHint = h('div', { class: 'hint', hidden: true, text: t('car.speed.labHint') });
  updaters.push((state, lab) => {
    const { speed, kind } = state.doc.timing;
    const text = t(lab ? 'car.speed.lab' : kind === 'keys' ? 'timing.speed.keys' : 'car.speed');
    setText(label, text);
    if (labHint.hidden === lab) labHint.hidden = !lab;
    if (Number(input.value) !== speed) input.value = String(speed);
    const shown = lab ? String(labSamplesPerFrame(speed)) : String(speed);
    if (setText(out, shown)) input.setAttribute('aria-valuetext', lab ? `N = ${shown}` : `${shown} ${t('unit.speed')}`);
  });
  return h('div', { class: 'field', 'data-timing': row.key }, [
    h('label', { for: 'car-speed' }, [label, ' ', out]),
    input,
    labHint,
  ]);
}

/**
 * A number with its unit, applied on Enter or when left.
 * @param {T} t @param {Row} row @param {TimingHandlers} on @param {Updater[]} updaters
 */
function numberField(t, row, on, updaters) {
  const id = `timing-${row.key}`;
  const input = h('input', { id, type: 'number', min: row.min, max: row.max, step: row.step, class: 'number' });
  let rewrite = false;
  input.addEventListener('change', () => {
    rewrite = true;
    // Text that is no number reaches us as '': sent as NaN, it is refused with a message, and
    // the frame the refusal asks for writes the value back.
    on.setTiming({ [row.key]: input.value === '' || input.validity.badInput ? NaN : Number(input.value) }, false);
  });
  updaters.push((state) => {
    const value = /** @type {number} */ (/** @type {Record<string, unknown>} */ (state.doc.timing)[row.key]);
    if ((rewrite || input.ownerDocument.activeElement !== input) && Number(input.value) !== value) input.value = String(value);
    if (rewrite && input.value === '') input.value = String(value);
    rewrite = false;
  });
  const unit = row.unit ? ` (${t(row.unit)})` : '';
  return h('div', { class: 'field', 'data-timing': row.key }, [h('label', { for: id, text: `${t(row.label)}${unit}` }), input]);
}

/**
 * The easing: a named one from a list, or any CSS easing typed, and its curve to see and drag.
 * @param {T} t @param {Row} row @param {TimingHandlers} on @param {Updater[]} updaters
 */
function easingField(t, row, on, updaters) {
  const picker = createEasingPicker(t, (easing, dragging) => on.setTiming({ easing }, dragging));
  const text = h('input', { id: 'timing-easing', type: 'text', spellcheck: 'false', autocomplete: 'off', class: 'easing-text' });
  let rewrite = false;
  text.addEventListener('change', () => {
    rewrite = true;
    on.setTiming({ easing: text.value }, false);
  });
  updaters.push((state) => {
    const { easing } = state.doc.timing;
    if ((rewrite || text.ownerDocument.activeElement !== text) && text.value !== easing) text.value = easing;
    rewrite = false;
    picker.update(easing);
  });
  return h('div', { class: 'field', 'data-timing': row.key }, [
    h('label', { for: 'timing-easing', text: t(row.label) }),
    picker.element,
    text,
  ]);
}

/**
 * The selected point's own speed under 'keys': a slider and a number, and a button that gives
 * the point the timing's speed again. Without a selection it says how to get one.
 * @param {T} t @param {TimingHandlers} on @param {Updater[]} updaters
 */
function knotSpeedField(t, on, updaters) {
  const { min, max } = /** @type {{ min: number, max: number }} */ (KNOT_SPEED.limit);
  const range = { min, max, step: KNOT_SPEED.control.step };
  const input = h('input', { id: 'timing-knot-speed', type: 'range', ...range });
  const exact = h('input', { id: 'timing-knot-speed-number', type: 'number', ...range, class: 'number' });
  const name = h('span', {});
  const readout = h('output', { for: 'timing-knot-speed', class: 'readout' });
  const reset = h('button', { type: 'button', 'data-action': 'knot.speed.reset', text: t('timing.knotSpeed.reset') });
  const none = h('div', { class: 'hint', text: t('timing.knotSpeed.none') });
  let index = -1;
  let rewrite = false;
  input.addEventListener('input', () => on.setKnotSpeed(index, Number(input.value)));
  exact.addEventListener('change', () => {
    rewrite = true;
    on.setKnotSpeed(index, exact.value === '' || exact.validity.badInput ? NaN : Number(exact.value), false);
  });
  reset.addEventListener('click', () => on.setKnotSpeed(index, undefined));
  const own = h('div', {}, [
    h('label', { for: 'timing-knot-speed' }, [name, ' ', readout]),
    h('div', { class: 'row' }, [input, exact]),
    reset,
  ]);
  const field = h('div', { class: 'field knot-field', 'data-timing': 'knotSpeed' }, [own, none]);
  updaters.push((state, lab) => {
    const shown = !lab && state.doc.timing.kind === 'keys';
    if (field.hidden === shown) field.hidden = !shown;
    index = state.selected;
    if (own.hidden !== index < 0) own.hidden = index < 0;
    if (none.hidden !== index >= 0) none.hidden = index >= 0;
    if (!shown || index < 0) return;
    const mine = state.doc.points[index]?.speed;
    const value = mine ?? state.doc.timing.speed;
    if (Number(input.value) !== value) input.value = String(value);
    if ((rewrite || exact.ownerDocument.activeElement !== exact) && (exact.value === '' || Number(exact.value) !== value)) {
      exact.value = String(value);
    }
    rewrite = false;
    const text = t('timing.knotSpeed.label', { point: `p${subscript(index)}` });
    if (name.textContent !== text) {
      name.textContent = text;
      exact.setAttribute('aria-label', t('knot.number', { name: text }));
    }
    setText(readout, t(mine === undefined ? 'timing.knotSpeed.global' : 'timing.knotSpeed.own', { value }));
    if (reset.disabled !== (mine === undefined)) reset.disabled = mine === undefined;
  });
  return field;
}
