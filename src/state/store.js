import { createCar } from '../car/carState.js';
import { createCarActions } from './carActions.js';
import { createDocActions, createPointActions } from './docActions.js';
import { createHistory } from './history.js';
import { createSelectionActions } from './selectionActions.js';
import { clampSelection, createUiActions, NO_GUIDES } from './uiActions.js';
import { DEFAULT_VIEW } from './document.js';

/**
 * @typedef {import('./document.js').Doc} Doc
 * @typedef {import('./document.js').View} View
 *
 * @typedef {object} State
 * @property {Doc} doc the curve: undoable
 * @property {View} view display settings
 * @property {number} selected index of the selected point the panel shows, −1 for none
 * @property {ReadonlyArray<number>} selection every selected point, ascending (with `selected`)
 * @property {number} hoverSegment segment under the pointer, −1 for none
 * @property {number} hoverU where on that segment, u ∈ [0, 1]; NaN for none
 * @property {ReadonlyArray<import('../view/snap.js').Guide>} guides the alignment guides of a snap
 *   under way (a drag), world units; empty otherwise
 * @property {import('../view/camera.js').Bounds | null} box a selection box being drawn, world units
 * @property {Float64Array | null} stroke a sketch being drawn, [x0, y0, x1, y1, …] world units; null for none
 * @property {import('../car/carState.js').Car} car the car: its motion is not an edit
 *
 * @typedef {{ kind: 'move', index: number } | { kind: 'knot', index: number, key: string }
 *   | { kind: 'doc', via?: 'undo' | 'redo' } | { kind: 'timing' } | { kind: 'view' } | { kind: 'camera' } | { kind: 'ui' } | { kind: 'car' } | { kind: 'carSettings' }} Change
 *   what an action changed: 'move' and 'knot' (one point's own value) let derived data update
 *   locally, 'doc' needs a rebuild, 'timing' changed only how the car moves, 'camera' is the view moving (pan, zoom, fit),
 *   'car' is the car moving, 'carSettings' its speed, size, loop or mode
 */

/** Edits of one kind closer together than this (ms) merge into one undo step. */
export { MERGE_WINDOW } from './history.js';

/** No snap guides, selection box or sketch being drawn. */
const NOTHING_DRAWN = Object.freeze({ guides: NO_GUIDES, box: null, stroke: null });

/**
 * The one owner of the application state. UI code changes it only through the named actions
 * below; each edit of the document goes onto the undo history (one gesture, one step).
 * @param {{ doc: Doc, view?: View, car?: import('../car/carState.js').Car, now?: () => number }} init
 *   `now` is the clock, for tests
 */
export function createStore({ doc, view = DEFAULT_VIEW, car = createCar(), now = () => performance.now() }) {
  /** @type {State} */
  let state = Object.freeze({
    doc,
    view,
    selected: -1,
    selection: NO_SELECTION,
    hoverSegment: -1,
    hoverU: NaN,
    ...NOTHING_DRAWN,
    car,
  });
  /** @type {ReturnType<typeof createHistory<Doc>>} */
  const history = createHistory(now);
  /** @type {Set<(state: State, change: Change) => void>} */
  const listeners = new Set();

  /**
   * @param {Partial<State>} patch a new `selected` without a `selection` selects that point alone
   * @param {Change} change
   */
  function set(patch, change) {
    const selection = /** @type {ReadonlyArray<number>} */ (
      'selection' in patch ? patch.selection : 'selected' in patch ? only(patch.selected ?? -1) : state.selection
    );
    const length = (patch.doc ?? state.doc).points.length;
    // Indices past the end (after an undo removed points) are dropped.
    const kept = selection.every((i) => i < length) ? selection : only(-1);
    // A new document (an edit, an undo) may change the path or the timing under the car: it keeps
    // its place (fraction), and its time where the new timing still puts it there.
    const car =
      patch.doc && patch.doc !== state.doc && !patch.car && state.car.time !== null && !state.car.resync
        ? resync(state.car)
        : patch.car;
    state = Object.freeze({ ...state, ...patch, selection: kept, ...(car ? { car } : {}) });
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
    // A setting or a move keeps the selection; an edit that names its selection (an add, a
    // delete, a paste) sets it.
    const keep = !('selected' in extra) && !('selection' in extra) ? { selection: state.selection } : {};
    set({ doc: next, ...keep, ...extra, selected: clampSelection(extra.selected ?? state.selected, next.points.length) }, change);
  }

  const actions = {
    ...createPointActions({ getState: () => state, edit }),
    ...createDocActions({ getState: () => state, edit }),

    /** Starts a gesture: the edits until endGesture() become one undo step. */
    beginGesture() {
      history.begin(state.doc);
    },

    /** Abandons a gesture: back to its first document, no step left (a second finger: a pinch). */
    cancelGesture() {
      const start = history.cancel();
      if (start !== null && start !== state.doc) set({ doc: start, ...keptSelection(state, start) }, { kind: 'doc' });
    },

    /** @returns {boolean} whether a gesture (a drag) is under way */
    inGesture: history.inGesture,

    /** Ends a gesture; a gesture that changed nothing leaves no step. */
    endGesture() {
      history.end(state.doc);
    },

    ...createUiActions({ getState: () => state, set }),
    ...createSelectionActions({ getState: () => state, edit, set }),
    ...createCarActions(() => state, set),

    undo() {
      actions.endGesture();
      const prev = history.undo(state.doc);
      if (!prev) return false;
      set({ doc: prev, ...keptSelection(state, prev) }, { kind: 'doc', via: 'undo' });
      return true;
    },

    redo() {
      actions.endGesture();
      const next = history.redo(state.doc);
      if (!next) return false;
      set({ doc: next, ...keptSelection(state, next) }, { kind: 'doc', via: 'redo' });
      return true;
    },
  };

  return {
    getState: () => state,
    actions,
    canUndo: () => history.canUndo(state.doc),
    canRedo: history.canRedo,
    /** @returns {Doc | null} the first document of a gesture under way (what a drag changed) */
    gestureStart: history.gestureStart,
    /** @param {(state: State, change: Change) => void} listener @returns {() => void} unsubscribe */
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}

/** @param {import('../car/carState.js').Car} car */
const resync = (car) => Object.freeze({ ...car, resync: true });

/** @type {ReadonlyArray<number>} */
const NO_SELECTION = Object.freeze([]);

/** The selection of one point, or none. @param {number} index @returns {ReadonlyArray<number>} */
const only = (index) => (index >= 0 ? Object.freeze([index]) : NO_SELECTION);

/** @typedef {ReturnType<typeof createStore>} Store */

/**
 * The selection as far as it still exists in another document (after an undo).
 * @param {State} state @param {Doc} doc
 */
function keptSelection(state, doc) {
  const selection = state.selection.filter((i) => i < doc.points.length);
  const selected = clampSelection(state.selected, doc.points.length);
  return { selection, selected: selected >= 0 ? selected : (selection.at(-1) ?? -1) };
}
