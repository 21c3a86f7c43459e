import { validateCarSettings } from '../car/carState.js';
import { checkCamera } from '../state/cameraSetting.js';
import { checkOption, serialize, show, validateView } from '../state/document.js';
import { checkTiming, DEFAULT_TIMING, KNOT_SPEED } from '../state/timingSettings.js';

/**
 * `window.cardinal`: a small scripting handle for the devtools console and the browser tests.
 * Reads are plain copies; writes go through the same validated, undoable actions as the UI.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {{ loadExample: (name: string) => void, list: () => object[], openRecent: (index: number) => void }} deps.work
 *   replacing the work: an example, a Recent entry (list: the Recent list, newest first)
 * @param {{ shareLink: () => string }} deps.links
 * @param {Pick<ReturnType<typeof import('./fileActions.js').createFileActions>, 'makeFile' | 'fitPath' | 'applyFit'>} [deps.files]
 *   the exports and imports (src/ui/fileActions.js)
 * @param {{ drivable: () => boolean, report: () => Record<string, unknown> }} deps.car whether the
 *   path has a length to drive, and the car as getState() reports it
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 */
export function createAutomation({ store, work, links, car, camera, files }) {
  const canPlay = car.drivable;
  return Object.freeze({
    /** @returns {Record<string, unknown>} a plain, detached copy of the state */
    getState() {
      const { doc, view, selected, selection, hoverSegment } = store.getState();
      const { format: _format, version: _version, view: shown, ...rest } = serialize(doc, view);
      const { camera: _saved, ...display } = shown;
      return structuredClone({
        ...rest,
        view: display,
        camera: { ...camera.current() },
        selected,
        selection,
        hoverSegment,
        canUndo: store.canUndo(),
        canRedo: store.canRedo(),
        car: car.report(),
      });
    },
    /**
     * Applies a validated change as one undoable edit. Throws, changing nothing, when invalid.
     * @param {Record<string, unknown>} partial any curve option (CURVE_OPTIONS: curve, tension, grain,
     *   closed, ends, alpha), points ({x, y} with a point's own `tension` where it has one),
     *   view: {…} (VIEW_OPTIONS), car: {…} (CAR_SETTINGS, fraction, playing, and timing: a profile
     *   as getState().car.timing gives it, or any TIMING_SETTINGS; `speed` is timing.speed), camera: {x, y, zoom}
     *   (the world point at the canvas's centre and the zoom: a view setting, not an edit)
     */
    setState(partial) {
      if (!partial || typeof partial !== 'object') throw new TypeError('setState expects an object');
      const { view: viewPart, car, camera: topCamera, ...docPart } = /** @type {Record<string, unknown>} */ (partial);
      // A camera inside `view` is checked as strictly as one beside it (validateView would drop a bad one).
      const { camera: viewCamera, ...view } = /** @type {Record<string, unknown>} */ (viewPart ?? {});
      const cam = topCamera ?? viewCamera;
      const { playing, fraction, speed, timing, ...carSettings } = /** @type {Record<string, unknown>} */ (car ?? {});
      // Validate everything before changing anything.
      validateCarSettings(carSettings);
      const hasDoc = Object.keys(docPart).length > 0;
      const current = store.getState().doc;
      const candidate = /** @type {Record<string, any>} */ ({ ...current, ...docPart });
      // A timing beside the points changes the settings it names and keeps the rest, as car.timing does.
      if (docPart.timing && typeof docPart.timing === 'object' && !Array.isArray(docPart.timing)) {
        candidate.timing = { ...current.timing, ...docPart.timing };
      }
      const timingPatch = timingChange(timing, speed, candidate);
      // null (a view copied with no camera in it) leaves the view where it is.
      const nextCamera = cam === undefined || cam === null ? null : checkCamera(cam);
      if (fraction !== undefined && (typeof fraction !== 'number' || !(fraction >= 0 && fraction <= 1))) {
        throw new Error(`car.fraction must be a number in [0, 1], got ${show(fraction)}`);
      }
      // A change of the curve and of the timing together is one edit.
      if (hasDoc) store.actions.loadDoc(timingPatch ? withTiming(candidate, timingPatch) : candidate);
      else if (timingPatch) store.actions.setTiming(timingPatch, false);
      if (viewPart && typeof viewPart === 'object')
        store.actions.setView(validateView({ ...store.getState().view, ...view, camera: store.getState().view.camera }));
      if (nextCamera) store.actions.setCamera(nextCamera);
      if (Object.keys(carSettings).length > 0) store.actions.setCar(carSettings);
      if (fraction !== undefined) store.actions.scrubCar(/** @type {number} */ (fraction));
      if (playing === true && canPlay()) store.actions.play();
      if (playing === false) store.actions.pause();
    },
    /** @param {{x: number, y: number}} p world units @returns {{x: number, y: number}} canvas CSS px from its top-left */
    toScreen: (p) => camera.toScreen(p),
    /** @param {{x: number, y: number}} p canvas CSS px from its top-left @returns {{x: number, y: number}} world units */
    toWorld: (p) => camera.toWorld(p),
    /** Shows the whole path (the Fit button, F). */
    fit: () => camera.fit(),
    /** @param {string} name road | loop | racetrack | zigzag */
    loadExample(name) {
      work.loadExample(name);
    },
    /** @returns {object[]} the Recent list, newest first: { savedAt (ms since 1970), points (count), reason, tension, closed } */
    recent: () => structuredClone(work.list()),
    /** Reopens Recent entry `index` (0 = newest) as one undoable edit. @param {number} index */
    openRecent(index) {
      work.openRecent(index);
    },
    /**
     * The current work as export `name` makes it: { filename, mime, text } (bytes for PNG).
     * @param {string} name json | svg | png | css | share
     * @param {Record<string, unknown>} [options] the format's own: for css { page (default true),
     *   selector (a snippet's, '.car'), loop (the car's), size (px) }
     */
    exportAs: async (name, options) => {
      if (!files) throw new Error('exports are not available here');
      const file = await files.makeFile(name, options);
      return file && typeof file === 'object' && 'bytes' in file ? file : structuredClone(file);
    },
    /**
     * An SVG path's first subpath becomes the work's points: the fewest knots whose curve (the
     * work's τ, ends, α) stays within the tolerance of it, closed when it ends in Z; one
     * undoable edit (the previous work goes to Recent, the view fits the new one). Throws, changing nothing, for a bad path or tolerance, or too many knots.
     * @param {string} d SVG path data, e.g. 'M0 0 C 50 0 50 100 100 100'
     * @param {{ tolerance?: number }} [options] px, in [0.05, 100], 1 by default
     * @returns {Promise<{ knots: number, maxDeviation: number }>} maxDeviation px: an upper bound
     */
    importPath: async (d, options) => {
      if (!files) throw new Error('imports are not available here');
      const fit = files.fitPath(d, options);
      files.applyFit(fit, 'path', { tolerance: Number(options?.tolerance ?? 1) });
      return { knots: fit.knots, maxDeviation: fit.maxDeviation };
    },
    /** @returns {string} the share link of the current work (the address bar is left alone) */
    shareLink: () => links.shareLink(),
    play: () => {
      if (canPlay()) store.actions.play();
    },
    pause: () => store.actions.pause(),
    undo: () => store.actions.undo(),
    redo: () => store.actions.redo(),
  });
}

