import { LIMITS } from '../state/limits.js';
import { coveredEdges } from './coveredEdges.js';
import {
  fitCamera,
  growBounds,
  identityCamera,
  panBy,
  panToShow,
  pointBounds,
  showsWhole,
  toScreen,
  toWorld,
  visibleWorld,
  ZOOM,
  zoomAbout,
} from '../view/camera.js';

/** Fit leaves this much room (CSS px) between the path and the canvas's edges. */
export const FIT_MARGIN = 40;
/** …and this much between the path and the buttons over the canvas. */
const CLEAR_OF_BUTTONS = 16;
/** A path counts as on screen when it is this far (CSS px) inside the edges: a point's handle. */
const WHOLE_MARGIN = 6;
/** One press of + or − zooms by this factor. */
export const ZOOM_STEP = 1.25;

/**
 * The editor's camera: what the pointer, the keys and the renderer ask about the view, and the
 * named ways it moves (each through the store's setCamera, so it is saved and redrawn). The
 * store keeps no camera until the canvas has a size; until then, and for work saved before
 * cameras existed, the world is the canvas's CSS px with its origin at the top-left.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => { width: number, height: number }} deps.size the canvas, CSS px
 * @param {() => import('../state/derive.js').Derived} deps.derived for the curve's extent
 * @param {() => import('./coveredEdges.js').Box[]} [deps.covers] the buttons over the canvas
 *   (coveredBoxes), canvas CSS px
 */
export function createViewCamera({ store, size, derived, covers = () => [] }) {
  /** @returns {import('../view/camera.js').Camera} */
  const current = () => store.getState().view.camera ?? identityCamera(size());
  /** @param {import('../view/camera.js').Camera} c */
  const set = (c) => store.actions.setCamera(keepInLimits(c));
  /** What the controls cover of each edge: read once a fit or a reveal (it reads the layout). */
  const covered = (/** @type {ReadonlyArray<import('./coveredEdges.js').Box>} */ boxes = covers()) => coveredEdges(boxes, size());
  /**
   * The box holding the points and the curve (its samples: the Bézier handles would make it too
   * big), world units; null without points.
   */
  function extent() {
    const { points } = store.getState().doc;
    return growBounds(pointBounds(points), derived().samples);
  }

  const camera = {
    current,
    /** The buttons over the canvas, canvas CSS px (reads the layout: at a drag's start). */
    covers,
    /** @param {{x: number, y: number}} s canvas CSS px @returns {{x: number, y: number}} world units */
    toWorld: (s) => toWorld(current(), size(), s),
    /** @param {{x: number, y: number}} p world units @returns {{x: number, y: number}} canvas CSS px */
    toScreen: (p) => toScreen(current(), size(), p),
    /** The world the canvas shows: top-left and size, world units. */
    visible: () => visibleWorld(current(), size()),
    /** Zooms about a canvas point. @param {{x: number, y: number}} at CSS px @param {number} factor > 0 */
    zoomAt: (at, factor) => set(zoomAbout(current(), size(), at, factor)),
    /** Zooms about the canvas's centre. @param {number} factor > 0 */
    zoomBy: (factor) => camera.zoomAt({ x: size().width / 2, y: size().height / 2 }, factor),
    /** Back to exactly 1×, about the centre (z · (1/z) is not always 1 in floating point). */
    resetZoom: () => set({ ...current(), zoom: 1 }),
    /** Moves the world with a drag of (dx, dy) CSS px. @param {number} dx @param {number} dy */
    panBy: (dx, dy) => set(panBy(current(), dx, dy)),
    /**
     * Fit (F, the button): the whole path, centred, as large as it goes; a lone point is centred
     * at the zoom there is; no point at all gives a new canvas's view.
     */
    fit() {
      const box = extent();
      if (!box) set(identityCamera(size()));
      else if (box.minX === box.maxX && box.minY === box.maxY) set({ x: box.minX, y: box.minY, zoom: current().zoom });
      else set(fitCamera(box, size(), fitRoom(covered()), ZOOM.max));
    },
    /** Fits, at most at 1×, when the path would not be whole on screen; otherwise leaves the view alone. */
    fitIfHidden() {
      const box = extent();
      if (!box) return;
      const c = covered();
      if (!showsWhole(current(), size(), box, wholeRoom(c))) set(fitCamera(box, size(), fitRoom(c)));
    },
    /**
     * Shows points (pasted, or changed by an undo) when any of them is off the canvas or under a
     * button: the view moves the least that brings them into Fit's room, at the zoom there is,
     * zooming out only when they do not fit in it (never in). Points in view leave it alone.
     * @param {ReadonlyArray<{x: number, y: number}>} points world units
     */
    reveal(points) {
      const c = current();
      const box = pointBounds(points);
      const boxes = covers();
      if (!box || points.every((p) => inView(camera.toScreen(p), size(), boxes))) return;
      const room = fitRoom(covered(boxes));
      if (fits(c, size(), box, room)) set(panToShow(c, size(), box, room));
      else set(fitCamera(box, size(), room, c.zoom));
    },
    /** The canvas's size at 1×, centred where the view is: where an example is laid out. */
    unzoomed() {
      const { width, height } = size();
      const c = current();
      return { x: c.x - width / 2, y: c.y - height / 2, width, height };
    },
    /**
     * The first view, once the canvas has a size: the saved camera when the work was saved on a
     * canvas of this size, else the saved (or world = canvas) view, fitted when the path would
     * not be whole on it.
     * @param {{ width?: unknown, height?: unknown } | null} savedOn the canvas the camera was saved on
     */
    start(savedOn) {
      const now = size();
      const sameSize = !!savedOn && savedOn.width === now.width && savedOn.height === now.height;
      if (!store.getState().view.camera) set(identityCamera(now));
      if (!sameSize) camera.fitIfHidden();
    },
  };
  return camera;
}

