import { advance } from '../car/advance.js';
import { carPose } from '../car/carPose.js';
import { createCar } from '../car/carState.js';
import { createLoop } from '../car/createLoop.js';
import { createSpeedTrace } from '../car/speedTrace.js';
import { drawSpeedPlot } from '../render/drawSpeedPlot.js';
import { render } from '../render/render.js';
import { toSvg } from '../render/toSvg.js';
import { createDeriver } from '../state/derive.js';
import { deserialize, makeDoc, serialize, validateView } from '../state/document.js';
import { examplePoints } from '../state/examples.js';
import { decodeShare, encodeShare } from '../state/share.js';
import { createStorage, STORAGE_KEY } from '../state/storage.js';
import { createStore } from '../state/store.js';
import { createAutomation } from './automation.js';
import { createCarPanel } from './carPanel.js';
import { createCanvasView } from './canvasView.js';
import { h } from './dom.js';
import { download, readJsonFile } from './files.js';
import { MESSAGES, pickLanguage, translator } from './i18n.js';
import { attachKeyboard } from './keyboard.js';
import { createMatrixPanel } from './matrixPanel.js';
import { createPanel } from './panel.js';
import { attachPointerTool } from './pointerTool.js';

/** Autosave at most this often while editing (ms); a gesture's end and leaving the page save at once. */
const SAVE_INTERVAL = 300;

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
  const storage = createStorage(() => win.localStorage);

  const saved = storage.load();
  let lang = pickLanguage(
    win.location.search,
    win.navigator.languages ?? [win.navigator.language],
    saved.status === 'ok' ? String(saved.extra.lang ?? '') : null,
  );
  let t = translator(lang);

  let statusTimer = 0;
  /** Shows a message in the live region (read out by screen readers), for a few seconds. @param {string} text */
  const notify = (text) => {
    status.textContent = text;
    win.clearTimeout(statusTimer);
    statusTimer = win.setTimeout(() => (status.textContent = ''), 8000);
  };

  let view = /** @type {ReturnType<typeof createCanvasView> | null} */ (null);
  const size = () => ({ width: view?.width || canvas.clientWidth || 800, height: view?.height || canvas.clientHeight || 600 });

  /** @param {string} name */
  const exampleDoc = (name) => {
    const { width, height } = size();
    const { points, closed } = examplePoints(name, width, height);
    return makeDoc(points, { closed });
  };

  // Start from, in order: a share link, the autosaved work, the example.
  let initialDoc = null;
  let initialView = saved.status === 'ok' ? saved.view : validateView(null);
  let startMessage = '';
  try {
    initialDoc = decodeShare(win.location.hash);
    if (initialDoc) startMessage = t('status.shared');
  } catch (e) {
    startMessage = t('status.badLink', { reason: /** @type {Error} */ (e).message });
  }
  if (!initialDoc && saved.status === 'ok') {
    initialDoc = saved.doc;
    startMessage ||= t('status.restored');
  }
  if (!initialDoc && saved.status === 'corrupt') startMessage = t('status.corrupt', { reason: saved.reason });
  let car = createCar();
  if (saved.status === 'ok' && saved.extra.car && typeof saved.extra.car === 'object') {
    try {
      car = createCar(/** @type {object} */ (saved.extra.car));
    } catch {
      // a bad saved car setting falls back to the defaults; the curve is what matters
    }
  }
  const store = createStore({ doc: initialDoc ?? exampleDoc('road'), view: initialView, car });
  const { actions } = store;

  // Derived data, in one place: computed from the state when something needs it.
  const deriver = createDeriver();
  /** @type {import('../state/store.js').Change | null} */
  let pending = null;
  const derived = () => {
    const result = deriver(store.getState(), pending ?? undefined);
    pending = null;
    return result;
  };

  let frameRequested = false;
  const requestFrame = () => {
    if (frameRequested) return;
    frameRequested = true;
    win.requestAnimationFrame(drawFrame);
  };
  function drawFrame() {
    frameRequested = false;
    if (!view) return;
    const start = performance.now();
    const state = store.getState();
    const d = derived();
    view.prepare(ctx);
    render(ctx, state, d, { width: view.width, height: view.height, t, carImage });
    matrix.update(state, d);
    panel.update(state, store.canUndo(), store.canRedo());
    carPanel.update(state.car, carPose(state.car, d.path), state.car.playing ? lastSpeed : 0);
    drawPlot(state);
    describe(state);
    // A User Timing entry per frame: npm run bench:ui reads these (and so can devtools).
    performance.measure('cps:frame', { start, end: performance.now() });
  }

  /** The speed plot, on its own small HiDPI canvas. @param {import('../state/store.js').State} state */
  function drawPlot(state) {
    const { plot } = carPanel;
    const width = plot.clientWidth || 300;
    const height = plot.clientHeight || 90;
    const dpr = win.devicePixelRatio || 1;
    if (plot.width !== Math.round(width * dpr)) plot.width = Math.round(width * dpr);
    if (plot.height !== Math.round(height * dpr)) plot.height = Math.round(height * dpr);
    const plotCtx = /** @type {CanvasRenderingContext2D} */ (plot.getContext('2d'));
    plotCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawSpeedPlot(plotCtx, trace, { width, height, setSpeed: state.car.speed, label: t('car.plot') });
  }

  /** @param {import('../state/store.js').State} state */
  function describe(state) {
    const { doc: d } = state;
    const text = t('canvas.alt', {
      points: d.points.length,
      tension: d.tension.toFixed(2),
      grain: d.grain,
      closed: d.closed ? t('canvas.closedWord') : t('canvas.open'),
      ends: d.ends,
      alpha: t(`alpha.${d.alpha}`),
    });
    if (description.textContent !== text) description.textContent = text;
  }

  // Autosave: throttled while editing, immediate at a gesture's end and when leaving.
  let saveTimer = 0;
  let saveFailed = false;
  const saveNow = () => {
    win.clearTimeout(saveTimer);
    saveTimer = 0;
    const { doc: d, view: v } = store.getState();
    const { speed, loop, mode, size } = store.getState().car;
    const result = storage.save(d, v, { lang, car: { speed, loop, mode, size } });
    if (!result.ok && !saveFailed) notify(t('status.saveFailed', { reason: result.reason }));
    saveFailed = !result.ok;
  };
  const scheduleSave = () => {
    if (!saveTimer) saveTimer = win.setTimeout(saveNow, SAVE_INTERVAL);
  };
  win.addEventListener('pagehide', saveNow);
  // Two tabs share one saved slot: whole states are written, so the last writer wins and
  // nothing is ever half one tab's, half the other's. The tab that was overwritten is told.
  win.addEventListener('storage', (e) => {
    if (e.key === STORAGE_KEY && e.newValue !== null) notify(t('status.otherTab'));
  });
  doc.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') saveNow();
  });

  // The car: a pure step per animation frame, its actual speed traced for the plot.
  const carImage = new Image();
  carImage.addEventListener('load', () => requestFrame());
  carImage.src = new URL('../../assets/car.svg', import.meta.url).href;
  const trace = createSpeedTrace(600);
  let lastSpeed = 0;
  let lastMode = car.mode;
  const motion = createLoop({
    requestFrame: (cb) => win.requestAnimationFrame(cb),
    cancelFrame: (id) => win.cancelAnimationFrame(id),
    onFrame(dt) {
      const state = store.getState();
      const d = derived();
      if (state.car.mode !== lastMode) {
        trace.clear();
        lastMode = state.car.mode;
      }
      const next = advance(state.car, dt, d.path, { grain: state.doc.grain });
      // Actual speed on screen: arc length covered since the last frame, over the time it took.
      const moved = Math.abs(next.fraction - state.car.fraction) * d.path.length;
      if (dt > 0 && next.playing && next.direction === state.car.direction && moved < d.path.length / 2) {
        lastSpeed = moved / dt;
        trace.push(next.fraction, lastSpeed);
      }
      actions.stepCar(next);
    },
  });
  doc.addEventListener('visibilitychange', () => {
    if (doc.visibilityState === 'hidden') motion.stop();
    else if (store.getState().car.playing) motion.start();
  });

  store.subscribe((state, change) => {
    if (change.kind === 'move' || change.kind === 'doc') {
      pending =
        pending === null || (pending.kind === 'move' && change.kind === 'move' && pending.index === change.index)
          ? change
          : { kind: 'doc' };
    }
    if (change.kind !== 'ui' && change.kind !== 'car') scheduleSave();
    if (change.kind === 'car' || change.kind === 'carSettings') {
      if (state.car.playing && doc.visibilityState !== 'hidden') motion.start();
      else if (!state.car.playing) motion.stop();
    }
    if (change.kind === 'carSettings' || (change.kind === 'car' && !state.car.playing)) lastSpeed = 0;
    requestFrame();
  });

  /** @param {() => void} fn */
  const guarded = (fn) => {
    try {
      fn();
    } catch (e) {
      notify(/** @type {Error} */ (e).message);
    }
  };

  const loadExample = (/** @type {string} */ name) => {
    const next = exampleDoc(name);
    actions.loadDoc({ ...store.getState().doc, points: next.points, closed: next.closed });
  };

  /** @param {Blob & { name?: string }} file */
  async function importFile(file) {
    try {
      const value = await readJsonFile(file);
      const { doc: d, view: v } = deserialize(value);
      actions.loadDoc(d);
      actions.setView(v);
      notify(t('status.imported', { name: file.name ?? 'file' }));
    } catch (e) {
      notify(t('status.importFailed', { reason: /** @type {Error} */ (e).message }));
    }
  }

  const handlers = {
    setOption: (/** @type {any} */ key, /** @type {unknown} */ value) => guarded(() => actions.setOption(key, value)),
    setView: (/** @type {object} */ patch) => actions.setView(patch),
    undo: () => actions.undo(),
    redo: () => actions.redo(),
    clear: () => actions.clear(),
    generate: () => requestFrame(),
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
    share: () => {
      const hash = encodeShare(store.getState().doc);
      win.history.replaceState(null, '', hash);
      const url = win.location.href;
      const copy = win.navigator.clipboard?.writeText(url);
      if (copy)
        copy.then(
          () => notify(t('status.linkCopied')),
          () => notify(t('status.linkReady')),
        );
      else notify(t('status.linkReady'));
    },
    switchLanguage: () => {
      lang = lang === 'zh' ? 'en' : 'zh';
      t = translator(lang);
      buildChrome();
      saveNow();
      requestFrame();
    },
  };

  /** @type {ReturnType<typeof createPanel>} */
  let panel;
  /** @type {ReturnType<typeof createMatrixPanel>} */
  let matrix;
  /** @type {ReturnType<typeof createCarPanel>} */
  let carPanel;
  const carHandlers = {
    togglePlay: () => actions.togglePlay(),
    reset: () => {
      trace.clear();
      actions.resetCar();
    },
    scrub: (/** @type {number} */ f) => actions.scrubCar(f),
    setCar: (/** @type {Record<string, unknown>} */ settings) => guarded(() => actions.setCar(settings)),
  };
  function buildChrome() {
    doc.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
    doc.title = t('app.title');
    panel = createPanel(t, handlers);
    matrix = createMatrixPanel(t);
    carPanel = createCarPanel(t, carHandlers);
    const langButton = h('button', {
      type: 'button',
      class: 'lang',
      'data-action': 'lang',
      'aria-label': t('lang.label'),
      text: t('lang.switch'),
    });
    langButton.addEventListener('click', handlers.switchLanguage);
    panelHost.replaceChildren(
      h('header', { class: 'panel-header' }, [h('h1', { text: t('app.title') }), langButton]),
      carPanel.element,
      panel.element,
      matrix.element,
    );
    const toggle = /** @type {HTMLButtonElement} */ (doc.getElementById('panel-toggle'));
    toggle.textContent = t('panel.toggle');
    canvas.setAttribute('aria-label', t('app.title'));
  }
  buildChrome();

  const toggle = /** @type {HTMLButtonElement} */ (doc.getElementById('panel-toggle'));
  toggle.addEventListener('click', () => {
    const open = doc.body.classList.toggle('panel-open');
    toggle.setAttribute('aria-expanded', String(open));
  });

  // Drop a JSON file on the canvas to import it.
  canvas.addEventListener('dragover', (e) => {
    e.preventDefault();
  });
  canvas.addEventListener('drop', (e) => {
    e.preventDefault();
    const file = e.dataTransfer?.files?.[0];
    if (file) void importFile(file);
  });

  view = createCanvasView(canvas, requestFrame);
  attachPointerTool(canvas, { store, derived, toCanvas: view.toCanvas, notify });
  attachKeyboard(canvas, store, notify);

  // Space plays and pauses, except where Space already means something (buttons, inputs).
  doc.addEventListener('keydown', (e) => {
    if (e.key !== ' ' || e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = /** @type {HTMLElement} */ (e.target)?.tagName;
    if (tag === 'BUTTON' || tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || tag === 'LABEL') return;
    e.preventDefault();
    actions.togglePlay();
  });

  /** @type {any} */ (win).cardinal = createAutomation({
    store,
    loadExample: (name) => loadExample(name),
    extraState: () => {
      const { car: c } = store.getState();
      const pose = carPose(c, derived().path);
      return {
        car: {
          distance: pose.distance,
          length: pose.length,
          x: pose.x,
          y: pose.y,
          angle: pose.angle,
          playing: c.playing,
          speed: c.speed,
          loop: c.loop,
          mode: c.mode,
          size: c.size,
          fraction: c.fraction,
          direction: c.direction,
          actualSpeed: c.playing ? lastSpeed : 0,
        },
      };
    },
  });
  if (startMessage) notify(startMessage);
  requestFrame();
  return { store, derived, messages: MESSAGES };
}
