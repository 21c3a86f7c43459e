import { LIMITS } from './limits.js';
import { validateDoc } from './document.js';
import { UserError, valueOf } from './userError.js';

/**
 * Several points at once: selecting them (Shift+click, a box, Ctrl+A) and editing them as one
 * step each (moving, nudging, deleting, pasting). `selection` holds every selected point's
 * index, ascending; `selected` is the one the panel shows (the last one picked), always in it.
 * @param {object} ctx
 * @param {() => import('./store.js').State} ctx.getState
 * @param {import('./docActions.js').EditContext['edit']} ctx.edit
 * @param {(patch: Partial<import('./store.js').State>, change: import('./store.js').Change) => void} ctx.set
 */
export function createSelectionActions({ getState, edit, set }) {
  return {
    /**
     * Adds a point to the selection, or takes it out (Shift+click).
     * @param {number} index
     */
    toggleSelect(index) {
      const { selection, doc } = getState();
      if (!Number.isInteger(index) || index < 0 || index >= doc.points.length) return;
      const has = selection.includes(index);
      const next = has ? selection.filter((i) => i !== index) : [...selection, index].sort((a, b) => a - b);
      set({ selection: Object.freeze(next), selected: has ? (next.at(-1) ?? -1) : index }, { kind: 'ui' });
    },

    /**
     * Selects the given points (a box), or adds them to the selection.
     * @param {ReadonlyArray<number>} indices @param {boolean} [add] keep what is selected
     */
    selectMany(indices, add = false) {
      const n = getState().doc.points.length;
      const chosen = new Set(add ? getState().selection : []);
      for (const i of indices) if (Number.isInteger(i) && i >= 0 && i < n) chosen.add(i);
      const next = [...chosen].sort((a, b) => a - b);
      const primary = next.includes(getState().selected) ? getState().selected : (next.at(-1) ?? -1);
      set({ selection: Object.freeze(next), selected: primary }, { kind: 'ui' });
    },

    /** Selects every point (Ctrl/Cmd+A). */
    selectAll() {
      const n = getState().doc.points.length;
      const { selected } = getState();
      set(
        { selection: Object.freeze(Array.from({ length: n }, (_, i) => i)), selected: selected >= 0 ? selected : n - 1 },
        { kind: 'ui' },
      );
    },

    /**
     * Moves the selected points to new places: one edit (inside a drag, one gesture; nudges
     * merge by `mergeKey`). Each place is checked first; a refused one changes nothing.
     * @param {ReadonlyArray<{x: number, y: number}>} places world units, one per selected point, in order
     * @param {string} [mergeKey]
     */
    moveSelection(places, mergeKey) {
      const { doc, selection } = getState();
      if (places.length !== selection.length) throw new Error('moveSelection: one place per selected point');
      const points = [...doc.points];
      selection.forEach((index, k) => {
        points[index] = Object.freeze({ ...points[index], ...checked(places[k]) });
      });
      edit(Object.freeze({ ...doc, points: Object.freeze(points) }), { kind: 'doc' }, mergeKey, { selection });
    },

    /** Removes the selected points, as one step. */
    deleteSelection() {
      const { doc, selection } = getState();
      if (selection.length === 0) return;
      const gone = new Set(selection);
      const points = doc.points.filter((_, i) => !gone.has(i));
      // The point after the first one removed is selected next, as a single delete does.
      const next = Math.min(selection[0], points.length - 1);
      edit(Object.freeze({ ...doc, points: Object.freeze(points) }), { kind: 'doc' }, undefined, { selected: next });
    },

    /**
     * Inserts points before `index` (pasted ones), as one step, and selects them.
     * @param {number} index 0 … the number of points @param {ReadonlyArray<import('./document.js').DocPoint>} added validated
     */
    insertPoints(index, added) {
      const { doc } = getState();
      if (!Number.isInteger(index) || index < 0 || index > doc.points.length) {
        throw new UserError('point.badIndex', { max: doc.points.length, index: valueOf(index) }, `bad index ${index}`);
      }
      const points = [...doc.points];
      points.splice(index, 0, ...added);
      // Checked as an import is: the point and sample limits, each coordinate and own value.
      const next = validateDoc({ ...doc, points });
      const selection = Object.freeze(added.map((_, k) => index + k));
      edit(next, { kind: 'doc' }, undefined, {
        selection,
        selected: selection.at(-1) ?? -1,
      });
    },
  };
}

/** A place within the coordinate limit. @param {{x: number, y: number}} p */
function checked(p) {
  for (const v of [p.x, p.y]) {
    if (typeof v !== 'number' || !Number.isFinite(v) || Math.abs(v) > LIMITS.maxCoordinate) {
      throw new UserError(
        'coord.outOfRange',
        { where: 'x, y', value: v, limit: LIMITS.maxCoordinate },
        `a point would be at ${v}, outside ±${LIMITS.maxCoordinate}`,
      );
    }
  }
  return { x: p.x, y: p.y };
}
