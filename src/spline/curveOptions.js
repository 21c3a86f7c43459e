/**
 * Every curve option, one row each: the one table that DEFAULTS, option validation
 * (resolveOptions), document validation, the share link, derive's change detection and the
 * panel's controls all read. Adding an option is a row here plus its label (and hint) in
 * src/ui/i18n.js, in both languages.
 *
 * Two ranges per numeric row, on purpose: `core` is what the mathematics accepts (the library
 * takes τ = 2 and draws what it means), `limit` is what the editor and its files accept. A
 * point's own value is checked against `limit` everywhere, the core included: it is an editing
 * feature, and per point only [0, 1] has a meaning a user can read.
 *
 * @typedef {object} CurveOptionRow
 * @property {string} key the option's name, in options objects, documents and files
 * @property {'number' | 'integer' | 'boolean' | 'enum'} type
 * @property {string | number | boolean} default
 * @property {{ min: number, max: number }} [core] numbers the core accepts (finite, inclusive)
 * @property {string} [coreNote] said after the range in the core's message
 * @property {{ min: number, max: number }} [limit] numbers the editor and its files accept
 * @property {readonly (string | number)[]} [values] allowed values (enum; or the editor's
 *   choices of a number, such as α's three named parametrizations)
 * @property {Readonly<Record<string, string>>} [valueNotes] English names of values, for messages
 * @property {boolean} [perKnot] a point may carry its own value, which replaces this one there
 * @property {string} [symbol] its letter on the canvas beside a point's own value ('τ', 'c', 'b')
 * @property {readonly { value: number, label: string }[]} [presets] one-click values for a point's
 *   own (c = −1, the corner), each a button beside its slider with its label's i18n key
 * @property {readonly string[]} [families] the curve families it enters (all when absent): under
 *   another, the panel shows it disabled and says so
 * @property {string} label i18n key of the control's label
 * @property {string} [hint] i18n key of a hint under the control
 * @property {string} [help] i18n key of a "?" explanation
 * @property {string} share key in the share link's compact form
 * @property {Readonly<Record<string, string>>} [shareCodes] enum value → short code in links
 * @property {{ kind: 'slider' | 'select' | 'checkbox', section: string, order: number, step?: number,
 *   digits?: number, minPoints?: number, disabledHint?: string }} control
 */

/** @param {CurveOptionRow} row */
const row = (row) => Object.freeze(row);

/** @type {readonly CurveOptionRow[]} */
export const CURVE_OPTIONS = Object.freeze([
  row({
    // The family: how tangents or coefficients are formed (see curveFamilies.js). First in its
    // section: it decides which of the controls below apply.
    key: 'curve',
    type: 'enum',
    default: 'cardinal',
    values: ['cardinal', 'kochanek-bartels', 'b-spline', 'natural'],
    label: 'curve.label',
    help: 'explain.curve',
    share: 'f',
    control: { kind: 'select', section: 'curve', order: 5 },
  }),
  row({
    // τ: 0 is Catmull-Rom, 1 gives straight chords (see cardinalMatrix).
    key: 'tension',
    symbol: 'τ',
    type: 'number',
    default: 0.5,
    core: { min: -Infinity, max: Infinity },
    limit: { min: 0, max: 1 },
    perKnot: true,
    families: ['cardinal', 'kochanek-bartels'],
    label: 'tension.label',
    hint: 'tension.hint',
    share: 't',
    control: { kind: 'slider', section: 'curve', order: 10, step: 0.01, digits: 2 },
  }),
  row({
    // Kochanek–Bartels' c: 0 smooth, −1 a corner (each tangent along its own chord), 1 bulging.
    key: 'continuity',
    symbol: 'c',
    type: 'number',
    default: 0,
    core: { min: -1, max: 1 },
    limit: { min: -1, max: 1 },
    perKnot: true,
    presets: [{ value: -1, label: 'knot.corner' }],
    families: ['kochanek-bartels'],
    label: 'continuity.label',
    hint: 'continuity.hint',
    share: 'cn',
    control: { kind: 'slider', section: 'curve', order: 11, step: 0.01, digits: 2 },
  }),
  row({
    // Kochanek–Bartels' b: the tangents lean towards the chord before the knot (b > 0) or after it.
    key: 'bias',
    symbol: 'b',
    type: 'number',
    default: 0,
    core: { min: -1, max: 1 },
    limit: { min: -1, max: 1 },
    perKnot: true,
    families: ['kochanek-bartels'],
    label: 'bias.label',
    hint: 'bias.hint',
    share: 'bs',
    control: { kind: 'slider', section: 'curve', order: 12, step: 0.01, digits: 2 },
  }),
  row({
    // Samples per segment.
    key: 'grain',
    type: 'integer',
    default: 20,
    core: { min: 1, max: Infinity },
    limit: { min: 1, max: 100 },
    label: 'grain.label',
    help: 'explain.grain',
    share: 'g',
    control: { kind: 'slider', section: 'curve', order: 20, step: 1, digits: 0 },
  }),
  row({
    // A closed curve needs at least 3 points; with fewer it behaves as open, and the box says why.
    key: 'closed',
    type: 'boolean',
    default: false,
    label: 'closed.label',
    share: 'c',
    control: { kind: 'checkbox', section: 'curve', order: 30, minPoints: 3, disabledHint: 'closed.needs' },
  }),
  row({
    // The phantom end points: the lab's p₋₁ = p₀, pₙ = pₙ₋₁, or reflected as three.js does.
    key: 'ends',
    type: 'enum',
    default: 'duplicate',
    values: ['duplicate', 'reflect'],
    families: ['cardinal', 'kochanek-bartels', 'b-spline'],
    label: 'ends.label',
    help: 'explain.ends',
    share: 'e',
    shareCodes: { duplicate: 'd', reflect: 'r' },
    control: { kind: 'select', section: 'curve', order: 40 },
  }),
  row({
    // α: 0 uniform (the lab's), 0.5 centripetal, 1 chordal; the core takes any α in [0, 1].
    key: 'alpha',
    type: 'number',
    default: 0,
    core: { min: 0, max: 1 },
    coreNote: '0 uniform, 0.5 centripetal, 1 chordal',
    values: [0, 0.5, 1],
    valueNotes: { 0: 'uniform', 0.5: 'centripetal', 1: 'chordal' },
    families: ['cardinal'],
    label: 'alpha.label',
    help: 'explain.alpha',
    share: 'a',
    control: { kind: 'select', section: 'curve', order: 50 },
  }),
]);

/** The rows by key. @type {Readonly<Record<string, CurveOptionRow>>} */
export const CURVE_OPTION = Object.freeze(Object.fromEntries(CURVE_OPTIONS.map((r) => [r.key, r])));

/** The rows a point may override, in table order. */
export const KNOT_OPTIONS = Object.freeze(CURVE_OPTIONS.filter((r) => r.perKnot));
