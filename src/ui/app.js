import { carPose } from '../car/carPose.js';
import { render } from '../render/render.js';
import { toSvg } from '../render/toSvg.js';
import { createDeriver } from '../state/derive.js';
import { deserialize, makeDoc, serialize, validateDoc } from '../state/document.js';
import { examplePoints } from '../state/examples.js';
import { createRecent } from '../state/recent.js';
import { decodeShare, encodeShare, SHARE_PREFIX } from '../state/share.js';
import { startState } from '../state/startState.js';
import { createStorage } from '../state/storage.js';
import { createStore } from '../state/store.js';
import { createAutomation } from './automation.js';
import { startAutosave } from './autosave.js';
import { createCarMotion } from './carMotion.js';
import { createCanvasView } from './canvasView.js';
import { download, readJsonFile } from './files.js';
import { MESSAGES, pickLanguage, translator } from './i18n.js';
import { attachKeyboard } from './keyboard.js';
import { buildChrome } from './chrome.js';
import { createFirstHint } from './firstHint.js';
import { createPrefs } from './prefs.js';
import { createSpeedPlot } from './speedPlot.js';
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
  const storage = createStorage(() => win.localStorage);
  const recent = createRecent(() => win.localStorage);
  const prefs = createPrefs(() => win.localStorage);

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

  const start = startState({ hash: win.location.hash, saved, example: () => exampleDoc('road'), t });
  const store = createStore({ doc: start.doc, view: start.view, car: start.car });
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

  let frameRequest = 0;
  const requestFrame = () => {
    if (!frameRequest) frameRequest = win.requestAnimationFrame(drawFrame);
  };
  /** Draws now what a frame was requested for: the car's step is shown in the frame it is taken in. */
  const drawNow = () => {
    if (!frameRequest) return;
    win.cancelAnimationFrame(frameRequest);
    drawFrame();
  };
  function drawFrame() {
    frameRequest = 0;
    if (!view) return;
    const start = performance.now();
    const state = store.getState();
    const d = derived();
    view.prepare(ctx);
    const grainPreview = performance.now() < grainPreviewUntil;
    render(ctx, state, d, { width: view.width, height: view.height, t, carImage, grainPreview });
    matrix.update(state, d);
    panel.update(state, store.canUndo(), store.canRedo());
    carPanel.update(state.car, carPose(state.car, d.path), motion.actualSpeed());
    speedPlot?.draw(state, d, motion.trace, t('car.plot'));
    describe(state);
    // A User Timing entry per frame: npm run bench:ui reads these (and so can devtools).
    performance.measure('cps:frame', { start, end: performance.now() });
  }

  /** The grain slider's effect is the samples: they are shown until this time (performance.now(), ms). */
  let grainPreviewUntil = 0;
  const GRAIN_PREVIEW_MS = 1500;
  const previewGrain = () => {
    grainPreviewUntil = performance.now() + GRAIN_PREVIEW_MS;
    win.setTimeout(requestFrame, GRAIN_PREVIEW_MS + 20);
  };

  /** @param {import('../state/store.js').State} state */
  function describe(state) {
    const { doc: d } = state;
    const text = t(d.points.length === 1 ? 'canvas.alt.one' : 'canvas.alt', {
      points: d.points.length,
      tension: d.tension.toFixed(2),
      grain: d.grain,
      closed: d.closed ? t('canvas.closedWord') : t('canvas.open'),
      ends: d.ends,
      alpha: t(`alpha.${d.alpha}`),
    });
    if (description.textContent !== text) description.textContent = text;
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
    onFailure: (reason) => notify(t('status.saveFailed', { reason })),
    onOtherTab: () => notify(t('status.otherTab')),
    onConflict: (kind) => {
      notify(t(`status.conflict.${kind}`));
      updateRecent();
    },
  });
  const work = createWork({ store, recent, t: (key, vars) => t(key, vars), notify, onRecentChange: () => updateRecent() });
  const updateRecent = () => recentPanel?.update(recent.list());

  // The car's picture, drawn once it has loaded, and its motion loop.
  const carImage = new Image();
  carImage.addEventListener('load', () => requestFrame());
  carImage.src = new URL('../../assets/car.svg', import.meta.url).href;
  const motion = createCarMotion({ store, derived, win, doc, afterStep: drawNow });

  /** Whether the path has a length to drive: Play waits for one. */
  const drivable = () => derived().path.length > 0;
  store.subscribe((state, change) => {
    if (change.kind === 'move' || change.kind === 'doc') {
      pending =
        pending === null || (pending.kind === 'move' && change.kind === 'move' && pending.index === change.index)
          ? change
          : { kind: 'doc' };
    }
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
  const refused = (err) => notify(t('status.refused', { reason: /** @type {Error} */ (err).message }));

  const loadExample = (/** @type {string} */ name) => {
    const next = exampleDoc(name);
    work.replace(validateDoc({ ...store.getState().doc, points: next.points, closed: next.closed }), 'example');
  };

  /** The share link of the current work: this page's address with the path in its hash. */
  const shareLink = () => win.location.href.replace(/#.*$/, '') + encodeShare(store.getState().doc);

  /**
   * Takes in a share link from the address bar: opened over the current work (which goes to
   * Recent), saved as the current work, and the hash removed, so that a reload restores the
   * latest autosave and not the link again.
   */
  function takeLink() {
    if (!win.location.hash.startsWith(SHARE_PREFIX)) return;
    try {
      const incoming = decodeShare(win.location.hash);
      if (incoming) work.replace(incoming, 'link');
    } catch (e) {
      notify(t('status.badLink', { reason: /** @type {Error} */ (e).message }));
    }
    forgetLink();
  }
  const forgetLink = () => {
    win.history.replaceState(win.history.state, '', win.location.href.replace(/#.*$/, ''));
    autosave.markChanged();
    autosave.saveNow();
  };

  /** @param {Blob & { name?: string }} file */
  async function importFile(file) {
    try {
      const value = await readJsonFile(file);
      const { doc: d, view: v } = deserialize(value);
      work.replace(d, 'import', { name: file.name ?? 'file' }, v);
    } catch (e) {
      notify(t('status.importFailed', { reason: /** @type {Error} */ (e).message }));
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
      if (key === 'grain') previewGrain();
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
    // A link is for others: copying it leaves this tab's address (and so its reload) alone.
    share: () => {
      const url = shareLink();
      const byHand = () => {
        panel.showShareLink(url);
        notify(t('status.linkReady'));
      };
      panel.showShareLink('');
      let copy;
      try {
        copy = win.navigator.clipboard?.writeText(url);
      } catch {
        copy = undefined;
      }
      if (copy) copy.then(() => notify(t('status.linkCopied')), byHand);
      else byHand();
    },
    switchLanguage: () => {
      lang = lang === 'zh' ? 'en' : 'zh';
      t = translator(lang);
      rebuildChrome();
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
      openRecent: (i) => guarded(() => work.openRecent(i)),
      switchLanguage: handlers.switchLanguage,
      prefs,
    }));
    recentPanel.update(recent.list());
    speedPlot = createSpeedPlot(carPanel.plot, win);
    const toggle = /** @type {HTMLButtonElement} */ (doc.getElementById('panel-toggle'));
    toggle.textContent = t('panel.toggle');
    canvas.setAttribute('aria-label', t('app.title'));
    hint.setText(t('canvas.firstHint'));
  }
  rebuildChrome();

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
  const pointer = attachPointerTool(canvas, { store, derived, toCanvas: view.toCanvas, notify: refused });
  attachKeyboard(canvas, store, refused, { dragging: pointer.dragging, derived });

  // Space plays and pauses, except where Space already means something (buttons, inputs).
  doc.addEventListener('keydown', (e) => {
    if (e.key !== ' ' || e.ctrlKey || e.metaKey || e.altKey) return;
    const tag = /** @type {HTMLElement} */ (e.target)?.tagName;
    if (tag === 'BUTTON' || tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || tag === 'LABEL') return;
    e.preventDefault();
    togglePlay();
  });

  /** @type {any} */ (win).cardinal = createAutomation({
    store,
    loadExample: (name) => loadExample(name),
    recent: () => work.list(),
    openRecent: (i) => work.openRecent(i),
    shareLink,
    canPlay: drivable,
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
          actualSpeed: motion.actualSpeed(),
        },
      };
    },
  });
  if (start.message) notify(start.message);
  if (start.incoming) work.replace(start.incoming, 'link');
  if (start.fromLink) forgetLink();
  win.addEventListener('hashchange', takeLink);
  requestFrame();
  return { store, derived, messages: MESSAGES };
}
