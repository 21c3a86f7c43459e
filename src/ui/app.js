import { carPose } from '../car/carPose.js';
import { render } from '../render/render.js';
import { toSvg } from '../render/toSvg.js';
import { deserialize, makeDoc, serialize, validateDoc } from '../state/document.js';
import { examplePoints } from '../state/examples.js';
import { createRecent, RECENT_KEY } from '../state/recent.js';
import { startState } from '../state/startState.js';
import { createStorage } from '../state/storage.js';
import { createStore } from '../state/store.js';
import { createAutomation } from './automation.js';
import { startAutosave } from './autosave.js';
import { createCarMotion } from './carMotion.js';
import { createCanvasView } from './canvasView.js';
import { describeCanvas } from './describeCanvas.js';
import { attachPageInput } from './pageInput.js';
import { createStatus } from './status.js';
import { carReport } from './carReport.js';
import { createFrameScheduler } from './frameScheduler.js';
import { createGrainPreview } from './grainPreview.js';
import { liveDerived } from './liveDerived.js';
import { errorText } from './errorText.js';
import { download, readJsonFile } from './files.js';
import { MESSAGES, pickLanguage, translator } from './i18n.js';
import { attachKeyboard } from './keyboard.js';
import { buildChrome } from './chrome.js';
import { createFirstHint } from './firstHint.js';
import { recentDateFormat } from './recentPanel.js';
import { createPrefs } from './prefs.js';
import { createSpeedPlot } from './speedPlot.js';
import { createLinks } from './links.js';
import { createWork } from './work.js';
import { attachPointerTool } from './pointerTool.js';

/**
 * Wires the editor into the page: one store, one deriver, one render per animation frame.
 * @param {Document} doc the page
 * @param {Window & typeof globalThis} win
 */
