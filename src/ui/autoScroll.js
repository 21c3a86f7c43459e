import { inLowerHalf } from './coveredEdges.js';

/** How fast the view scrolls: this fraction of the pointer's distance past the edge, per frame. */
const RATE = 0.25;
/** …at most this many CSS px per frame (about 1 000 px/s at 60 Hz). */
const MAX_STEP = 16;

/** A dragged point stops this far (CSS px) inside the edges and off the buttons: its whole handle shows. */
export const EDGE_INSET = 8;

/**
 * Dragging past the canvas's edge scrolls the view along, as Figma and Inkscape do, so a point
 * is never dropped where no one can reach it: a dragged point stays EDGE_INSET inside the edge
 * under the pointer's place there, never under the view's buttons, and the world flows past it
 * for as long as the pointer stays in that band or beyond, or over a control the point is held
 * off (the phone's open sheet is the edge there). A selection box's corner goes up to the edge
 * itself (it holds no handle to grab).
 * @param {object} deps
 * @param {Pick<Window, 'requestAnimationFrame' | 'cancelAnimationFrame'>} deps.win its frames
 * @param {() => { width: number, height: number }} deps.size the canvas, CSS px
 * @param {{ current: () => { zoom: number }, panBy: (dx: number, dy: number) => void }} deps.camera
 *   moves the world by (dx, dy) CSS px
 * @param {(at: {x: number, y: number}) => void} deps.dragTo moves the dragged point to a canvas point
 * @param {() => ReadonlyArray<import('./coveredEdges.js').Box>} [deps.covers] the controls over the
 *   canvas, canvas CSS px; read when a drag begins (begin), not on every move
 */
export function createAutoScroll({ win, size, camera, dragTo, covers = () => [] }) {
  /** @type {{x: number, y: number}} */
  let pointer = { x: 0, y: 0 };
  let frame = 0;
  /** How far this drag has moved the view's centre, world units (a zoom meanwhile is not counted). */
  let moved = { x: 0, y: 0 };
  /** @param {number} dx @param {number} dy CSS px */
  const pan = (dx, dy) => {
    const z = camera.current().zoom;
    moved = { x: moved.x - dx / z, y: moved.y - dy / z };
    camera.panBy(dx, dy);
  };
  /** @type {ReadonlyArray<import('./coveredEdges.js').Box>} */
  let boxes = [];
  let inset = 0;
  /**
   * Where the dragged point goes for a pointer (kept inside and off the controls), and how far
   * the pointer is past where the point could go: past an edge, or into a control it is held
   * off (a control along the bottom is an edge where it lies: the phone's open sheet), CSS px.
   * @param {{x: number, y: number}} at canvas CSS px
   */
  const where = (at) => {
    const s = size();
    const inside = clampToCanvas(at, s, inset);
    const placed = offButtons(inside, boxes, s);
    const past = overshoot(at, s, inset);
    return { placed, dx: past.dx, dy: past.dy !== 0 ? past.dy : inside.y - placed.y };
  };

  const step = () => {
    frame = 0;
    // The pointer's place on the canvas is the same after the pan: so is the point's.
    const { placed, dx, dy } = where(pointer);
    if (dx === 0 && dy === 0) return;
    // The world moves against the pointer's direction: past the right edge, it flows left.
    pan(0 - scrollStep(dx), 0 - scrollStep(dy));
    dragTo(placed);
    frame = win.requestAnimationFrame(step);
  };

  return {
    /**
     * A drag begins: the controls it keeps a point off are measured now.
     * @param {boolean} [point] a point is dragged (kept inside and off the controls); false: a box's corner
     */
    begin(point = true) {
      boxes = point ? covers() : [];
      inset = point ? EDGE_INSET : 0;
      moved = { x: 0, y: 0 };
    },
    /** A cancelled drag: the view goes back by what it scrolled (a zoom made meanwhile stays). */
    undo() {
      const z = camera.current().zoom;
      if (moved.x !== 0 || moved.y !== 0) camera.panBy(moved.x * z, moved.y * z);
      moved = { x: 0, y: 0 };
    },
    /** The pointer moved during a drag (canvas CSS px, possibly outside it). @param {{x: number, y: number}} at */
    follow(at) {
      pointer = at;
      const { placed, dx, dy } = where(at);
      dragTo(placed);
      if ((dx !== 0 || dy !== 0) && !frame) frame = win.requestAnimationFrame(step);
    },
    /** The drag ended. */
    stop() {
      if (frame) win.cancelAnimationFrame(frame);
      frame = 0;
    },
  };
}

/**
 * How far a canvas point is past each edge, the edges `inset` px in: negative past the left or
 * top, 0 inside.
 * @param {{x: number, y: number}} p CSS px @param {{ width: number, height: number }} size CSS px
 * @param {number} [inset] CSS px
 */
export function overshoot(p, size, inset = 0) {
  const right = size.width - inset;
  const bottom = size.height - inset;
  const dx = p.x < inset ? p.x - inset : p.x > right ? p.x - right : 0;
  const dy = p.y < inset ? p.y - inset : p.y > bottom ? p.y - bottom : 0;
  return { dx, dy };
}

/**
 * The canvas point nearest `p` at least `inset` px inside the edges.
 * @param {{x: number, y: number}} p CSS px @param {{ width: number, height: number }} size CSS px
 * @param {number} [inset] CSS px
 */
export function clampToCanvas(p, size, inset = 0) {
  return {
    x: Math.min(Math.max(p.x, inset), size.width - inset),
    y: Math.min(Math.max(p.y, inset), size.height - inset),
  };
}

/**
 * A point under a control (or within EDGE_INSET of it) moved out above it, or below it for a
 * control along the top: a handle left there could not be grabbed.
 * @param {{x: number, y: number}} p canvas CSS px
 * @param {ReadonlyArray<import('./coveredEdges.js').Box>} boxes canvas CSS px
 * @param {{ width: number, height: number }} size the canvas, CSS px
 */
export function offButtons(p, boxes, size) {
  let y = p.y;
  const r = EDGE_INSET;
  for (const b of boxes) {
    if (p.x < b.left - r || p.x > b.right + r || y < b.top - r || y > b.bottom + r) continue;
    y = inLowerHalf(b, size) ? b.top - r : b.bottom + r;
  }
  return { x: p.x, y };
}

/** @param {number} d px past the edge, signed */
function scrollStep(d) {
  if (d === 0) return 0;
  return Math.sign(d) * Math.min(MAX_STEP, Math.max(1, Math.abs(d) * RATE));
}
