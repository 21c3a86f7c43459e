import { LIMITS } from '../state/limits.js';

/**
 * The control panel as data: one row per control. Adding a control is adding a row.
 * `scope` says which part of the state it edits: 'doc' (undoable curve settings) or 'view';
 * `help` names a short explanation (a "?" beside the label) for a term a student meets here.
 * @typedef {{ key: string, scope: 'doc' | 'view', min: number, max: number, step: number, digits: number,
 *   hint?: string, help?: string }} SliderRow
 * @typedef {{ key: string, scope: 'doc' | 'view', options: readonly (string | number)[], help?: string }} ChoiceRow
 * @typedef {{ key: string, scope: 'doc' | 'view', label: string, help?: string, minPoints?: number,
 *   disabledHint?: string }} ToggleRow
 */

/** @type {readonly SliderRow[]} */
export const SLIDERS = Object.freeze([
  { key: 'tension', scope: 'doc', min: LIMITS.tension.min, max: LIMITS.tension.max, step: 0.01, digits: 2, hint: 'tension.hint' },
  { key: 'grain', scope: 'doc', min: LIMITS.grain.min, max: LIMITS.grain.max, step: 1, digits: 0, help: 'explain.grain' },
]);

/** @type {readonly ChoiceRow[]} */
export const CHOICES = Object.freeze([
  { key: 'ends', scope: 'doc', options: ['duplicate', 'reflect'], help: 'explain.ends' },
  { key: 'alpha', scope: 'doc', options: [0, 0.5, 1], help: 'explain.alpha' },
  { key: 'drawMode', scope: 'view', options: ['exact', 'polyline'], help: 'explain.drawMode' },
]);

/** @type {readonly ToggleRow[]} */
export const TOGGLES = Object.freeze([
  // A closed curve needs three points: below that the curve stays open, and the box says why.
  { key: 'closed', scope: 'doc', label: 'closed.label', minPoints: 3, disabledHint: 'closed.needs' },
  { key: 'showSamples', scope: 'view', label: 'show.samples' },
  { key: 'showPolygon', scope: 'view', label: 'show.polygon' },
  { key: 'showTangents', scope: 'view', label: 'show.tangents' },
  { key: 'showHandles', scope: 'view', label: 'show.handles', help: 'explain.bezier' },
  { key: 'showPhantoms', scope: 'view', label: 'show.phantoms', help: 'explain.phantoms' },
  { key: 'compare', scope: 'view', label: 'show.compare' },
  { key: 'showCar', scope: 'view', label: 'show.car' },
  { key: 'showNumbers', scope: 'view', label: 'show.numbers' },
]);
