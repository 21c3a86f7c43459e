import { CAR_SETTINGS } from '../car/carState.js';
import { createRecent } from '../state/recent.js';
import { startState } from '../state/startState.js';
import { createStorage } from '../state/storage.js';
import { createStore } from '../state/store.js';
import { UserError, valueOf } from '../state/userError.js';
import { createAutomation } from './automation.js';
import { startAutosave } from './autosave.js';
import { attachCanvasInput } from './canvasInput.js';
import { createCarControls } from './carControls.js';
import { createCarMotion } from './carMotion.js';
import { coveredBoxes } from './coveredEdges.js';
import { createDrawFrame } from './drawFrame.js';
import { attachDropImport } from './dropImport.js';
import { errorText } from './errorText.js';
import { createFileActions } from './fileActions.js';
import { createFirstHint } from './firstHint.js';
import { createFrameScheduler } from './frameScheduler.js';
import { createGrainPreview } from './grainPreview.js';
import { createGuard } from './guard.js';
import { MESSAGES } from './i18n.js';
import { createLanguage } from './language.js';
import { createLinks } from './links.js';
import { createLiveChrome } from './liveChrome.js';
import { liveDerived } from './liveDerived.js';
import { pageElements } from './pageElements.js';
import { createPrefs } from './prefs.js';
import { recentDateFormat } from './recentPanel.js';
import { revealUndone } from './revealUndone.js';
import { createStage } from './stage.js';
import { createStatus } from './status.js';
import { createViewCamera } from './viewCamera.js';
import { createWork, exampleDoc } from './work.js';

/**
 * Wires the editor into the page: one store, one deriver, one render per animation frame.
 * Frames are drawn after this returns (requestAnimationFrame), so `drawFrame` and `chrome`
 * exist by the time anything calls them.
 * @param {Document} page the DOM document
 * @param {Window & typeof globalThis} win
 */
