import { createCar, validateCarSettings } from '../car/carState.js';
import { CURVE_OPTION } from '../spline/index.js';
import { DEFAULT_VIEW, validateDoc } from './document.js';
import { LIMITS } from './limits.js';
import { UserError, valueOf } from './userError.js';

/**
 * @typedef {import('./document.js').Doc} Doc
 * @typedef {import('./document.js').View} View
 *
 * @typedef {object} State
 * @property {Doc} doc the curve: undoable
 * @property {View} view display settings
 * @property {number} selected index of the selected point, −1 for none
 * @property {number} hoverSegment segment under the pointer, −1 for none
 * @property {import('../car/carState.js').Car} car the car: its motion is not an edit
 *
 * @typedef {{ kind: 'move', index: number } | { kind: 'knot', index: number, key: string }
 *   | { kind: 'doc', via?: 'undo' | 'redo' } | { kind: 'view' } | { kind: 'ui' } | { kind: 'car' } | { kind: 'carSettings' }} Change
 *   what an action changed: 'move' and 'knot' (one point's own value) let derived data update
 *   locally, 'doc' needs a rebuild,
 *   'car' is the car moving, 'carSettings' its speed, size, loop or mode
 */

/** Edits of one kind closer together than this (ms) merge into one undo step. */
export const MERGE_WINDOW = 1000;

/**
 * The one owner of the application state. UI code changes it only through the named actions
 * below; each edit of the document goes onto the undo history (one gesture, one step).
 * @param {{ doc: Doc, view?: View, car?: import('../car/carState.js').Car, now?: () => number }} init
 *   `now` is the clock, for tests
 */
