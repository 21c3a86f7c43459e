import { CURVE_OPTION } from '../spline/index.js';
import { checkOption, docPoint, POINT_OPTIONS, sameDoc, validateDoc } from './document.js';
import { checkTiming, KNOT_SPEED } from './timingSettings.js';
import { LIMITS } from './limits.js';
import { show, UserError, valueOf } from './userError.js';

/**
 * @typedef {import('./document.js').Doc} Doc
 * @typedef {object} EditContext what the document actions need from the store
 * @property {() => import('./store.js').State} getState
 * @property {(next: Doc, change: import('./store.js').Change, mergeKey?: string,
 *   extra?: Partial<import('./store.js').State>) => void} edit applies a new document as an edit
 */

/** @param {Partial<Doc>} patch @param {Doc} doc */
const withDoc = (doc, patch) =>
  Object.freeze({ ...doc, ...patch, ...(patch.points ? { points: Object.freeze(patch.points) } : {}) });

/**
 * The edits of points: add, insert, move, delete, and a point's own values. Each validates
 * its input first, so a refused one changes nothing.
 * @param {EditContext} ctx
 */
export function createPointActions({ getState, edit }) {
  const actions = {
    /** Appends a point at the end of the path and selects it. @param {number} x @param {number} y world units */
    addPoint(x, y) {
      roomForOneMore(getState().doc);
      const points = [...getState().doc.points, point(x, y)];
      edit(withDoc(getState().doc, { points }), { kind: 'doc' }, undefined, { selected: points.length - 1 });
    },

    /** Inserts a point before `index` (into segment index − 1) and selects it. */
    insertPoint(/** @type {number} */ index, /** @type {number} */ x, /** @type {number} */ y) {
      roomForOneMore(getState().doc);
      checkIndex(index, getState().doc.points.length + 1);
      const points = [...getState().doc.points];
      points.splice(index, 0, point(x, y));
      edit(withDoc(getState().doc, { points }), { kind: 'doc' }, undefined, { selected: index });
    },

    /**
     * Moves one point. Inside a gesture (a drag) it changes the document without history;
     * otherwise it is one step, merged with other moves of the same point within a burst.
     * @param {number} index @param {number} x @param {number} y world units
     * @param {string | null} [mergeKey] defaults to 'move:' + index; null: one step of its own,
     *   never merged (a typed position)
     */
    movePoint(index, x, y, mergeKey = `move:${index}`) {
      checkIndex(index, getState().doc.points.length);
      const old = getState().doc.points[index];
      if (old.x === x && old.y === y) return;
      const points = [...getState().doc.points];
      // The point keeps its own values (its τ) where it goes.
      points[index] = Object.freeze({ ...old, ...point(x, y) });
      edit(withDoc(getState().doc, { points }), { kind: 'move', index }, mergeKey ?? undefined);
    },

    /**
     * Puts one coordinate of a point where it was typed: one step of its own, never merged.
     * @param {number} index @param {'x' | 'y'} axis @param {unknown} value world units
     * @throws {UserError} when the value is not a finite number or is out of range (nothing changes)
     */
    placePoint(index, axis, value) {
      checkIndex(index, getState().doc.points.length);
      if (value === undefined) {
        throw new UserError('position.noNumber', { point: index, axis }, `p${index}.${axis}: the field holds no number`);
      }
      if (typeof value !== 'number' || !Number.isFinite(value)) {
        throw new UserError(
          'position.notNumber',
          { point: index, axis, got: valueOf(value) },
          `p${index}.${axis} must be a number, got ${show(value)}`,
        );
      }
      const p = getState().doc.points[index];
      actions.movePoint(index, axis === 'x' ? value : p.x, axis === 'y' ? value : p.y, null);
    },

    /**
     * Gives one point its own value of a per-knot option (its τ), or takes it away so that it
     * uses the curve's again. Validated as an import would be; a slider drag merges into one step.
     * @param {number} index @param {string} key a per-knot option (see POINT_OPTIONS): 'tension', 'speed'
     * @param {unknown} value in the option's range, or undefined for "use the curve's"
     * @param {string | null} [mergeKey] defaults to 'knot:<key>:<index>' (a slider drag is one
     *   step); null: a step of its own (a typed value)
     */
    setPointOption(index, key, value, mergeKey = `knot:${key}:${index}`) {
      checkIndex(index, getState().doc.points.length);
      const row = POINT_OPTIONS.find((r) => r.key === key);
      if (!row) {
        const curve = CURVE_OPTION[key];
        if (!curve) throw new UserError('option.unknown', { key: valueOf(key) }, `unknown setting ${key}`);
        throw new UserError('option.notPerKnot', { name: key, label: curve.label }, `${key} is not a per-point setting`);
      }
      const old = /** @type {Record<string, unknown>} */ (getState().doc.points[index]);
      if (old[key] === value) return;
      const { [key]: _previous, ...rest } = old;
      // Only this point is checked (named as it is: points[7].tension), not the whole document.
      const candidate = value === undefined ? rest : { ...rest, [key]: checkOption(row, value, `points[${index}].${key}`) };
      const points = [...getState().doc.points];
      points[index] = docPoint(/** @type {import('./document.js').DocPoint} */ (candidate));
      edit(withDoc(getState().doc, { points }), { kind: 'knot', index, key }, mergeKey ?? undefined);
    },

    /** @param {number} index */
    deletePoint(index) {
      checkIndex(index, getState().doc.points.length);
      const points = getState().doc.points.filter((_, i) => i !== index);
      const selected =
        getState().selected === index
          ? Math.min(index, points.length - 1)
          : getState().selected > index
            ? getState().selected - 1
            : getState().selected;
      edit(withDoc(getState().doc, { points }), { kind: 'doc' }, undefined, {
        selected: getState().selected === -1 ? -1 : selected,
      });
    },
  };
  return actions;
}

