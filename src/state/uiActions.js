/**
 * What changes the view and the editor around the document, never the document: the
 * selection of one point, the hover, a selection box, snap guides and a sketch being drawn, the display
 * settings and the camera. None is an undo step.
 * @param {object} ctx
 * @param {() => import('./store.js').State} ctx.getState
 * @param {(patch: Partial<import('./store.js').State>, change: import('./store.js').Change) => void} ctx.set
 */
export function createUiActions({ getState, set }) {
  return {
    /** @param {number} index −1 to deselect */
    select(index) {
      const i = clampSelection(index, getState().doc.points.length);
      if (i !== getState().selected || getState().selection.length > 1) set({ selected: i }, { kind: 'ui' });
    },

    /** @param {number} segment −1 for none @param {number} [u] where on it, ∈ [0, 1] (NaN: not known) */
    hover(segment, u = NaN) {
      const { hoverSegment, hoverU } = getState();
      if (segment !== hoverSegment || !Object.is(u, hoverU)) set({ hoverSegment: segment, hoverU: u }, { kind: 'ui' });
    },

    /** Shows a selection box being drawn, or none. @param {import('../view/camera.js').Bounds | null} box */
    showBox(box) {
      if (box === null && getState().box === null) return;
      set({ box: box && Object.freeze({ ...box }) }, { kind: 'ui' });
    },

    /** Shows a sketch's stroke being drawn, or none. @param {Float64Array | null} stroke [x0, y0, …] world units */
    showStroke(stroke) {
      if (stroke === null && getState().stroke === null) return;
      set({ stroke }, { kind: 'ui' });
    },

    /** Shows a snap's guides (none: []). @param {ReadonlyArray<import('../view/snap.js').Guide>} guides */
    showGuides(guides) {
      if (guides.length === 0 && getState().guides.length === 0) return;
      set({ guides: guides.length === 0 ? NO_GUIDES : Object.freeze([...guides]) }, { kind: 'ui' });
    },

    /** @param {Partial<import('./document.js').View>} patch */
    setView(patch) {
      set({ view: Object.freeze({ ...getState().view, ...patch }) }, { kind: 'view' });
    },

    /**
     * Moves the view: a pan, a zoom or a fit. Not an edit (no undo step), but saved with the work.
     * @param {Readonly<import('../view/camera.js').Camera> | null} camera checked by the caller
     */
    setCamera(camera) {
      const now = getState().view.camera;
      if (camera === now || (camera && now && camera.x === now.x && camera.y === now.y && camera.zoom === now.zoom)) return;
      set({ view: Object.freeze({ ...getState().view, camera: camera && Object.freeze({ ...camera }) }) }, { kind: 'camera' });
    },
  };
}

/** @type {ReadonlyArray<import('../view/snap.js').Guide>} */
export const NO_GUIDES = Object.freeze([]);

/** A point index, or −1 when it is none of the document's. @param {number} index @param {number} length */
export function clampSelection(index, length) {
  return Number.isInteger(index) && index >= 0 && index < length ? index : -1;
}
