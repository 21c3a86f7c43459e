import { formatGridLabel } from '../view/grid.js';

/**
 * @typedef {object} PlotScale a plot's mapping from its values to canvas CSS px
 * @property {(v: number) => number} x @property {(v: number) => number} y
 * @property {(px: number) => number} xValue the value under a canvas x (the inverse of x)
 * @property {{ left: number, top: number, right: number, bottom: number }} box the inner area, px
 * @property {{ min: number, max: number, step: number }} xAxis @property {{ min: number, max: number, step: number }} yAxis
 */

/**
 * The 1-2-5 step that puts at most `count` ticks across a span.
 * @param {number} span > 0 @param {number} count ticks, ≥ 1 @returns {number}
 */
export function niceStep(span, count) {
  if (!(span > 0) || !Number.isFinite(span)) return 1;
  const raw = span / Math.max(1, count);
  const p = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5]) if (m * p >= raw * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/**
 * The scale of a plot of size `frame` whose axes run over [xMin, xMax] and [yMin, yMax], each
 * widened to whole ticks; ticks are about 50 px apart across and 28 px up.
 * @param {{ width: number, height: number }} frame CSS px
 * @param {{ left: number, right: number, top: number, bottom: number }} margin CSS px
 * @param {[number, number]} xs @param {[number, number]} ys ranges, min ≤ max
 * @returns {PlotScale}
 */
export function plotScale(frame, margin, xs, ys) {
  const box = { left: margin.left, top: margin.top, right: frame.width - margin.right, bottom: frame.height - margin.bottom };
  const xAxis = axis(xs, (box.right - box.left) / 50);
  const yAxis = axis(ys, (box.bottom - box.top) / 28);
  const sx = (box.right - box.left) / (xAxis.max - xAxis.min);
  const sy = (box.bottom - box.top) / (yAxis.max - yAxis.min);
  return {
    x: (v) => box.left + (v - xAxis.min) * sx,
    y: (v) => box.bottom - (v - yAxis.min) * sy,
    xValue: (px) => xAxis.min + (px - box.left) / sx,
    box,
    xAxis,
    yAxis,
  };
}

/** @param {[number, number]} range @param {number} count */
function axis([min, max], count) {
  const span = max > min ? max - min : Math.max(1, Math.abs(max));
  const step = niceStep(span, Math.max(1, Math.floor(count)));
  const lo = Math.floor(min / step + 1e-9) * step;
  const hi = Math.max(lo + step, Math.ceil(max / step - 1e-9) * step);
  return { min: lo, max: hi, step };
}

/**
 * Draws a plot's background, grid, axes, tick labels, axis names and title.
 * @param {CanvasRenderingContext2D} ctx @param {{ width: number, height: number }} frame
 * @param {PlotScale} scale @param {{ title: string, x: string, y: string }} text axis names with units
 * @param {typeof import('./theme.js').THEME.plot} look
 */
export function drawAxes(ctx, frame, scale, text, look) {
  const { box, xAxis, yAxis } = scale;
  ctx.fillStyle = look.background;
  ctx.fillRect(0, 0, frame.width, frame.height);
  ctx.font = look.font;
  ctx.lineWidth = 1;
  ctx.fillStyle = look.text;
  ctx.textBaseline = 'top';
  ctx.textAlign = 'center';
  for (let k = 0, v = xAxis.min; v <= xAxis.max + xAxis.step * 1e-9; k++, v = xAxis.min + k * xAxis.step) {
    line(ctx, scale.x(v), box.top, scale.x(v), box.bottom, look.gridLine);
    ctx.fillText(tickLabel(v, xAxis.step), scale.x(v), box.bottom + 3);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let k = 0, v = yAxis.min; v <= yAxis.max + yAxis.step * 1e-9; k++, v = yAxis.min + k * yAxis.step) {
    line(ctx, box.left, scale.y(v), box.right, scale.y(v), look.gridLine);
    ctx.fillText(tickLabel(v, yAxis.step), box.left - 4, scale.y(v));
  }
  line(ctx, box.left, box.top, box.left, box.bottom, look.axis);
  line(ctx, box.left, box.bottom, box.right, box.bottom, look.axis);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'bottom';
  ctx.fillText(text.x, box.right, frame.height - 1);
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(`${text.title} · ${text.y}`, 2, 2);
}

/** @param {CanvasRenderingContext2D} ctx @param {number} x0 @param {number} y0 @param {number} x1 @param {number} y1 @param {string} colour */
function line(ctx, x0, y0, x1, y1, colour) {
  ctx.strokeStyle = colour;
  ctx.beginPath();
  ctx.moveTo(Math.round(x0) + 0.5, Math.round(y0) + 0.5);
  ctx.lineTo(Math.round(x1) + 0.5, Math.round(y1) + 0.5);
  ctx.stroke();
}

/**
 * A plot's tick label: the grid's rule for decimals, with a typographic minus (U+2212), which
 * is as wide as a plus and not a hyphen.
 * @param {number} value @param {number} step > 0 @returns {string}
 */
export const tickLabel = (value, step) => formatGridLabel(value, step).replace('-', '−');