/**
 * Fit's room on each side: FIT_MARGIN, or more where a button lies over the edge.
 * @param {import('../view/camera.js').Margins} c what the buttons cover, CSS px
 * @returns {import('../view/camera.js').Margins} CSS px
 */
function fitRoom(c) {
  const side = (/** @type {number} */ cover) => Math.max(FIT_MARGIN, cover > 0 ? cover + CLEAR_OF_BUTTONS : 0);
  return { top: side(c.top), right: side(c.right), bottom: side(c.bottom), left: side(c.left) };
}

/**
 * Where a path counts as whole on screen: a handle inside the edges and clear of the buttons' edge.
 * @param {import('../view/camera.js').Margins} c what the buttons cover, CSS px
 * @returns {import('../view/camera.js').Margins} CSS px
 */
function wholeRoom(c) {
  return {
    top: WHOLE_MARGIN + c.top,
    right: WHOLE_MARGIN + c.right,
    bottom: WHOLE_MARGIN + c.bottom,
    left: WHOLE_MARGIN + c.left,
  };
}

/**
 * Whether a point's handle is on the canvas and off every button.
 * @param {{x: number, y: number}} s canvas CSS px @param {{ width: number, height: number }} size
 * @param {ReadonlyArray<import('./coveredEdges.js').Box>} boxes the buttons, canvas CSS px
 */
function inView(s, size, boxes) {
  const m = WHOLE_MARGIN;
  if (!(s.x >= m && s.y >= m && s.x <= size.width - m && s.y <= size.height - m)) return false;
  return boxes.every((b) => s.x < b.left - m || s.x > b.right + m || s.y < b.top - m || s.y > b.bottom + m);
}

/**
 * Whether a box fits in the room at a camera's zoom (so a pan alone can show it).
 * @param {import('../view/camera.js').Camera} c @param {{ width: number, height: number }} size
 * @param {import('../view/camera.js').Bounds} box @param {import('../view/camera.js').Margins} room CSS px
 */
function fits(c, size, box, room) {
  const w = (box.maxX - box.minX) * c.zoom;
  const h = (box.maxY - box.minY) * c.zoom;
  return w <= size.width - room.left - room.right && h <= size.height - room.top - room.bottom;
}

/**
 * A camera a file can hold: its centre within the coordinate limit (a long auto-scroll or a
 * pan cannot carry the view where no point can be).
 * @param {import('../view/camera.js').Camera} c
 */
function keepInLimits(c) {
  const m = LIMITS.maxCoordinate;
  return { x: Math.min(m, Math.max(-m, c.x)), y: Math.min(m, Math.max(-m, c.y)), zoom: c.zoom };
}

/** @typedef {ReturnType<typeof createViewCamera>} ViewCamera */