export function startApp(doc, win) {
  const canvas = /** @type {HTMLCanvasElement} */ (doc.getElementById('stage'));
  const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));
  const panelHost = /** @type {HTMLElement} */ (doc.getElementById('panel'));
  const status = /** @type {HTMLElement} */ (doc.getElementById('status'));
  const description = /** @type {HTMLElement} */ (doc.getElementById('stage-description'));
  const recent = createRecent(() => win.localStorage);
  // The current work's autosave comes first: when the storage is full, Recent gives way.
  const storage = createStorage(() => win.localStorage, { makeRoom: () => recent.dropOldest() });
  const prefs = createPrefs(() => win.localStorage);

  const saved = storage.load();
  let lang = pickLanguage(
    win.location.search,
    win.navigator.languages ?? [win.navigator.language],
    saved.status === 'ok' ? String(saved.extra.lang ?? '') : null,
  );
  let t = translator(lang);

  const notify = createStatus(status, win);

  let view = /** @type {ReturnType<typeof createCanvasView> | null} */ (null);
  const size = () => ({ width: view?.width || canvas.clientWidth || 800, height: view?.height || canvas.clientHeight || 600 });

  /** @param {string} name */
  const exampleDoc = (name) => {
    const { width, height } = size();
    const { points, closed } = examplePoints(name, width, height);
    return makeDoc(points, { closed });
  };

  const start = startState({
    hash: win.location.hash,
    saved,
    example: () => exampleDoc('road'),
    t,
    explain: (e) => errorText(t, e),
  });
  const store = createStore({ doc: start.doc, view: start.view, car: start.car });
  const { actions } = store;

  const derived = liveDerived(store);
  const frames = createFrameScheduler(win, drawFrame);
  const requestFrame = frames.request;
  const grain = createGrainPreview(win, requestFrame);
  function drawFrame() {
    if (!view) return;
    const start = performance.now();
    const state = store.getState();
    const d = derived();
    view.prepare(ctx);
    render(ctx, state, d, { width: view.width, height: view.height, t, carImage, grainPreview: grain.active() });
    matrix.update(state, d);
    panel.update(state, store.canUndo(), store.canRedo());
    carPanel.update(state.car, carPose(state.car, d.path), motion.actualSpeed());
    speedPlot?.draw(state, d, motion.trace, t('car.plot'));
    const text = describeCanvas(t, state.doc);
    if (description.textContent !== text) description.textContent = text;
    // A User Timing entry per frame: npm run bench:ui reads these (and so can devtools).
    performance.measure('cps:frame', { start, end: performance.now() });
  }

  const autosave = startAutosave({
    store,
    storage,
    recent,
    win,
    doc,
    extra: () => {
      const { speed, loop, mode, size } = store.getState().car;
      return { lang, car: { speed, loop, mode, size } };
    },
    onFailure: (code) => notify(t('status.saveFailed', { reason: errorText(t, { code }) })),
    adopt: (d, v) => {
      actions.loadDoc(d);
      actions.setView(v);
      notify(t('status.adopted'));
    },
    onConflict: (kind) => {
      notify(t(`status.conflict.${kind}`));
      updateRecent();
    },
  });
  const work = createWork({ store, recent, t: (key, vars) => t(key, vars), notify, onRecentChange: () => updateRecent() });
  const updateRecent = () => recentPanel?.update(recent.list());
  /** A Recent entry's date, in the page's language. @param {number} ms */
  const recentDate = (ms) => recentDateFormat(lang).format(ms);
  const links = createLinks({
    win,
    store,
    work,
    autosave,
    notify,
    t: (key, vars) => t(key, vars),
    explain: (e) => errorText(t, e),
    showByHand: (url) => panel.showShareLink(url),
  });
  // Another tab's Recent changed: the list here must show the same entries (a click opens by index).
  win.addEventListener('storage', (e) => {
    if (e.key === RECENT_KEY) updateRecent();
  });

  // The car's picture, drawn once it has loaded, and its motion loop.
  const carImage = new Image();
  carImage.addEventListener('load', () => requestFrame());
  carImage.src = new URL('../../assets/car.svg', import.meta.url).href;
  const motion = createCarMotion({ store, derived, win, doc, afterStep: frames.now });

  /** Whether the path has a length to drive: Play waits for one. */
  const drivable = () => derived().path.length > 0;
  store.subscribe((state, change) => {
    // A car never plays on a path without length, nor drives off by itself when one appears.
    if (change.kind === 'doc' && state.car.playing && !drivable()) actions.pause();
    requestFrame();
  });
  const togglePlay = () => {
    if (store.getState().car.playing || drivable()) actions.togglePlay();
  };

  /**
   * Runs an edit from a control; a refused one is said in the page's language, and the next
   * frame writes the state back into every control, so a slider never stays where the state
   * is not. @param {() => void} fn
   */
  const guarded = (fn) => {
    try {
      fn();
    } catch (e) {
      refused(e);
      requestFrame();
    }
  };
  /** A refused edit (a limit, a bad value), said in the page's language. @param {unknown} err */
  const refused = (err) => notify(t('status.refused', { reason: errorText(t, err) }));

  const loadExample = (/** @type {string} */ name) => {
    const next = exampleDoc(name);
    work.replace(validateDoc({ ...store.getState().doc, points: next.points, closed: next.closed }), 'example');
  };

  /** @param {Blob & { name?: string }} file */
  async function importFile(file) {
    try {
      const value = await readJsonFile(file);
      const { doc: d, view: v } = deserialize(value);
      work.replace(d, 'import', { name: file.name ?? 'file' }, v);
    } catch (e) {
      notify(t('status.importFailed', { reason: errorText(t, e) }));
    }
  }

  const handlers = {
    setOption: (/** @type {any} */ key, /** @type {unknown} */ value) => guarded(() => actions.setOption(key, value)),
    setView: (/** @type {object} */ patch) => actions.setView(patch),
    undo: () => actions.undo(),
    redo: () => actions.redo(),
    clear: () => {
      const { doc: d } = store.getState();
      if (d.points.length > 0) work.replace(validateDoc({ ...d, points: [] }), 'clear');
    },
    generate: () => requestFrame(),
    changing: (/** @type {string} */ key) => {
      if (key === 'grain') grain.start();
    },
    loadExample: (/** @type {string} */ name) => guarded(() => loadExample(name)),
    exportJson: () => {
      const { doc: d, view: v } = store.getState();
      download('cardinal-path.json', new Blob([JSON.stringify(serialize(d, v), null, 2)], { type: 'application/json' }));
    },
    exportSvg: () => {
      const { width, height } = size();
      download('cardinal-path.svg', new Blob([toSvg(store.getState().doc, width, height)], { type: 'image/svg+xml' }));
    },
    exportPng: () => {
      canvas.toBlob((blob) => blob && download('cardinal-path.png', blob), 'image/png');
    },
    importFile: (/** @type {File} */ file) => void importFile(file),
    share: () => links.share(),
    switchLanguage: () => {
      lang = lang === 'zh' ? 'en' : 'zh';
      t = translator(lang);
      // A ?lang= in the address would undo the choice on the next reload: it follows the choice.
      const url = new URL(win.location.href);
      if (url.searchParams.has('lang')) {
        url.searchParams.set('lang', lang);
        win.history.replaceState(win.history.state, '', url.href);
      }
      rebuildChrome();
      autosave.markChanged();
      autosave.saveNow();
      requestFrame();
    },
  };

  /** @type {ReturnType<typeof import('./panel.js').createPanel>} */
  let panel;
  /** @type {ReturnType<typeof import('./matrixPanel.js').createMatrixPanel>} */
  let matrix;
  /** @type {ReturnType<typeof import('./carPanel.js').createCarPanel>} */
  let carPanel;
  /** @type {ReturnType<typeof import('./recentPanel.js').createRecentPanel> | undefined} */
  let recentPanel;
  /** @type {ReturnType<typeof createSpeedPlot> | undefined} */
  let speedPlot;
  const hint = createFirstHint(/** @type {HTMLElement} */ (doc.getElementById('first-hint')), store, prefs);
  const carHandlers = {
    togglePlay,
    reset: () => {
      motion.trace.clear();
      actions.resetCar();
    },
    scrub: (/** @type {number} */ f) => actions.scrubCar(f),
    setCar: (/** @type {Record<string, unknown>} */ settings) => guarded(() => actions.setCar(settings)),
  };
  function rebuildChrome() {
    doc.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
    doc.title = t('app.title');
    ({ panel, matrix, carPanel, recentPanel } = buildChrome({
      host: panelHost,
      lang,
      t,
      handlers,
      carHandlers,
      openRecent: (i) => guarded(() => work.openRecent(i, recentDate)),
      switchLanguage: handlers.switchLanguage,
      prefs,
    }));
    recentPanel.update(recent.list());
    speedPlot = createSpeedPlot(carPanel.plot, win);
    const toggle = /** @type {HTMLButtonElement} */ (doc.getElementById('panel-toggle'));
    toggle.textContent = t('panel.toggle');
    canvas.setAttribute('aria-label', t('app.title'));
    panelHost.setAttribute('aria-label', t('panel.toggle'));
    hint.setText(t(win.matchMedia?.('(pointer: coarse)').matches ? 'canvas.firstHint.touch' : 'canvas.firstHint'));
  }
  rebuildChrome();

  attachPageInput({ doc, canvas, importFile: (file) => void importFile(file), togglePlay });

  view = createCanvasView(canvas, requestFrame);
  const pointer = attachPointerTool(canvas, { store, derived, toCanvas: view.toCanvas, bounds: size, notify: refused });
  attachKeyboard(canvas, store, refused, { dragging: pointer.dragging, cancelDrag: pointer.cancelDrag, derived });

  /** @type {any} */ (win).cardinal = createAutomation({
    store,
    loadExample: (name) => loadExample(name),
    recent: () => work.list(),
    openRecent: (i) => work.openRecent(i, recentDate),
    shareLink: links.shareLink,
    canPlay: drivable,
    extraState: () => ({ car: carReport(store.getState().car, derived().path, motion.actualSpeed()) }),
  });
  if (start.message) notify(start.message);
  links.start(start);
  hint.watch();
  requestFrame();
  return { store, derived, messages: MESSAGES };
}
