/**
 * The camera: which part of the world the canvas shows. World units are CSS px at zoom 1; the
 * camera names the world point at the canvas's centre and the zoom (screen px per world unit).
 * Pure functions of plain numbers, no DOM: the editor, the renderer and the tests share them.
 *
 * @typedef {{ x: number, y: number, zoom: number }} Camera
 * @typedef {{ width: number, height: number }} Size the canvas in CSS px, both > 0
 * @typedef {{ x: number, y: number }} Point
 * @typedef {{ minX: number, minY: number, maxX: number, maxY: number }} Bounds world units
 * @typedef {{ top: number, right: number, bottom: number, left: number }} Margins CSS px per side
 */

/** The zoom range: 0.05× (20 world units a pixel) to 50×. */
export const ZOOM = Object.freeze({ min: 0.05, max: 50 });

/** The camera of a new canvas: world = screen, origin at the top-left. @param {Size} size @returns {Camera} */
export function identityCamera(size) {
  return { x: size.width / 2, y: size.height / 2, zoom: 1 };
}

/**
 * A world point on the canvas.
 * @param {Camera} camera @param {Size} size @param {Point} p world units
 * @returns {Point} CSS px from the canvas's top-left
 */
export function toScreen(camera, size, p) {
  return { x: (p.x - camera.x) * camera.zoom + size.width / 2, y: (p.y - camera.y) * camera.zoom + size.height / 2 };
}

/**
 * The world point under a canvas point.
 * @param {Camera} camera @param {Size} size @param {Point} s CSS px from the canvas's top-left
 * @returns {Point} world units
 */
export function toWorld(camera, size, s) {
  return { x: (s.x - size.width / 2) / camera.zoom + camera.x, y: (s.y - size.height / 2) / camera.zoom + camera.y };
}

/**
 * Zooms by `factor` about a canvas point: the world point under it stays under it. The zoom is
 * clamped to ZOOM, and the point stays fixed at the clamped zoom too.
 * @param {Camera} camera @param {Size} size @param {Point} at CSS px @param {number} factor > 0
 * @returns {Camera}
 */
export function zoomAbout(camera, size, at, factor) {
  const zoom = clampZoom(camera.zoom * factor);
  const w = toWorld(camera, size, at);
  // Solve toScreen(next, w) = at for the centre.
  return { x: w.x - (at.x - size.width / 2) / zoom, y: w.y - (at.y - size.height / 2) / zoom, zoom };
}

/**
 * Moves the view with the pointer: a drag of (dx, dy) screen px moves the world with it.
 * @param {Camera} camera @param {number} dx CSS px @param {number} dy CSS px
 * @returns {Camera}
 */
export function panBy(camera, dx, dy) {
  return { x: camera.x - dx / camera.zoom, y: camera.y - dy / camera.zoom, zoom: camera.zoom };
}

/**
 * The smallest box holding every point, or null for none.
 * @param {ReadonlyArray<Point>} points world units
 * @returns {Bounds | null}
 */
export function pointBounds(points) {
  if (points.length === 0) return null;
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (const p of points) {
    if (p.x < minX) minX = p.x;
    if (p.x > maxX) maxX = p.x;
    if (p.y < minY) minY = p.y;
    if (p.y > maxY) maxY = p.y;
  }
  return { minX, minY, maxX, maxY };
}

/**
 * The camera that shows `bounds` whole, `margin` screen px from the edges, centred between the
 * margins, at the largest zoom that does, up to `maxZoom` (1 by default: a path brought in is
 * shown at most at its natural size; Fit on demand passes ZOOM.max). A box with no extent keeps
 * maxZoom. Margins of their own per side keep the box clear of what lies over the canvas there
 * (the view's buttons at the bottom).
 * @param {Bounds} bounds @param {Size} size @param {number | Margins} [margin] CSS px, ≥ 0
 * @param {number} [maxZoom] the largest zoom to choose
 * @returns {Camera}
 */
