import { drawControlPoints, drawSamples } from './drawPoints.js';
import { drawCurve, drawGhosts, drawLegend, drawSegmentHighlight, strokeSamples, tensionRows } from './drawCurve.js';
import { drawChangedSegments, drawFamilyGhosts } from './drawFamilyGhosts.js';
import { drawComb, drawJointMarks } from './drawComb.js';
import { drawParamTicks } from './drawParamTicks.js';
import { drawPointNumbers } from './drawPointNumbers.js';
import { drawOwnValues } from './drawOwnValues.js';
import { KNOT_OPTIONS } from '../spline/index.js';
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
 * @property {readonly number[] | null} [changed] the segments a drag under way has changed
 *   (compare families), highlighted and counted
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
  renderBelowCar(ctx, state, derived, frame);
  renderCar(ctx, state, derived, frame);
  renderAboveCar(ctx, state, derived, frame);
}

/** What a frame shows of the world: its lens. @param {Frame} frame */
const lensOfFrame = (frame) => (frame.camera ? lensOf(frame.camera, frame.width, frame.height) : IDENTITY_LENS);

/**
 * The picture under the car: background, grid, overlays, the curve and its guides, the points.
 * Nothing here depends on where the car is, so a playing car can draw it once (sceneLayers).
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/store.js').State} state
 * @param {import('../state/derive.js').Derived} derived @param {Frame} frame
 */
export function renderBelowCar(ctx, state, derived, frame) {
  const { view, doc, hoverSegment } = state;
  const lens = lensOfFrame(frame);
  // Every frame starts from the same strokes: the curve's round joins and caps, which the draws
  // below leave set. Without this, a new context's first frame (the page's first, an export, a
  // layer) drew the dashed polygon with square dash ends and every later frame with round ones.
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  ctx.globalAlpha = 1;
  ctx.fillStyle = THEME.background;
  ctx.fillRect(0, 0, frame.width, frame.height);
  if (view.showGrid) drawGrid(ctx, frame.camera ?? identityCamera(frame), frame.width, frame.height);
  if (derived.ghosts) drawGhosts(ctx, derived.ghosts, lens);
  if (derived.familyGhosts) drawFamilyGhosts(ctx, derived.familyGhosts, lens);
  if (frame.changed && frame.changed.length > 0) drawChangedSegments(ctx, derived.bezier, frame.changed, lens);
  if (view.showComb) drawComb(ctx, derived.comb(), view.combScale, lens);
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
  if (view.showParam) {
    const ticks = derived.paramTicks();
    drawParamTicks(ctx, ticks.equalU, ticks.equalS, lens);
  }
  if (state.guides.length > 0) drawSnapGuides(ctx, state.guides, lens);
  drawControlPoints(ctx, doc.points, state.selection, lens);
  if (state.box) drawSelectionBox(ctx, state.box, lens);
  if (state.stroke) drawStroke(ctx, state.stroke, lens);
}

/**
 * Where the car is drawn, when it is shown and its picture has loaded: its centre in canvas CSS
 * px, its heading (radians) and its length and height in CSS px; null when it is not drawn.
 * @param {import('../state/store.js').State} state @param {import('../state/derive.js').Derived} derived
 * @param {Frame} frame
 * @returns {{ x: number, y: number, angle: number, length: number, height: number, pose: { x: number, y: number, angle: number } } | null}
 */
export function carPlacement(state, derived, frame) {
  const image = frame.carImage;
  if (!(state.view.showCar && state.car && image && derived.path.length > 0)) return null;
  if (image.complete === false || image.naturalWidth === 0) return null;
  const lens = lensOfFrame(frame);
  const pose = carPose(state.car, derived.path);
  const length = state.car.size * lens.zoom;
  const aspect =
    /** @type {number} */ (/** @type {any} */ (image).naturalHeight ?? 1) / /** @type {number} */ (image.naturalWidth ?? 2);
  return {
    x: pose.x * lens.zoom + lens.ox,
    y: pose.y * lens.zoom + lens.oy,
    angle: pose.angle,
    length,
    height: length * aspect,
    pose,
  };
}

/**
 * The car at its pose (nothing when carPlacement is null).
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/store.js').State} state
 * @param {import('../state/derive.js').Derived} derived @param {Frame} frame
 * @param {ReturnType<typeof carPlacement>} [placed] carPlacement's answer, when the caller has it
 */
export function renderCar(ctx, state, derived, frame, placed = carPlacement(state, derived, frame)) {
  if (placed) drawCar(ctx, /** @type {CanvasImageSource} */ (frame.carImage), placed.pose, state.car.size, lensOfFrame(frame));
}