/**
 * What setState's `car.timing` and `car.speed` ask of the timing, checked (throws, changing
 * nothing, when invalid): a profile ({ kind: 'keys', speeds } gives each point its speed) or
 * settings, merged over the document's.
 * @param {unknown} timing @param {unknown} speed
 * @param {Record<string, any>} doc the document it will apply to (points, timing), not yet checked
 * @returns {Record<string, unknown> | null} the patch for setTiming, or null for none
 */
function timingChange(timing, speed, doc) {
  if (timing === undefined && speed === undefined) return null;
  if (timing !== undefined && (timing === null || typeof timing !== 'object' || Array.isArray(timing))) {
    throw new TypeError(`car.timing must be an object, got ${show(timing)}`);
  }
  const { speeds, ...fields } = /** @type {Record<string, unknown>} */ (timing ?? {});
  const patch = { ...fields, ...(speed !== undefined ? { speed } : {}) };
  checkTiming(patch, undefined, 'car.timing');
  if (speeds !== undefined) {
    const n = Array.isArray(doc.points) ? doc.points.length : 0;
    if (!Array.isArray(speeds) || speeds.length !== n)
      throw new TypeError(`car.timing.speeds must be a list of ${n} speeds, got ${show(speeds)}`);
    speeds.forEach((v, i) => checkOption(KNOT_SPEED, v, `car.timing.speeds[${i}]`));
  }
  return { ...patch, ...(speeds !== undefined ? { speeds } : {}) };
}

/**
 * A document candidate with a timing patch applied: settings over its own, speeds onto its points.
 * @param {Record<string, any>} doc @param {Record<string, unknown>} patch
 */
function withTiming(doc, patch) {
  const { speeds, ...fields } = patch;
  const timing = { ...(doc.timing ?? {}), ...fields };
  /** @param {unknown} p @param {number} i */
  const withSpeed = (p, i) => {
    // [x, y] points take their speed as {x, y, speed}; a speed that is the timing's anyway stays the timing's.
    const point = /** @type {Record<string, unknown>} */ (Array.isArray(p) ? { x: p[0], y: p[1] } : p);
    const speed = /** @type {unknown[]} */ (speeds)[i];
    return point.speed === undefined && speed === (timing.speed ?? DEFAULT_TIMING.speed) ? point : { ...point, speed };
  };
  const points = Array.isArray(speeds) ? doc.points.map(withSpeed) : doc.points;
  return { ...doc, points, timing };
}