export function fitCamera(bounds, size, margin = 40, maxZoom = 1) {
  const m = margins(margin);
  const w = Math.max(1, size.width - m.left - m.right);
  const h = Math.max(1, size.height - m.top - m.bottom);
  const spanX = bounds.maxX - bounds.minX;
  const spanY = bounds.maxY - bounds.minY;
  const zoom = clampZoom(Math.min(maxZoom, spanX > 0 ? w / spanX : Infinity, spanY > 0 ? h / spanY : Infinity));
  // The box's centre goes to the middle of the room between the margins, not of the canvas.
  const x = (bounds.minX + bounds.maxX) / 2 - (m.left - m.right) / 2 / zoom;
  const y = (bounds.minY + bounds.maxY) / 2 - (m.top - m.bottom) / 2 / zoom;
  return { x, y, zoom };
}

/**
 * Whether `bounds` is on the canvas whole, at least `margin` screen px inside every edge.
 * @param {Camera} camera @param {Size} size @param {Bounds} bounds @param {number | Margins} [margin] CSS px
 */
export function showsWhole(camera, size, bounds, margin = 0) {
  const m = margins(margin);
  const a = toScreen(camera, size, { x: bounds.minX, y: bounds.minY });
  const b = toScreen(camera, size, { x: bounds.maxX, y: bounds.maxY });
  return a.x >= m.left && a.y >= m.top && b.x <= size.width - m.right && b.y <= size.height - m.bottom;
}

/**
 * The camera moved the least that brings `bounds` inside the room `margin` leaves on the canvas,
 * at the same zoom: a box already inside keeps the camera as it is; on an axis where the box is
 * larger than the room, it is centred in the room.
 * @param {Camera} camera @param {Size} size @param {Bounds} bounds world units
 * @param {number | Margins} [margin] CSS px
 * @returns {Camera}
 */
export function panToShow(camera, size, bounds, margin = 0) {
  const m = margins(margin);
  const a = toScreen(camera, size, { x: bounds.minX, y: bounds.minY });
  const b = toScreen(camera, size, { x: bounds.maxX, y: bounds.maxY });
  /** Screen px to move the box by on one axis. @param {number} lo @param {number} hi @param {number} from @param {number} to */
  const need = (lo, hi, from, to) => {
    if (hi - lo > to - from) return (from + to) / 2 - (lo + hi) / 2;
    return lo < from ? from - lo : hi > to ? to - hi : 0;
  };
  const dx = need(a.x, b.x, m.left, size.width - m.right);
  const dy = need(a.y, b.y, m.top, size.height - m.bottom);
  return dx === 0 && dy === 0 ? camera : panBy(camera, dx, dy);
}

/** One margin for every side, or the sides' own. @param {number | Margins} margin @returns {Margins} */
function margins(margin) {
  return typeof margin === 'number' ? { top: margin, right: margin, bottom: margin, left: margin } : margin;
}

/** @param {number} zoom */
function clampZoom(zoom) {
  return Math.min(ZOOM.max, Math.max(ZOOM.min, zoom));
}

/**
 * Widens `bounds` to hold the points of a flat [x0, y0, x1, y1, …] array (a Bézier form: its
 * control points hold the curve, which a Cardinal curve's own points need not).
 * @param {Bounds | null} bounds @param {ArrayLike<number>} xy world units
 * @returns {Bounds | null} a new box, or null when both are empty
 */
export function growBounds(bounds, xy) {
  if (xy.length < 2) return bounds;
  let { minX, minY, maxX, maxY } = bounds ?? { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (let i = 0; i + 1 < xy.length; i += 2) {
    const x = xy[i];
    const y = xy[i + 1];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return { minX, minY, maxX, maxY };
}

/**
 * The part of the world the canvas shows.
 * @param {Camera} camera @param {Size} size
 * @returns {{ x: number, y: number, width: number, height: number }} its top-left and size, world units
 */
export function visibleWorld(camera, size) {
  const a = toWorld(camera, size, { x: 0, y: 0 });
  return { x: a.x, y: a.y, width: size.width / camera.zoom, height: size.height / camera.zoom };
}