/**
 * What is drawn over the car: the joint marks, then the words (nothing drawn may hide a label).
 * @param {CanvasRenderingContext2D} ctx @param {import('../state/store.js').State} state
 * @param {import('../state/derive.js').Derived} derived @param {Frame} frame
 */
export function renderAboveCar(ctx, state, derived, frame) {
  const { view, doc } = state;
  const lens = lensOfFrame(frame);
  // The joints where the heading jumps: over the points and the car, so that none hides one.
  if (view.showComb) drawJointMarks(ctx, derived.joints(), lens);
  // Words last: nothing drawn may hide a label.
  if (view.showPhantoms && doc.curve !== 'natural') drawPhantomLabels(ctx, derived, frame.t('canvas.phantom'), lens);
  if (view.showNumbers) drawPointNumbers(ctx, doc.points, lens);
  const own = ownRows(doc.curve, derived.spline.knots);
  if (own.length > 0) {
    const keys = doc.timing.kind === 'keys' && state.car?.mode !== 'lab';
    const taken = [...(view.showNumbers ? ['above-right'] : []), ...(keys ? ['below-left'] : [])];
    drawOwnValues(ctx, doc.points, own, lens, { closed: doc.closed, taken });
  }
  if (doc.timing.kind === 'keys' && state.car?.mode !== 'lab') {
    const label = (/** @type {number} */ speed) => frame.t('canvas.speed', { value: speed });
    drawKnotSpeeds(ctx, knotPlaces(doc.points, derived.spline), doc.timing.speed, lens, label);
  }
  const legend = legendRows(state, derived, frame);
  if (legend.length > 0) drawLegend(ctx, legend, frame.width);
  if (doc.points.length === 0) {
    ctx.fillStyle = THEME.label;
    ctx.font = '16px system-ui, "Noto Sans CJK SC", sans-serif';
    ctx.textAlign = 'center';
    ctx.fillText(frame.t('canvas.empty'), frame.width / 2, frame.height / 2);
    ctx.textAlign = 'start';
  }
}

/**
 * The per-knot options the family reads that some point has its own value of.
 * @param {string} curve @param {import('../spline/readPoints.js').Knots} knots
 * @returns {{ key: string, symbol: string }[]}
 */
function ownRows(curve, knots) {
  const read = KNOT_OPTIONS.filter(
    (r) => (!r.families || r.families.includes(curve)) && knots[/** @type {keyof typeof knots} */ (r.key)],
  );
  return read.map((r) => ({ key: r.key, symbol: /** @type {string} */ (r.symbol) }));
}

/**
 * The legend's rows for the overlays that are on: the compared tensions, the compared families
 * (and how many segments a drag has changed), the two kinds of ticks.
 * @param {import('../state/store.js').State} state @param {import('../state/derive.js').Derived} derived
 * @param {Frame} frame
 * @returns {import('./drawCurve.js').LegendRow[]}
 */
function legendRows(state, derived, frame) {
  const { doc, view } = state;
  const { t } = frame;
  /** @type {import('./drawCurve.js').LegendRow[]} */
  const rows = [];
  if (derived.ghosts) {
    const label = (/** @type {number} */ tension) => t('legend.tension', { tension: tension.toFixed(2) });
    const tensions = derived.ghosts.map((g) => g.tension);
    rows.push(...tensionRows(tensions, label, t('legend.current', { tension: doc.tension.toFixed(2) })));
  }
  if (derived.familyGhosts) {
    const name = (/** @type {string} */ curve) => t(`curve.${curve}`);
    rows.push({ text: t('legend.familyCurrent', { family: name(doc.curve) }), colour: THEME.curve, line: THEME.curveWidth });
    for (const g of derived.familyGhosts) {
      const colour = /** @type {Record<string, string>} */ (THEME.families)[g.curve];
      rows.push({
        text:
          g.same === null
            ? t('legend.family', { family: name(g.curve) })
            : t('legend.sameFamily', { family: name(g.curve), other: name(g.same) }),
        colour,
        line: THEME.ghostWidth + 0.5,
      });
    }
    if (frame.changed) {
      const text = t('legend.changed', { count: frame.changed.length, total: derived.spline.segments });
      rows.push({ text, colour: THEME.changed, line: THEME.curveWidth + 4 });
    }
  }
  if (view.showComb && derived.joints().length > 0) {
    rows.push({ text: t('legend.joints'), colour: THEME.comb.joint, line: 3 });
  }
  if (view.showParam) {
    rows.push({ text: t('legend.equalU'), colour: THEME.param.equalU, line: 2 * THEME.param.dot });
    rows.push({ text: t('legend.equalS'), colour: THEME.param.equalS, line: 2 });
  }
  return rows;
}