export function createStore({ doc, view = DEFAULT_VIEW, car = createCar(), now = () => performance.now() }) {
  /** @type {State} */
  let state = Object.freeze({ doc, view, selected: -1, hoverSegment: -1, car });
  /** @type {Doc[]} */
  const past = [];
  /** @type {Doc[]} */
  const future = [];
  /** @type {Doc | null} the document when the current gesture began */
  let gestureStart = null;
  /** @type {{ key: string, time: number } | null} */
  let lastMerge = null;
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
    if (gestureStart === null) {
      const t = now();
      const merging =
        mergeKey !== undefined && lastMerge?.key === mergeKey && t - lastMerge.time <= MERGE_WINDOW && past.length > 0;
      if (!merging) past.push(state.doc);
      future.length = 0;
      lastMerge = mergeKey === undefined ? null : { key: mergeKey, time: t };
    }
    set({ doc: next, ...extra, selected: clampSelection(extra.selected ?? state.selected, next.points.length) }, change);
  }

  /** @param {Partial<Doc>} patch */
  const withDoc = (patch) =>
    Object.freeze({ ...state.doc, ...patch, ...(patch.points ? { points: Object.freeze(patch.points) } : {}) });

  /** @param {number} index */
  function checkIndex(index, length = state.doc.points.length) {
    if (!Number.isInteger(index) || index < 0 || index >= length) {
      throw new UserError(
        'point.badIndex',
        { max: length - 1, index: valueOf(index) },
        `point index must be an integer in [0, ${length - 1}], got ${index}`,
      );
    }
  }

  /** @param {number} x @param {number} y */
  function point(x, y) {
    for (const [name, v] of [
      ['x', x],
      ['y', y],
    ]) {
      if (typeof v !== 'number' || !Number.isFinite(v)) {
        throw new UserError('coord.notFinite', { where: name, got: valueOf(v) }, `${name} must be a finite number, got ${v}`);
      }
      if (Math.abs(v) > LIMITS.maxCoordinate) {
        throw new UserError(
          'coord.outOfRange',
          { where: name, value: v, limit: LIMITS.maxCoordinate },
          `${name} is ${v}, outside ±${LIMITS.maxCoordinate}`,
        );
      }
    }
    return Object.freeze({ x, y });
  }

  function roomForOneMore() {
    if (state.doc.points.length >= LIMITS.maxPoints) {
      throw new UserError(
        'points.limitReached',
        { limit: LIMITS.maxPoints },
        `the limit of ${LIMITS.maxPoints} points is reached`,
      );
    }
  }

  const actions = {
    /** Appends a point at the end of the path and selects it. @param {number} x @param {number} y CSS px */
    addPoint(x, y) {
      roomForOneMore();
      const points = [...state.doc.points, point(x, y)];
      edit(withDoc({ points }), { kind: 'doc' }, undefined, { selected: points.length - 1 });
    },

    /** Inserts a point before `index` (into segment index − 1) and selects it. */
    insertPoint(/** @type {number} */ index, /** @type {number} */ x, /** @type {number} */ y) {
      roomForOneMore();
      checkIndex(index, state.doc.points.length + 1);
      const points = [...state.doc.points];
      points.splice(index, 0, point(x, y));
      edit(withDoc({ points }), { kind: 'doc' }, undefined, { selected: index });
    },

    /**
     * Moves one point. Inside a gesture (a drag) it changes the document without history;
     * otherwise it is one step, merged with other moves of the same point within a burst.
     * @param {number} index @param {number} x @param {number} y
     * @param {string} [mergeKey] defaults to 'move:' + index
     */
    movePoint(index, x, y, mergeKey = `move:${index}`) {
      checkIndex(index);
      const old = state.doc.points[index];
      if (old.x === x && old.y === y) return;
      const points = [...state.doc.points];
      // The point keeps its own values (its τ) where it goes.
      points[index] = Object.freeze({ ...old, ...point(x, y) });
      edit(withDoc({ points }), { kind: 'move', index }, mergeKey);
    },

    /**
     * Gives one point its own value of a per-knot option (its τ), or takes it away so that it
     * uses the curve's again. Validated as an import would be; a slider drag merges into one step.
     * @param {number} index @param {string} key a per-knot option (see KNOT_OPTIONS)
     * @param {unknown} value in the option's range, or undefined for "use the curve's"
     */
    setPointOption(index, key, value) {
      checkIndex(index);
      if (!CURVE_OPTION[key]?.perKnot) {
        throw new UserError('option.unknown', { key: valueOf(key) }, `unknown per-point setting ${key}`);
      }
      const old = /** @type {Record<string, unknown>} */ (state.doc.points[index]);
      if (old[key] === value) return;
      const { [key]: _previous, ...rest } = old;
      const candidate = value === undefined ? rest : { ...rest, [key]: value };
      const points = [...state.doc.points];
      points[index] = /** @type {import('./document.js').DocPoint} */ (candidate);
      // Checked in place, so that a refusal names the real point (points[7].tension …).
      points[index] = validateDoc({ ...state.doc, points }).points[index];
      edit(withDoc({ points }), { kind: 'knot', index, key }, `knot:${key}:${index}`);
    },

    /** @param {number} index */
    deletePoint(index) {
      checkIndex(index);
      const points = state.doc.points.filter((_, i) => i !== index);
      const selected =
        state.selected === index
          ? Math.min(index, points.length - 1)
          : state.selected > index
            ? state.selected - 1
            : state.selected;
      edit(withDoc({ points }), { kind: 'doc' }, undefined, { selected: state.selected === -1 ? -1 : selected });
    },

    /**
     * Sets one curve setting, validated as an import would be. Slider drags merge into one step.
     * @param {string} key a row of CURVE_OPTIONS @param {unknown} value
     */
    setOption(key, value) {
      if (!CURVE_OPTION[key]) {
        throw new UserError('option.unknown', { key: valueOf(key) }, `unknown setting ${key}`);
      }
      const next = /** @type {Record<string, unknown>} */ (validateDoc({ ...state.doc, [key]: value }));
      const doc = /** @type {Record<string, unknown>} */ (state.doc);
      if (next[key] === doc[key]) return;
      edit(Object.freeze({ ...state.doc, [key]: next[key] }), { kind: 'doc' }, `option:${key}`);
    },

    /** Removes every point, as one undoable step. */
    clear() {
      if (state.doc.points.length === 0) return;
      edit(withDoc({ points: Object.freeze([]) }), { kind: 'doc' }, undefined, { selected: -1 });
    },

    /**
     * Replaces the document (an example, an import, setState) as one undoable step.
     * @param {unknown} candidate validated first: a bad one throws and changes nothing
     */
    loadDoc(candidate) {
      const next = validateDoc(candidate);
      edit(next, { kind: 'doc' }, undefined, { selected: -1 });
    },

    /** Starts a gesture: the edits until endGesture() become one undo step. */
    beginGesture() {
      if (gestureStart === null) gestureStart = state.doc;
    },

    /**
     * Abandons a gesture: the document goes back to what it was when the gesture began, and no
     * step is left (a second finger turning a touch into a pinch).
     */
    cancelGesture() {
      if (gestureStart === null) return;
      const start = gestureStart;
      gestureStart = null;
      if (start !== state.doc)
        set({ doc: start, selected: clampSelection(state.selected, start.points.length) }, { kind: 'doc' });
    },

    /** @returns {boolean} whether a gesture (a drag) is under way */
    inGesture: () => gestureStart !== null,

    /** Ends a gesture; a gesture that changed nothing leaves no step. */
    endGesture() {
      if (gestureStart === null) return;
      const start = gestureStart;
      gestureStart = null;
      if (start !== state.doc) {
        past.push(start);
        future.length = 0;
        lastMerge = null;
      }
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

    /** @param {Partial<View>} patch */
    setView(patch) {
      set({ view: Object.freeze({ ...state.view, ...patch }) }, { kind: 'view' });
    },

    /** Starts the car; at the end of a 'once' drive it starts again from the beginning. */
    play() {
      const { car: c } = state;
      if (c.playing) return;
      const atEnd = c.loop === 'once' && (c.direction > 0 ? c.fraction >= 1 : c.fraction <= 0);
      set(
        { car: Object.freeze({ ...c, playing: true, ...(atEnd ? { fraction: c.direction > 0 ? 0 : 1 } : {}) }) },
        { kind: 'car' },
      );
    },

    pause() {
      if (state.car.playing) set({ car: Object.freeze({ ...state.car, playing: false }) }, { kind: 'car' });
    },

    togglePlay() {
      if (state.car.playing) actions.pause();
      else actions.play();
    },

    /** Back to the start, facing forward; keeps playing if it was. */
    resetCar() {
      set({ car: Object.freeze({ ...state.car, fraction: 0, direction: 1 }) }, { kind: 'car' });
    },

    /** @param {number} fraction ∈ [0, 1] of the path's length */
    scrubCar(fraction) {
      if (typeof fraction !== 'number' || !Number.isFinite(fraction))
        throw new UserError(
          'number.notNumber',
          { name: 'fraction', got: valueOf(fraction) },
          `fraction must be a finite number, got ${fraction}`,
        );
      set({ car: Object.freeze({ ...state.car, fraction: Math.min(1, Math.max(0, fraction)) }) }, { kind: 'car' });
    },

    /** @param {Record<string, unknown>} settings speed, size, loop, mode; validated */
    setCar(settings) {
      const checked = validateCarSettings(settings);
      set({ car: Object.freeze({ ...state.car, ...checked }) }, { kind: 'carSettings' });
    },

    /**
     * The car after a step of the motion loop (see car/advance.js).
     * @param {import('../car/carState.js').Car} car
     */
    stepCar(car) {
      if (car !== state.car) set({ car }, { kind: 'car' });
    },

    undo() {
      actions.endGesture();
      const prev = past.pop();
      if (!prev) return false;
      future.push(state.doc);
      lastMerge = null;
      set({ doc: prev, selected: clampSelection(state.selected, prev.points.length) }, { kind: 'doc', via: 'undo' });
      return true;
    },

    redo() {
      actions.endGesture();
      const next = future.pop();
      if (!next) return false;
      past.push(state.doc);
      lastMerge = null;
      set({ doc: next, selected: clampSelection(state.selected, next.points.length) }, { kind: 'doc', via: 'redo' });
      return true;
    },
  };

  return {
    getState: () => state,
    actions,
    canUndo: () => past.length > 0 || (gestureStart !== null && gestureStart !== state.doc),
    canRedo: () => future.length > 0,
    /** @param {(state: State, change: Change) => void} listener @returns {() => void} unsubscribe */
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}

/** @param {number} index @param {number} length */
function clampSelection(index, length) {
  return Number.isInteger(index) && index >= 0 && index < length ? index : -1;
}

/** @typedef {ReturnType<typeof createStore>} Store */
