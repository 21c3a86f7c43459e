/** Nothing covers the canvas. */
export const UNCOVERED = Object.freeze({ top: 0, right: 0, bottom: 0, left: 0 });

/**
 * @typedef {{ left: number, top: number, right: number, bottom: number }} Box canvas CSS px
 */

/**
 * The boxes of the controls laid over the canvas (the view's buttons, the phone's Controls button
 * and its open sheet), in canvas CSS px: where no point may be left, since a press there reaches
 * the control. Reads the layout: call it when
 * a fit or a drag begins, not on every move.
 * @param {Element} canvas
 * @param {Iterable<Element>} overlays
 * @returns {Box[]} the shown ones that overlap the canvas
 */
export function coveredBoxes(canvas, overlays) {
  const c = canvas.getBoundingClientRect();
  /** @type {Box[]} */
  const boxes = [];
  for (const el of overlays) {
    const r = el.getBoundingClientRect();
    const apart = r.bottom <= c.top || r.top >= c.bottom || r.right <= c.left || r.left >= c.right;
    if (r.width === 0 || r.height === 0 || apart) continue;
    boxes.push({ left: r.left - c.left, top: r.top - c.top, right: r.right - c.left, bottom: r.bottom - c.top });
  }
  return boxes;
}

/**
 * How far in from the canvas's top and bottom edges the boxes reach: what Fit keeps the path
 * clear of. A box in the lower half counts for the whole bottom edge (the upper half: the top),
 * whichever part of it it covers, so a fitted path is clear of it wherever it lies.
 * @param {ReadonlyArray<Box>} boxes canvas CSS px @param {{ width: number, height: number }} size
 * @returns {import('../view/camera.js').Margins} CSS px, ≥ 0
 */
export function coveredEdges(boxes, size) {
  /** @type {import('../view/camera.js').Margins} */
  const m = { ...UNCOVERED };
  for (const b of boxes) {
    if (inLowerHalf(b, size)) m.bottom = Math.max(m.bottom, size.height - b.top);
    else m.top = Math.max(m.top, b.bottom);
  }
  return m;
}

/**
 * Whether a box lies along the bottom edge rather than the top (its middle below the canvas's):
 * it covers the bottom, and a point is moved above it, not below.
 * @param {Box} b canvas CSS px @param {{ height: number }} size CSS px
 */
export const inLowerHalf = (b, size) => b.top + b.bottom > size.height;
