import { CURVE_OPTIONS, KNOT_OPTIONS } from '../spline/index.js';
import { VIEW_OPTIONS } from '../state/viewOptions.js';

/**
 * The panel's controls as data, read from the option tables (src/spline/curveOptions.js,
 * src/state/viewOptions.js): one row per control, each with its section and its order there.
 * The panel groups rows by section and sorts them by order; it never places them by index.
 * Adding an option to a table adds its control here by itself.
 *
 * `scope` says what a row edits: 'doc' (an undoable curve setting), 'view' (a display setting)
 * 'knot' (the selected point's own value of a per-knot option) or 'point' (the selected point's
 * position).
 * @typedef {object} ControlRow
 * @property {string} key
 * @property {'doc' | 'view' | 'knot' | 'point'} scope
 * @property {'slider' | 'select' | 'checkbox' | 'knot' | 'position'} kind
 * @property {string} section 'curve', 'show', …
 * @property {number} order
 * @property {string} label i18n key
 * @property {string} [hint] i18n key
 * @property {string} [help] i18n key of a "?" explanation
 * @property {number} [min] @property {number} [max] @property {number} [step] @property {number} [digits]
 * @property {readonly (string | number)[]} [values] a select's values; their names are `<key>.<value>`
 * @property {number} [minPoints] below this many points the control does not act, and says why
 * @property {string} [disabledHint] i18n key of that reason
 * @property {readonly string[]} [families] the curve families it enters (all when absent)
 * @property {readonly { value: number, label: string }[]} [presets] a point's one-click values
 * @property {string} [with] the view setting that must be on for this one to act (its control is disabled otherwise)
 */

/** @type {readonly ControlRow[]} */
export const CONTROLS = Object.freeze([
  ...CURVE_OPTIONS.map((r) =>
    Object.freeze({
      key: r.key,
      scope: /** @type {const} */ ('doc'),
      kind: r.control.kind,
      section: r.control.section,
      order: r.control.order,
      label: r.label,
      hint: r.hint,
      help: r.help,
      min: r.limit?.min,
      max: r.limit?.max,
      step: r.control.step,
      digits: r.control.digits,
      values: r.values,
      minPoints: r.control.minPoints,
      disabledHint: r.control.disabledHint,
      families: r.families,
    }),
  ),
  // Right after the option it overrides: the selected point's own value.
  ...KNOT_OPTIONS.map((r) =>
    Object.freeze({
      key: r.key,
      scope: /** @type {const} */ ('knot'),
      kind: /** @type {const} */ ('knot'),
      section: r.control.section,
      order: r.control.order + 5,
      label: `knot.${r.key}.label`,
      hint: `knot.${r.key}.hint`,
      min: r.limit?.min,
      max: r.limit?.max,
      step: r.control.step,
      digits: r.control.digits,
      families: r.families,
      presets: r.presets,
    }),
  ),
  // The selected point's x and y, just before its own values.
  Object.freeze({
    key: 'position',
    scope: /** @type {const} */ ('point'),
    kind: /** @type {const} */ ('position'),
    section: 'curve',
    order: Math.min(...KNOT_OPTIONS.map((r) => r.control.order)) + 4,
    label: 'point.position',
  }),
  ...VIEW_OPTIONS.map((r) =>
    Object.freeze({
      key: r.key,
      scope: /** @type {const} */ ('view'),
      kind: r.control.kind,
      section: r.control.section,
      order: r.control.order,
      label: r.label,
      help: r.help,
      values: r.values,
      families: r.families,
      with: r.control.with,
    }),
  ),
]);

/**
 * The rows of one section, in their order.
 * @param {string} section
 * @returns {ControlRow[]}
 */
export function controlsOf(section) {
  return CONTROLS.filter((r) => r.section === section).sort((a, b) => a.order - b.order);
}