/**
 * The edits of the whole curve: one option, clearing, replacing the document.
 * @param {EditContext} ctx
 */
export function createDocActions({ getState, edit }) {
  return {
    /**
     * Sets one curve setting, validated as an import would be. Slider drags merge into one step.
     * @param {string} key a row of CURVE_OPTIONS @param {unknown} value
     */
    setOption(key, value) {
      if (!CURVE_OPTION[key]) {
        throw new UserError('option.unknown', { key: valueOf(key) }, `unknown setting ${key}`);
      }
      const next = /** @type {Record<string, unknown>} */ (validateDoc({ ...getState().doc, [key]: value }));
      const doc = /** @type {Record<string, unknown>} */ (getState().doc);
      if (next[key] === doc[key]) return;
      edit(Object.freeze({ ...getState().doc, [key]: next[key] }), { kind: 'doc' }, `option:${key}`);
    },

    /**
     * Changes the timing, validated, as one undoable edit (a slider drag merges into one step).
     * `speeds` (one per point) gives the points these speeds, as `{ kind: 'keys', speeds }` from
     * setState does: a point without a speed of its own keeps none where its speed is the
     * timing's anyway, so the list getState() reports comes back as the same work.
     * @param {Record<string, unknown>} patch fields of TIMING_SETTINGS, and `speeds`
     * @param {boolean} [merge] false: a step of its own (a choice, a typed value), never merged
     * @throws {UserError} naming the field; nothing changes
     */
    setTiming(patch, merge = true) {
      const { speeds, ...fields } = patch;
      const { doc } = getState();
      const timing = checkTiming(fields, doc.timing);
      let points = doc.points;
      if (speeds !== undefined) {
        if (!Array.isArray(speeds) || speeds.length !== doc.points.length) {
          throw new UserError(
            'timing.speedsCount',
            { count: doc.points.length, got: valueOf(speeds) },
            `timing.speeds must be a list of ${doc.points.length} speeds (one per point), got ${show(speeds)}`,
          );
        }
        const checked = speeds.map((v, i) => checkOption(KNOT_SPEED, v, `timing.speeds[${i}]`));
        points = Object.freeze(doc.points.map((p, i) => withSpeed(p, /** @type {number} */ (checked[i]), timing.speed)));
      }
      const next = withDoc(doc, { timing, points });
      if (sameDoc(next, doc)) return;
      const keys = Object.keys(patch).sort().join(',');
      edit(next, { kind: 'timing' }, merge ? `timing:${keys}` : undefined);
    },

    /** Removes every point, as one undoable step. */
    clear() {
      if (getState().doc.points.length === 0) return;
      edit(withDoc(getState().doc, { points: Object.freeze([]) }), { kind: 'doc' }, undefined, { selected: -1 });
    },

    /**
     * Replaces the document (an example, an import, setState) as one undoable step.
     * @param {unknown} candidate validated first: a bad one throws and changes nothing
     */
    loadDoc(candidate) {
      const next = validateDoc(candidate);
      edit(next, { kind: 'doc' }, undefined, { selected: -1 });
    },
  };
}

/**
 * A point with a speed: its own, unless it has none and the speed is the timing's anyway.
 * @param {Readonly<import('./document.js').DocPoint>} p @param {number} speed px/s @param {number} inherited px/s
 */
export function withSpeed(p, speed, inherited) {
  if (p.speed === undefined && speed === inherited) return p;
  return docPoint({ ...p, speed });
}

/** @param {number} index @param {number} length the number of valid indices */
function checkIndex(index, length) {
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

/** @param {import('./document.js').Doc} doc */
function roomForOneMore(doc) {
  if (doc.points.length >= LIMITS.maxPoints) {
    throw new UserError('points.limitReached', { limit: LIMITS.maxPoints }, `the limit of ${LIMITS.maxPoints} points is reached`);
  }
}
