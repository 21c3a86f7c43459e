import { drawControlPoints, drawSamples } from './drawPoints.js';
import { drawCurve, drawGhostLegend, drawGhosts, drawSegmentHighlight, strokeSamples } from './drawCurve.js';
import { drawPointNumbers } from './drawPointNumbers.js';
import { drawOwnTension } from './drawOwnTension.js';
import { drawHandles, drawPhantomLabels, drawPhantoms, drawPolygon, drawTangents } from './drawGuides.js';
import { THEME } from './theme.js';
import { drawCar } from './drawCar.js';
import { carPose } from '../car/carPose.js';
import { identityCamera } from '../view/camera.js';
import { IDENTITY_LENS, lensOf } from './lens.js';
import { drawGrid } from './drawGrid.js';
import { drawStroke } from './drawStroke.js';
import { drawSelectionBox } from './drawSelectionBox.js';
import { drawSnapGuides } from './drawSnapGuides.js';
import { drawTimeTicks } from './drawTimeTicks.js';
import { drawSpeedColours } from './drawSpeedColours.js';
import { drawKnotSpeeds, knotPlaces } from './drawKnotSpeeds.js';

/**
 * @typedef {object} Frame
 * @property {number} width CSS px
 * @property {number} height CSS px
 * @property {(key: string, vars?: Record<string, string | number>) => string} t translations
 * @property {(CanvasImageSource & { complete?: boolean, naturalWidth?: number }) | null} [carImage]
 *   the car's picture, drawn only once loaded
 * @property {boolean} [grainPreview] the grain is being changed: show the samples and their
 *   polyline over the exact curve, so that the slider's effect is visible
 * @property {import('../view/camera.js').Camera | null} [camera] what part of the world to show;
 *   without one, world = canvas CSS px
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
  const { view, doc, hoverSegment } = state;
  const lens = frame.camera ? lensOf(frame.camera, frame.width, frame.height) : IDENTITY_LENS;
  ctx.fillStyle = THEME.background;
  ctx.fillRect(0, 0, frame.width, frame.height);
  if (view.showGrid) drawGrid(ctx, frame.camera ?? identityCamera(frame), frame.width, frame.height);
  if (derived.ghosts) drawGhosts(ctx, derived.ghosts, lens);
  if (view.showPolygon) drawPolygon(ctx, doc.points, derived.spline.closed, lens);
  if (hoverSegment >= 0) drawSegmentHighlight(ctx, derived.bezier, hoverSegment, lens);
  drawCurve(ctx, derived, view.drawMode, lens);
  // The timing drawn on the path; the lab's stepping follows no timing.
  const timed = state.car?.mode !== 'lab' && derived.path.length > 0;
  if (timed && view.showSpeed) drawSpeedColours(ctx, derived.speedPieces(), lens, { label: frame.t('legend.speed') });
  if (timed && view.showTimeTicks) {
    const label = (/** @type {number} */ seconds) => frame.t('canvas.seconds', { value: seconds });
    drawTimeTicks(ctx, derived.timeTicks(view.tickStep), lens, label);
  }
  if (frame.grainPreview && view.drawMode !== 'polyline') {
    ctx.strokeStyle = THEME.samples;
    ctx.lineWidth = 1.5;
    strokeSamples(ctx, derived.samples, lens);
  }
  if (view.showHandles) drawHandles(ctx, derived.bezier, lens);
  if (view.showTangents) drawTangents(ctx, derived, lens);
  // The natural spline has no phantom points (its ends are P″ = 0), and only the Cardinal reads τ.
  const phantoms = view.showPhantoms && doc.curve !== 'natural';
  if (phantoms) drawPhantoms(ctx, derived, lens);
  if (view.showSamples || frame.grainPreview) drawSamples(ctx, derived.samples, lens);
  if (state.guides.length > 0) drawSnapGuides(ctx, state.guides, lens);
  drawControlPoints(ctx, doc.points, state.selection, lens);
  if (state.box) drawSelectionBox(ctx, state.box, lens);
  if (state.stroke) drawStroke(ctx, state.stroke, lens);
  if (view.showCar && state.car && frame.carImage && derived.path.length > 0) {
    drawCar(ctx, frame.carImage, carPose(state.car, derived.path), state.car.size, lens);
  }
  // Words last: nothing drawn may hide a label.
  if (phantoms) drawPhantomLabels(ctx, derived, frame.t('canvas.phantom'), lens);
  if (view.showNumbers) drawPointNumbers(ctx, doc.points, lens);
  if (derived.spline.knots.tension && doc.curve === 'cardinal') drawOwnTension(ctx, doc.points, lens);
  if (doc.timing.kind === 'keys' && state.car?.mode !== 'lab') {
    const label = (/** @type {number} */ speed) => frame.t('canvas.speed', { value: speed });
    drawKnotSpeeds(ctx, knotPlaces(doc.points, derived.spline), doc.timing.speed, lens, label);
  }
  if (derived.ghosts) {
    const label = (/** @type {number} */ tension) => frame.t('legend.tension', { tension: tension.toFixed(2) });
    const tensions = derived.ghosts.map((g) => g.tension);
    drawGhostLegend(ctx, tensions, label, frame.t('legend.current', { tension: doc.tension.toFixed(2) }), frame.width);
  }
  if (doc.points.length === 0) {
    ctx.fillStyle = THEME.label;
    ctx.font = '16px system-ui, "Noto Sans CJK SC", sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(frame.t('canvas.empty'), frame.width / 2, frame.height / 2);
    ctx.textAlign = 'start';
  }
}
