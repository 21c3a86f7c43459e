import { LIMITS } from '../state/limits.js';

/**
 * The control panel as data: one row per control. Adding a control is adding a row.
 * `scope` says which part of the state it edits: 'doc' (undoable curve settings) or 'view'.
 */
export const SLIDERS = Object.freeze([
  { key: 'tension', scope: 'doc', min: LIMITS.tension.min, max: LIMITS.tension.max, step: 0.01, digits: 2, hint: 'tension.hint' },
  { key: 'grain', scope: 'doc', min: LIMITS.grain.min, max: LIMITS.grain.max, step: 1, digits: 0 },
]);

export const CHOICES = Object.freeze([
  { key: 'ends', scope: 'doc', options: ['duplicate', 'reflect'] },
  { key: 'alpha', scope: 'doc', options: [0, 0.5, 1] },
  { key: 'drawMode', scope: 'view', options: ['exact', 'polyline'] },
]);

export const TOGGLES = Object.freeze([
  { key: 'closed', scope: 'doc', label: 'closed.label' },
  { key: 'showSamples', scope: 'view', label: 'show.samples' },
  { key: 'showPolygon', scope: 'view', label: 'show.polygon' },
  { key: 'showTangents', scope: 'view', label: 'show.tangents' },
  { key: 'showHandles', scope: 'view', label: 'show.handles' },
  { key: 'showPhantoms', scope: 'view', label: 'show.phantoms' },
  { key: 'compare', scope: 'view', label: 'show.compare' },
  { key: 'showCar', scope: 'view', label: 'show.car' },
]);