export function startApp(page, win) {
  const elements = pageElements(page);
  const { canvas } = elements;
  const recent = createRecent(() => win.localStorage);
  // The current work's autosave comes first: when the storage is full, Recent gives way.
  const storage = createStorage(() => win.localStorage, { makeRoom: () => recent.dropOldest() });
  const prefs = createPrefs(() => win.localStorage);
  const saved = storage.load();
  const language = createLanguage(win, saved.status === 'ok' ? String(saved.extra.lang ?? '') : null);
  const { t } = language;
  const explain = (/** @type {unknown} */ e) => errorText(t, e);
  const notify = createStatus(elements.status, win);
  const stage = createStage(canvas);
  const { size } = stage;
  const opening = startState({ hash: win.location.hash, saved, example: () => exampleDoc('road', size()), t, explain });
  const store = createStore({ doc: opening.doc, view: opening.view, car: opening.car });
  const { actions } = store;
  const derived = liveDerived(store);
  const camera = startCamera(canvas, { store, size, derived });
  // The panel is built after the first frame has drawn the path: it is a third of the start-up's
  // script, and a page whose picture comes first is ready sooner (bench:ui, the single file).
  const frames = createFrameScheduler(win, () => drawThen(drawFrame, buildPanel));
  const grain = createGrainPreview(win, frames.request);
  const recentDate = (/** @type {number} */ ms) => recentDateFormat(language.lang()).format(ms);
  const onRecentChange = () => chrome.updateRecent();
  const work = createWork({ store, recent, t, notify, onRecentChange, ...pick(camera), recentDate });
  const autosave = startAutosave({
    store,
    storage,
    recent,
    win,
    page,
    // The canvas's size: a camera restored on another window size is checked (startApp's fit).
    extra: () => ({ lang: language.lang(), car: carSettings(store.getState().car), canvas: size() }),
    onFailure: (code) => notify(t('status.saveFailed', { reason: explain({ code }) })),
    adopt: work.adopt,
    onConflict: work.afterConflict,
  });
  const links = createLinks({ win, store, work, autosave, notify, t, explain });
  const motion = createCarMotion({ store, derived, win, page, afterStep: frames.now });
  const { guarded, refused } = createGuard(notify, t, frames.request);
  const car = createCarControls({ store, derived, motion, guarded });
  store.subscribe(() => frames.request());
  const showByHand = (/** @type {string} */ url) => chrome.showShareLink(url);
  const files = createFileActions({ win, page, store, canvas, size, work, notify, t, showByHand });

  const switchLanguage = () => {
    language.toggle();
    chrome.rebuild();
    viewing.tools.rebuild(t);
    autosave.markChanged();
    autosave.saveNow();
    frames.request();
  };
  const doc = () => store.getState().doc;
  const sketch = sketchPrefs(prefs);
  const handlers = panelHandlers({ actions, guarded, work, grain, files, doc, sketch, switchLanguage });

  const hint = createFirstHint(elements.firstHint, store, prefs);
  const openRecent = (/** @type {number} */ i) => guarded(() => work.openRecent(i));
  const recentList = () => recent.list();
  const chrome = createLiveChrome({ win, page, elements, language, handlers, car, openRecent, prefs, recentList, hint });
  const panelNow = once(() => (chrome.rebuild(), frames.request()));
  const buildPanel = once(() => win.setTimeout(panelNow, 0));
  // A file dropped before the panel was built opens in it all the same (the import dialog is the panel's).
  attachDropImport(canvas, (file) => (panelNow(), isSvg(file) ? void chrome.openImport(file) : files.importFile(file)));
  const { toCanvas } = stage.measure(frames.request);
  const savedOn = saved.status === 'ok' ? saved.extra.canvas : null;
  const sketched = (/** @type {import('./sketchTool.js').SketchFit} */ fit, /** @type {number} */ tolerance) =>
    files.applyFit(fit, 'sketch', { tolerance });
  const input = { store, derived, camera, toCanvas, size, savedOn, refused, notify, t, win, sketched };
  const viewing = attachCanvasInput(canvas, { ...input, togglePlay: car.togglePlay, sketchTolerance: sketch.sketchTolerance });
  const requestFrame = frames.request;
  const { lang } = language;
  const drawFrame = createDrawFrame({ store, derived, canvas, stage, camera, t, lang, grain, chrome, motion, requestFrame });

  /** @type {any} */ (win).cardinal = createAutomation({ store, work, links, car, camera, files });
  if (opening.message) notify(opening.message);
  links.start(opening);
  hint.watch();
  frames.request();
  return { store, derived, messages: MESSAGES };
}

/**
 * The view's camera: Fit and a dragged point keep clear of the controls over the canvas, and
 * Undo and Redo show the points they change.
 * @param {HTMLCanvasElement} canvas
 * @param {Omit<Parameters<typeof createViewCamera>[0], 'covers'>} deps
 */
function startCamera(canvas, deps) {
  // The view's buttons; on a phone the Controls button and the open sheet over the canvas too.
  const tools = () => canvas.ownerDocument.querySelectorAll('.view-tools, #panel-toggle, #panel');
  const camera = createViewCamera({ ...deps, covers: () => coveredBoxes(canvas, tools()) });
  revealUndone(deps.store, camera);
  return camera;
}

/**
 * Draws a frame, then runs `after` even when the drawing threw: a first frame that fails still
 * leaves a panel to work with (and the error still reaches the console).
 * @param {() => void} draw @param {() => void} after
 */
function drawThen(draw, after) {
  try {
    draw();
  } finally {
    after();
  }
}

/** A function that runs `fn` the first time it is called, and does nothing after. @param {() => void} fn */
function once(fn) {
  let done = false;
  return () => {
    if (!done) fn();
    done = true;
  };
}

/** The car's settings that are saved with the work (not its motion). @param {import('../car/carState.js').Car} car */
const carSettings = (car) =>
  Object.fromEntries(CAR_SETTINGS.map((r) => [r.key, /** @type {Record<string, unknown>} */ (car)[r.key]]));

/**
 * The Sketch tool's tolerance by default, px on screen: a hand's stroke wobbles by a pixel or two
 * (and a mouse reports whole pixels), and at 1 px the knots would follow the wobble.
 */
const SKETCH_TOLERANCE = 3;

