import { drawControlPoints, drawSamples } from './drawPoints.js';
import { drawCurve, drawGhosts, drawSegmentHighlight } from './drawCurve.js';
import { drawHandles, drawPhantoms, drawPolygon, drawTangents } from './drawGuides.js';
import { THEME } from './theme.js';
import { drawCar } from './drawCar.js';
import { carPose } from '../car/carPose.js';

/**
 * @typedef {object} Frame
 * @property {number} width CSS px
 * @property {number} height CSS px
 * @property {(key: string, vars?: Record<string, string | number>) => string} t translations
 * @property {(CanvasImageSource & { complete?: boolean, naturalWidth?: number }) | null} [carImage]
 *   the car's picture, drawn only once loaded
 */

/**
 * Draws one frame. Reads the state and the derived data; changes neither, and never touches
 * the DOM: the context may be a canvas's, an offscreen one or a recording fake. The caller
 * has set the device-pixel transform.
 * @param {CanvasRenderingContext2D} ctx
 * @param {import('../state/store.js').State} state
 * @param {import('../state/derive.js').Derived} derived
 * @param {Frame} frame
 */
export function render(ctx, state, derived, frame) {
  const { view, doc, selected, hoverSegment } = state;
  ctx.fillStyle = THEME.background;
  ctx.fillRect(0, 0, frame.width, frame.height);
  if (derived.ghosts)
    drawGhosts(ctx, derived.ghosts, (tension) => frame.t('legend.tension', { tension: tension.toFixed(2) }), frame.width);
  if (view.showPolygon) drawPolygon(ctx, doc.points, derived.spline.closed);
  if (hoverSegment >= 0) drawSegmentHighlight(ctx, derived.bezier, hoverSegment);
  drawCurve(ctx, derived, view.drawMode);
  if (view.showHandles) drawHandles(ctx, derived.bezier);
  if (view.showTangents) drawTangents(ctx, derived);
  if (view.showPhantoms) drawPhantoms(ctx, derived, frame.t('canvas.phantom'));
  if (view.showSamples) drawSamples(ctx, derived.samples);
  drawControlPoints(ctx, doc.points, selected);
  if (view.showCar && state.car && frame.carImage && derived.path.length > 0) {
    drawCar(ctx, frame.carImage, carPose(state.car, derived.path), state.car.size);
  }
  if (doc.points.length === 0) {
    ctx.fillStyle = THEME.label;
    ctx.font = '16px system-ui, "Noto Sans CJK SC", sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(frame.t('canvas.empty'), frame.width / 2, frame.height / 2);
    ctx.textAlign = 'start';
  }
}
