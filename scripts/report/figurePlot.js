// Runs in the figure page (imported from the dev server): a report plot's canvas, its axes
// drawn by the page's own plotAxes in the page's plot look, larger than a panel's plot.
import { drawAxes, plotScale } from '/src/render/plotAxes.js';
import { THEME } from '/src/render/theme.js';

/** A report plot, CSS px; drawn at twice that. */
const FRAME = Object.freeze({ width: 700, height: 300 });

/**
 * A canvas with a plot's background, grid, ticks and axis names for the given ranges.
 * @param {[number, number]} xs @param {[number, number]} ys value ranges, min ≤ max
 * @param {{ title: string, x: string, y: string }} text axis names with units
 * @returns {{ canvas: HTMLCanvasElement, ctx: CanvasRenderingContext2D, scale: import('../../src/render/plotAxes.js').PlotScale }}
 */
export function figurePlot(xs, ys, text) {
  const canvas = document.createElement('canvas');
  [canvas.width, canvas.height] = [FRAME.width * 2, FRAME.height * 2];
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  ctx.scale(2, 2);
  const look = {
    ...THEME.plot,
    font: '13px system-ui, "Noto Sans CJK SC", sans-serif',
    margin: { left: 50, right: 20, top: 24, bottom: 32 },
  };
  const scale = plotScale(FRAME, look.margin, xs, ys);
  drawAxes(ctx, FRAME, scale, text, look);
  ctx.font = look.font;
  return { canvas, ctx, scale };
}
