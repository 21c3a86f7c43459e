/**
 * How the renderer maps the world onto the canvas: screen = world · zoom + offset, in CSS px.
 * Paths are built in world units under this transform and stroked after it is undone, so the
 * curve follows the camera while its line width, dashes, handles and labels keep their size on
 * screen; markers and words are placed at mapped points and drawn at their own size.
 *
 * @typedef {{ zoom: number, ox: number, oy: number, rx: number, ry: number }} Lens zoom: screen
 *   px per world unit; ox, oy: where the world's origin is on the canvas, CSS px; rx, ry: the
 *   world point paths are built relative to (the camera's centre), see worldPath
 */

/** World = screen: what an uncamera'd frame (an export, a test) draws with. */
export const IDENTITY_LENS = Object.freeze({ zoom: 1, ox: 0, oy: 0, rx: 0, ry: 0 });

/**
 * The lens of a camera on a canvas.
 * @param {import('../view/camera.js').Camera} camera @param {number} width CSS px @param {number} height CSS px
 * @returns {Lens}
 */
export function lensOf(camera, width, height) {
  const { zoom } = camera;
  return { zoom, ox: width / 2 - camera.x * zoom, oy: height / 2 - camera.y * zoom, rx: camera.x, ry: camera.y };
}

/**
 * Builds a path in world units: `build(rx, ry)` calls beginPath, moveTo, lineTo… with world
 * coordinates minus (rx, ry). The caller strokes or fills afterwards, in screen units. The
 * subtraction is done here in doubles, because the canvas keeps path points as 32-bit floats:
 * at x ≈ 10⁶ a float steps by 0.06, 3 px at 50×, and the curve would miss its own points.
 * Relative to the camera's centre, the values are small wherever the view is. At the identity
 * the transform is skipped (it would change nothing but cost a save and a restore per chunk).
 * @param {CanvasRenderingContext2D} ctx @param {Lens} lens
 * @param {(rx: number, ry: number) => void} build
 */
export function worldPath(ctx, lens, build) {
  if (lens.zoom === 1 && lens.ox === 0 && lens.oy === 0) {
    build(0, 0);
    return;
  }
  ctx.save();
  ctx.transform(lens.zoom, 0, 0, lens.zoom, lens.ox + lens.rx * lens.zoom, lens.oy + lens.ry * lens.zoom);
  build(lens.rx, lens.ry);
  // The path survives the restore (it is not part of the drawing state), already transformed.
  ctx.restore();
}
