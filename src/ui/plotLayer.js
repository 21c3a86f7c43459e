/**
 * One plot's canvas drawn in two parts: a base (background, axes, the set profile) drawn again
 * only when what it shows changes, and what moves (the car's marker, the traced speeds) drawn
 * over a copy of it every frame. Drawing the axes and their words every frame was most of the
 * plots' cost while the car drives (the performance issue's profile).
 * @param {HTMLCanvasElement} canvas
 * @param {Window} win
 */
export function createPlotLayer(canvas, win) {
  /** @type {HTMLCanvasElement | null} */
  let base = null;
  /** @type {unknown[] | null} */
  let key = null;
  /** @type {import('../render/plotAxes.js').PlotScale | null} */
  let scale = null;
  return {
    /**
     * Draws the plot at its CSS size.
     * @param {{ width: number, height: number }} size CSS px, inside the border
     * @param {unknown[]} baseKey everything the base shows, compared item by item
     * @param {(ctx: CanvasRenderingContext2D, frame: { width: number, height: number }) => import('../render/plotAxes.js').PlotScale} drawBase
     * @param {(ctx: CanvasRenderingContext2D, scale: import('../render/plotAxes.js').PlotScale) => void} drawMoving
     * @returns {import('../render/plotAxes.js').PlotScale}
     */
    draw(size, baseKey, drawBase, drawMoving) {
      const width = size.width || 300;
      const height = size.height || 150;
      const dpr = win.devicePixelRatio || 1;
      const w = Math.round(width * dpr);
      const h = Math.round(height * dpr);
      if (canvas.width !== w) canvas.width = w;
      if (canvas.height !== h) canvas.height = h;
      const next = [w, h, dpr, ...baseKey];
      if (!base || !key || key.length !== next.length || !next.every((v, i) => v === key?.[i])) {
        base = base ?? /** @type {HTMLCanvasElement} */ (canvas.ownerDocument.createElement('canvas'));
        base.width = w;
        base.height = h;
        const b = /** @type {CanvasRenderingContext2D} */ (base.getContext('2d'));
        b.setTransform(dpr, 0, 0, dpr, 0, 0);
        scale = drawBase(b, { width, height });
        key = next;
      }
      const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.drawImage(base, 0, 0);
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      const drawn = /** @type {import('../render/plotAxes.js').PlotScale} */ (scale);
      drawMoving(ctx, drawn);
      return drawn;
    },
  };
}
