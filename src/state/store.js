import { createCar } from '../car/carState.js';
import { createCarActions } from './carActions.js';
import { createDocActions, createPointActions } from './docActions.js';
import { createHistory } from './history.js';
import { DEFAULT_VIEW } from './document.js';

/**
 * @typedef {import('./document.js').Doc} Doc
 * @typedef {import('./document.js').View} View
 *
 * @typedef {object} State
 * @property {Doc} doc the curve: undoable
 * @property {View} view display settings
 * @property {number} selected index of the selected point, −1 for none
 * @property {number} hoverSegment segment under the pointer, −1 for none
 * @property {ReadonlyArray<import('../view/snap.js').Guide>} guides the alignment guides of a snap
 *   under way (a drag), world units; empty otherwise
 * @property {import('../car/carState.js').Car} car the car: its motion is not an edit
 *
 * @typedef {{ kind: 'move', index: number } | { kind: 'knot', index: number, key: string }
 *   | { kind: 'doc', via?: 'undo' | 'redo' } | { kind: 'view' } | { kind: 'camera' } | { kind: 'ui' } | { kind: 'car' } | { kind: 'carSettings' }} Change
 *   what an action changed: 'move' and 'knot' (one point's own value) let derived data update
 *   locally, 'doc' needs a rebuild, 'camera' is the view moving (pan, zoom, fit),
 *   'car' is the car moving, 'carSettings' its speed, size, loop or mode
 */

/** Edits of one kind closer together than this (ms) merge into one undo step. */
export { MERGE_WINDOW } from './history.js';

/**
 * The one owner of the application state. UI code changes it only through the named actions
 * below; each edit of the document goes onto the undo history (one gesture, one step).
 * @param {{ doc: Doc, view?: View, car?: import('../car/carState.js').Car, now?: () => number }} init
 *   `now` is the clock, for tests
 */
export function createStore({ doc, view = DEFAULT_VIEW, car = createCar(), now = () => performance.now() }) {
  /** @type {State} */
  let state = Object.freeze({ doc, view, selected: -1, hoverSegment: -1, guides: NO_GUIDES, car });
  /** @type {ReturnType<typeof createHistory<Doc>>} */
  const history = createHistory(now);
  /** @type {Set<(state: State, change: Change) => void>} */
  const listeners = new Set();

  /** @param {Partial<State>} patch @param {Change} change */
  function set(patch, change) {
    state = Object.freeze({ ...state, ...patch });
    for (const listener of listeners) listener(state, change);
  }

  /**
   * Applies a new document as an edit.
   * @param {Doc} next @param {Change} change @param {string} [mergeKey] merge with the previous
   *   edit of the same key within MERGE_WINDOW (slider drags, nudges)
   * @param {Partial<State>} [extra]
   */
  function edit(next, change, mergeKey, extra = {}) {
    if (next === state.doc) return;
    history.record(state.doc, mergeKey);
    set({ doc: next, ...extra, selected: clampSelection(extra.selected ?? state.selected, next.points.length) }, change);
  }

  const actions = {
    ...createPointActions({ getState: () => state, edit }),
    ...createDocActions({ getState: () => state, edit }),

    /** Starts a gesture: the edits until endGesture() become one undo step. */
    beginGesture() {
      history.begin(state.doc);
    },

    /**
     * Abandons a gesture: the document goes back to what it was when the gesture began, and no
     * step is left (a second finger turning a touch into a pinch).
     */
    cancelGesture() {
      const start = history.cancel();
      if (start !== null && start !== state.doc)
        set({ doc: start, selected: clampSelection(state.selected, start.points.length) }, { kind: 'doc' });
    },

    /** @returns {boolean} whether a gesture (a drag) is under way */
    inGesture: history.inGesture,

    /** Ends a gesture; a gesture that changed nothing leaves no step. */
    endGesture() {
      history.end(state.doc);
    },

    /** @param {number} index −1 to deselect */
    select(index) {
      const i = clampSelection(index, state.doc.points.length);
      if (i !== state.selected) set({ selected: i }, { kind: 'ui' });
    },

    /** @param {number} segment −1 for none */
    hover(segment) {
      if (segment !== state.hoverSegment) set({ hoverSegment: segment }, { kind: 'ui' });
    },

    /** Shows a snap's guides (none: []). @param {ReadonlyArray<import('../view/snap.js').Guide>} guides */
    showGuides(guides) {
      if (guides.length === 0 && state.guides.length === 0) return;
      set({ guides: guides.length === 0 ? NO_GUIDES : Object.freeze([...guides]) }, { kind: 'ui' });
    },

    /** @param {Partial<View>} patch */
    setView(patch) {
      set({ view: Object.freeze({ ...state.view, ...patch }) }, { kind: 'view' });
    },

    /**
     * Moves the view: a pan, a zoom or a fit. Not an edit (no undo step), but saved with the work.
     * @param {Readonly<import('../view/camera.js').Camera> | null} camera checked by the caller
     */
    setCamera(camera) {
      const now = state.view.camera;
      if (camera === now || (camera && now && camera.x === now.x && camera.y === now.y && camera.zoom === now.zoom)) return;
      set({ view: Object.freeze({ ...state.view, camera: camera && Object.freeze({ ...camera }) }) }, { kind: 'camera' });
    },

    ...createCarActions(() => state, set),

    undo() {
      actions.endGesture();
      const prev = history.undo(state.doc);
      if (!prev) return false;
      set({ doc: prev, selected: clampSelection(state.selected, prev.points.length) }, { kind: 'doc', via: 'undo' });
      return true;
    },

    redo() {
      actions.endGesture();
      const next = history.redo(state.doc);
      if (!next) return false;
      set({ doc: next, selected: clampSelection(state.selected, next.points.length) }, { kind: 'doc', via: 'redo' });
      return true;
    },
  };

  return {
    getState: () => state,
    actions,
    canUndo: () => history.canUndo(state.doc),
    canRedo: history.canRedo,
    /** @param {(state: State, change: Change) => void} listener @returns {() => void} unsubscribe */
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}

/** @type {ReadonlyArray<import('../view/snap.js').Guide>} */
const NO_GUIDES = Object.freeze([]);

/** @param {number} index @param {number} length */
function clampSelection(index, length) {
  return Number.isInteger(index) && index >= 0 && index < length ? index : -1;
}

/** @typedef {ReturnType<typeof createStore>} Store */
