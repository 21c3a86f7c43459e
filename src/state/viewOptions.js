/**
 * Every display setting, one row each: the one table that DEFAULT_VIEW, validateView and the
 * panel's "Show" controls read. Display settings are saved with the work but are not edits
 * (no undo step). Adding one is a row here, its label in src/ui/i18n.js in both languages, and
 * whatever draws it (an overlay: a file in src/render/ and a line in render.js).
 *
 * @typedef {object} ViewOptionRow
 * @property {string} key
 * @property {'boolean' | 'enum'} type
 * @property {boolean | string | number} default
 * @property {readonly (string | number)[]} [values] for 'enum'
 * @property {string} label i18n key
 * @property {string} [help] i18n key of a "?" explanation
 * @property {{ kind: 'select' | 'checkbox', section: string, order: number, with?: string }} control
 *   `with`: the boolean view setting this one qualifies (the comb's scale, the ticks' Δt): its
 *   control is disabled while that one is off, since it changes nothing then
 * @property {readonly string[]} [families] the curve families it shows anything for (all when absent)
 */

/** @param {ViewOptionRow} row */
const row = (row) => Object.freeze(row);

/** @type {readonly ViewOptionRow[]} */
export const VIEW_OPTIONS = Object.freeze([
  // The interpolated sample points: the lab's "show points".
  row({
    key: 'showSamples',
    type: 'boolean',
    default: false,
    label: 'show.samples',
    control: { kind: 'checkbox', section: 'show', order: 10 },
  }),
  row({
    key: 'showPolygon',
    type: 'boolean',
    default: true,
    label: 'show.polygon',
    control: { kind: 'checkbox', section: 'show', order: 20 },
  }),
  // Tangent vectors at the control points.
  row({
    key: 'showTangents',
    type: 'boolean',
    default: false,
    label: 'show.tangents',
    control: { kind: 'checkbox', section: 'show', order: 30 },
  }),
  row({
    key: 'showHandles',
    type: 'boolean',
    default: false,
    label: 'show.handles',
    help: 'explain.bezier',
    control: { kind: 'checkbox', section: 'show', order: 40 },
  }),
  row({
    key: 'showPhantoms',
    type: 'boolean',
    default: false,
    families: ['cardinal', 'kochanek-bartels', 'b-spline'],
    label: 'show.phantoms',
    help: 'explain.phantoms',
    control: { kind: 'checkbox', section: 'show', order: 50 },
  }),
  // The exact Bézier form, or the polyline through the samples as the lab drew it.
  row({
    key: 'drawMode',
    type: 'enum',
    default: 'exact',
    values: ['exact', 'polyline'],
    label: 'drawMode.label',
    help: 'explain.drawMode',
    control: { kind: 'select', section: 'show', order: 0 },
  }),
  // Ghost curves for τ = 0, 0.25, 0.5, 0.75, 1.
  row({
    key: 'compare',
    type: 'boolean',
    default: false,
    families: ['cardinal', 'kochanek-bartels'],
    label: 'show.compare',
    control: { kind: 'checkbox', section: 'show', order: 60 },
  }),
  // Ghost curves of the other families on the same points, and while a point is dragged the
  // segments whose shape changed, counted (since version 6).
  row({
    key: 'compareFamilies',
    type: 'boolean',
    default: false,
    label: 'show.compareFamilies',
    help: 'explain.compareFamilies',
    control: { kind: 'checkbox', section: 'show', order: 62 },
  }),
  // The curvature comb (normals scaled by κ, the tips joined), the κ(s) plot and the joints
  // where the direction jumps (since version 6).
  row({
    key: 'showComb',
    type: 'boolean',
    default: false,
    label: 'show.comb',
    help: 'explain.comb',
    control: { kind: 'checkbox', section: 'show', order: 64 },
  }),
  // A tooth's length in px per unit of κ (1/px): κ = 0.01 is 20 px at the default 2000.
  row({
    key: 'combScale',
    type: 'enum',
    default: 2000,
    values: [500, 1000, 2000, 5000, 10000],
    label: 'combScale.label',
    control: { kind: 'select', section: 'show', order: 65, with: 'showComb' },
  }),
  // Ticks at equal steps of u beside ticks at equal arc length, and the |P′(u)| plot (since version 6).
  row({
    key: 'showParam',
    type: 'boolean',
    default: false,
    label: 'show.param',
    help: 'explain.param',
    control: { kind: 'checkbox', section: 'show', order: 66 },
  }),
  row({
    key: 'showCar',
    type: 'boolean',
    default: true,
    label: 'show.car',
    control: { kind: 'checkbox', section: 'show', order: 70 },
  }),
  // Where the car is every Δt of a pass: ticks across the path (since version 5).
  row({
    key: 'showTimeTicks',
    type: 'boolean',
    default: false,
    label: 'show.timeTicks',
    help: 'explain.timeTicks',
    control: { kind: 'checkbox', section: 'show', order: 72 },
  }),
  row({
    key: 'tickStep',
    type: 'enum',
    default: 0.1,
    values: [0.05, 0.1, 0.25, 0.5, 1],
    label: 'tickStep.label',
    control: { kind: 'select', section: 'show', order: 73, with: 'showTimeTicks' },
  }),
  // The path coloured by the timing's speed, with a legend (since version 5).
  row({
    key: 'showSpeed',
    type: 'boolean',
    default: false,
    label: 'show.speed',
    control: { kind: 'checkbox', section: 'show', order: 74 },
  }),
  // The control points' names p₀ … pₙ₋₁.
  row({
    key: 'showNumbers',
    type: 'boolean',
    default: false,
    label: 'show.numbers',
    control: { kind: 'checkbox', section: 'show', order: 80 },
  }),
  // A grid in world units with rulers (since version 4).
  row({
    key: 'showGrid',
    type: 'boolean',
    default: false,
    label: 'show.grid',
    control: { kind: 'checkbox', section: 'show', order: 90 },
  }),
  // Snapping while adding and dragging: to the grid (when shown), 15° from the previous point,
  // other points' x and y (since version 4). Ctrl or Cmd held suspends it.
  row({
    key: 'snap',
    type: 'boolean',
    default: false,
    label: 'show.snap',
    help: 'explain.snap',
    control: { kind: 'checkbox', section: 'show', order: 95 },
  }),
]);