/**
 * The Sketch tool's tolerance, px on screen: a preference of the interface, SKETCH_TOLERANCE when it is none
 * or out of [0.05, 100]; a value out of range is not kept.
 * @param {ReturnType<typeof createPrefs>} prefs
 */
function sketchPrefs(prefs) {
  const toleranceOf = (/** @type {unknown} */ v) => (typeof v === 'number' && v >= 0.05 && v <= 100 ? v : SKETCH_TOLERANCE);
  return {
    sketchTolerance: () => toleranceOf(prefs.get('sketchTolerance')),
    /** @param {number} v @throws {UserError} out of range (the field springs back, the page says why) */
    setSketchTolerance(v) {
      if (v !== toleranceOf(v)) {
        const params = { name: 'sketchTolerance', label: 'sketch.tolerance', min: 0.05, max: 100, value: valueOf(v) };
        throw new UserError('number.outOfRange', params, `the sketch tolerance must be in [0.05, 100], got ${v}`);
      }
      prefs.set('sketchTolerance', v);
    },
  };
}

/** Whether a dropped file is an SVG image (read as a path to fit, not as the work's JSON). @param {File} file */
const isSvg = (file) => file.type === 'image/svg+xml' || /\.svg$/i.test(file.name);

/** What the work needs of the camera. @param {import('./viewCamera.js').ViewCamera} camera */
const pick = ({ unzoomed, fitIfHidden }) => ({ unzoomed, fitIfHidden });

/**
 * What the panel's controls do: each a store action or a piece of work, refusals shown.
 * @param {object} deps
 * @param {import('../state/store.js').Store['actions']} deps.actions
 * @param {(run: () => void) => void} deps.guarded runs an edit, showing why it was refused
 * @param {ReturnType<typeof createWork>} deps.work
 * @param {{ start: () => void }} deps.grain
 * @param {Pick<ReturnType<typeof import('./fileActions.js').createFileActions>, 'exportAs' | 'importFile' | 'makeFile' | 'download' | 'copyText' | 'codeVerdict' | 'fitSteps' | 'readSvg' | 'applyFit'>} deps.files
 * @param {() => import('../state/document.js').Doc} deps.doc the current work
 * @param {{ sketchTolerance: () => number, setSketchTolerance: (px: number) => void }} deps.sketch the Sketch tool's tolerance
 * @param {() => void} deps.switchLanguage
 */
function panelHandlers({ actions, guarded, work, grain, files, doc, sketch, switchLanguage }) {
  return {
    setOption: (/** @type {any} */ key, /** @type {unknown} */ value) => guarded(() => actions.setOption(key, value)),
    setPointOption: (
      /** @type {number} */ index,
      /** @type {string} */ key,
      /** @type {number | undefined} */ value,
      /** @type {string | null | undefined} */ mergeKey,
    ) => guarded(() => actions.setPointOption(index, key, value, mergeKey)),
    setPosition: (/** @type {number} */ index, /** @type {'x' | 'y'} */ axis, /** @type {number | undefined} */ value) =>
      guarded(() => actions.placePoint(index, axis, value)),
    setView: (/** @type {object} */ patch) => actions.setView(patch),
    undo: () => actions.undo(),
    redo: () => actions.redo(),
    clear: () => work.clear(),
    changing: (/** @type {string} */ key) => {
      if (key === 'grain') grain.start();
    },
    loadExample: (/** @type {string} */ name) => guarded(() => work.loadExample(name)),
    exportAs: files.exportAs,
    importFile: files.importFile,
    makeFile: files.makeFile,
    download: files.download,
    copyText: files.copyText,
    codeVerdict: files.codeVerdict,
    fitSteps: files.fitSteps,
    readSvg: files.readSvg,
    applyFit: files.applyFit,
    sketchTolerance: sketch.sketchTolerance,
    setSketchTolerance: (/** @type {number} */ v) => guarded(() => sketch.setSketchTolerance(v)),
    curve: () => {
      const { curve, tension, continuity, bias, ends, alpha } = doc();
      return { curve, tension, continuity, bias, ends, alpha };
    },
    switchLanguage,
  };
}
