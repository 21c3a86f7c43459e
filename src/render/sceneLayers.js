import { carPlacement, renderAboveCar, renderBelowCar, renderCar } from './render.js';

/**
 * A canvas the layers are drawn into, at a size in device px (a document's canvas, or an
 * OffscreenCanvas).
 * @typedef {(width: number, height: number) => HTMLCanvasElement | OffscreenCanvas} MakeCanvas
 */

/** Device px around the car's bounding circle: its antialiased edge. */
const CAR_MARGIN = 2;

/**
 * Frames of a playing car over a picture drawn once. The picture under the car goes into a
 * layer whenever anything it shows changes; in the frames between, only the car moves, so only
 * the box it left and the box it entered are copied back from the layer, the car drawn, and
 * the words over it drawn again inside those boxes. Software rasterizing the whole picture
 * every frame was most of the playback's cost (the performance issue's profile: 413 ms of
 * 1 670 in 3 s). The words are drawn onto the canvas itself, not kept in a transparent layer:
 * Skia antialiases text on a transparent layer in grey and on an opaque canvas per subpixel,
 * and the words would change their look when the car starts. So the frames equal `render`'s,
 * pixel for pixel (tested in the browser).
 * @param {MakeCanvas} makeCanvas
 */
export function createSceneLayers(makeCanvas) {
  /** @type {HTMLCanvasElement | OffscreenCanvas | null} */
  let below = null;
  /** @type {unknown[] | null} */
  let key = null;
  /** @type {Box | null} where the car was drawn last, device px */
  let carBox = null;
  /** @type {ReturnType<typeof carPlacement>} */
  let carAt = null;

  return {
    /**
     * Draws a frame onto `ctx` (its canvas is width × dpr by height × dpr device px).
     * @param {CanvasRenderingContext2D} ctx
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     * @param {import('./render.js').Frame} frame
     * @param {{ dpr: number, lang: string }} extra device px per CSS px; the words' language
     */
    draw(ctx, state, derived, frame, { dpr, lang }) {
      const w = ctx.canvas.width;
      const h = ctx.canvas.height;
      const next = keyOf(state, derived, frame, dpr, lang, w, h);
      if (!below || below.width !== w || below.height !== h) below = makeCanvas(w, h);
      const placed = carPlacement(state, derived, frame);
      const box = placed ? boxOf(placed, dpr, w, h) : null;
      /** @type {Box} */
      let region;
      if (!key || !sameKey(key, next)) {
        const b = /** @type {CanvasRenderingContext2D} */ (below.getContext('2d'));
        b.setTransform(dpr, 0, 0, dpr, 0, 0);
        renderBelowCar(b, state, derived, frame);
        key = next;
        region = { x0: 0, y0: 0, x1: w, y1: h };
      } else {
        const moved = union(carBox, box);
        if (!moved || samePlace(placed, carAt)) return;
        region = moved;
      }
      carBox = box;
      carAt = placed;
      copy(ctx, below, region);
      ctx.save();
      ctx.beginPath();
      ctx.rect(region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0);
      ctx.clip();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      renderCar(ctx, state, derived, frame, placed);
      // The words over the car start from the state the picture under it left, as in render().
      copyState(/** @type {CanvasRenderingContext2D} */ (below.getContext('2d')), ctx);
      renderAboveCar(ctx, state, derived, frame);
      ctx.restore();
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    },
    /**
     * The layer is stale (the canvas was drawn some other way): it is let go, so that a stopped
     * car keeps no second canvas (11 MB at 1880 × 1440 device px), and the next draw makes and
     * draws a new one.
     */
    forget() {
      below = null;
      key = null;
      carBox = null;
      carAt = null;
    },
  };
}

/** @typedef {{ x0: number, y0: number, x1: number, y1: number }} Box device px, whole, x1 and y1 excluded */

/**
 * Everything the two layers show, compared item by item: the state but the car's motion, the
 * derived data, the canvas, the camera and the language.
 * @param {import('../state/store.js').State} state @param {import('../state/derive.js').Derived} derived
 * @param {import('./render.js').Frame} frame @param {number} dpr @param {string} lang
 * @param {number} w @param {number} h
 * @returns {unknown[]}
 */
function keyOf(state, derived, frame, dpr, lang, w, h) {
  const { camera } = frame;
  const image = frame.carImage;
  return [
    ...[state.doc, state.view, state.selection, state.hoverSegment, state.guides, state.box, state.stroke],
    ...[state.car?.mode, derived, frame.width, frame.height, dpr, w, h, lang, frame.grainPreview === true],
    ...[camera?.x, camera?.y, camera?.zoom, frame.changed ? frame.changed.join() : null],
    image ? image.complete !== false && image.naturalWidth !== 0 : false,
  ];
}

/**
 * Whether the car is drawn exactly where it was (nothing to draw).
 * @param {ReturnType<typeof carPlacement>} a @param {ReturnType<typeof carPlacement>} b
 */
const samePlace = (a, b) =>
  a === b || (a !== null && b !== null && a.x === b.x && a.y === b.y && a.angle === b.angle && a.length === b.length);

/** @param {unknown[]} a @param {unknown[]} b */
const sameKey = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);

/**
 * The car's box in device px: its bounding circle (any heading), widened by the antialiasing
 * margin and cut to the canvas; null when it is off the canvas.
 * @param {{ x: number, y: number, length: number, height: number }} placed CSS px
 * @param {number} dpr @param {number} w @param {number} h device px
 * @returns {Box | null}
 */
function boxOf(placed, dpr, w, h) {
  const r = (Math.hypot(placed.length, placed.height) / 2) * dpr + CAR_MARGIN;
  const x0 = Math.max(0, Math.floor(placed.x * dpr - r));
  const y0 = Math.max(0, Math.floor(placed.y * dpr - r));
  const x1 = Math.min(w, Math.ceil(placed.x * dpr + r));
  const y1 = Math.min(h, Math.ceil(placed.y * dpr + r));
  return x1 > x0 && y1 > y0 ? { x0, y0, x1, y1 } : null;
}

/** The box around two boxes (either may be null). @param {Box | null} a @param {Box | null} b */
function union(a, b) {
  if (!a || !b) return a ?? b;
  return { x0: Math.min(a.x0, b.x0), y0: Math.min(a.y0, b.y0), x1: Math.max(a.x1, b.x1), y1: Math.max(a.y1, b.y1) };
}

/**
 * Copies a region of a layer onto the canvas, pixel for pixel.
 * @param {CanvasRenderingContext2D} ctx @param {CanvasImageSource} layer @param {Box} r device px
 */
function copy(ctx, layer, r) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  const w = r.x1 - r.x0;
  const h = r.y1 - r.y0;
  ctx.drawImage(layer, r.x0, r.y0, w, h, r.x0, r.y0, w, h);
}

/** The drawing state render's later draws read without always setting it. */
const STATE = /** @type {const} */ ([
  'textBaseline',
  'textAlign',
  'lineJoin',
  'lineCap',
  'lineDashOffset',
  'globalAlpha',
  'font',
]);

/**
 * Gives `to` the drawing state of `from` (not the transform, which the caller sets).
 * @param {CanvasRenderingContext2D} from @param {CanvasRenderingContext2D} to
 */
function copyState(from, to) {
  for (const key of STATE) /** @type {any} */ (to)[key] = from[key];
  to.fillStyle = from.fillStyle;
  to.strokeStyle = from.strokeStyle;
  to.lineWidth = from.lineWidth;
  to.setLineDash(from.getLineDash());
}
