/** How fast the view scrolls: this fraction of the pointer's distance past the edge, per frame. */
const RATE = 0.25;
/** …at most this many CSS px per frame (about 1 000 px/s at 60 Hz). */
const MAX_STEP = 16;

/** A dragged point stops this far (CSS px) inside the edges and off the buttons: its whole handle shows. */
export const EDGE_INSET = 8;

/**
 * Dragging past the canvas's edge scrolls the view along, as Figma and Inkscape do, so a point
 * is never dropped where no one can reach it: the point stays just inside the edge under the
 * pointer's place there, never under the view's buttons, and the world flows past it for as
 * long as the pointer stays out.
 * @param {object} deps
 * @param {Pick<Window, 'requestAnimationFrame' | 'cancelAnimationFrame'>} deps.win its frames
 * @param {() => { width: number, height: number }} deps.size the canvas, CSS px
 * @param {(dx: number, dy: number) => void} deps.pan moves the world by (dx, dy) CSS px
 * @param {(at: {x: number, y: number}) => void} deps.dragTo moves the dragged point to a canvas point
 * @param {() => ReadonlyArray<import('./coveredEdges.js').Box>} [deps.covers] the buttons over the
 *   canvas, canvas CSS px; read when a drag begins (begin), not on every move
 */
export function createAutoScroll({ win, size, pan, dragTo, covers = () => [] }) {
  /** @type {{x: number, y: number}} */
  let pointer = { x: 0, y: 0 };
  let frame = 0;
  /** @type {ReadonlyArray<import('./coveredEdges.js').Box>} */
  let boxes = [];
  const place = (/** @type {{x: number, y: number}} */ at) =>
    dragTo(offButtons(clampToCanvas(at, size(), EDGE_INSET), boxes, size()));

  const step = () => {
    frame = 0;
    const { dx, dy } = overshoot(pointer, size());
    if (dx === 0 && dy === 0) return;
    // The world moves against the pointer's direction: past the right edge, it flows left.
    pan(0 - scrollStep(dx), 0 - scrollStep(dy));
    place(pointer);
    frame = win.requestAnimationFrame(step);
  };

  return {
    /** A drag begins: the buttons it keeps off are measured now. */
    begin() {
      boxes = covers();
    },
    /** The pointer moved during a drag (canvas CSS px, possibly outside it). @param {{x: number, y: number}} at */
    follow(at) {
      pointer = at;
      place(at);
      const { dx, dy } = overshoot(at, size());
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
 * How far a canvas point is past each edge: negative past the left or top, 0 inside.
 * @param {{x: number, y: number}} p @param {{ width: number, height: number }} size
 */
export function overshoot(p, size) {
  const dx = p.x < 0 ? p.x : p.x > size.width ? p.x - size.width : 0;
  const dy = p.y < 0 ? p.y : p.y > size.height ? p.y - size.height : 0;
  return { dx, dy };
}

/**
 * The canvas point nearest `p` at least `inset` px inside the edges.
 * @param {{x: number, y: number}} p @param {{ width: number, height: number }} size @param {number} [inset] CSS px
 */
export function clampToCanvas(p, size, inset = 0) {
  return {
    x: Math.min(Math.max(p.x, inset), size.width - inset),
    y: Math.min(Math.max(p.y, inset), size.height - inset),
  };
}

/**
 * A point under a button (or within EDGE_INSET of it) moved out above it, or below it for a
 * button in the canvas's upper half: a handle left there could not be grabbed.
 * @param {{x: number, y: number}} p canvas CSS px @param {ReadonlyArray<import('./coveredEdges.js').Box>} boxes
 * @param {{ width: number, height: number }} size
 */
export function offButtons(p, boxes, size) {
  let y = p.y;
  const r = EDGE_INSET;
  for (const b of boxes) {
    if (p.x < b.left - r || p.x > b.right + r || y < b.top - r || y > b.bottom + r) continue;
    y = b.top + b.bottom > size.height ? b.top - r : b.bottom + r;
  }
  return { x: p.x, y };
}

/** @param {number} d px past the edge, signed */
function scrollStep(d) {
  if (d === 0) return 0;
  return Math.sign(d) * Math.min(MAX_STEP, Math.max(1, Math.abs(d) * RATE));
}
