import { RECENT_KEY } from '../state/recent.js';
import { createCanvasDescription } from './canvasDescription.js';
import { buildChrome } from './chrome.js';
import { attachPanelToggle } from './panelToggle.js';
import { createTimingPlots } from './timingPlots.js';

/**
 * The page around the canvas, in the page's language and in step with the state: the side
 * panel (built by buildChrome, and again on a language switch) with the page's lang and title,
 * the canvas's and the panel's names, the Controls button and the first-time hint's text; the
 * panels and the canvas's description for screen readers written from the state (each frame,
 * what changed);
 * the Recent list as the storage has it (another tab's change included: a click opens an entry
 * by its index).
 * @param {object} deps
 * @param {Window} deps.win
 * @param {Document} deps.page
 * @param {ReturnType<typeof import('./pageElements.js').pageElements>} deps.elements
 * @param {ReturnType<typeof import('./language.js').createLanguage>} deps.language
 * @param {import('./panel.js').PanelHandlers & { switchLanguage: () => void }} deps.handlers
 * @param {import('./carPanel.js').CarHandlers} deps.car the car's controls
 * @param {(index: number) => void} deps.openRecent
 * @param {{ get: (key: string) => unknown, set: (key: string, value: unknown) => void }} deps.prefs
 * @param {() => import('../state/recent.js').RecentEntry[]} deps.recentList newest first
 * @param {{ setText: (text: string) => void }} deps.hint the first-time hint
 */
export function createLiveChrome({ win, page, elements, language, handlers, car, openRecent, prefs, recentList, hint }) {
  const { panel: host, canvas } = elements;
  const panelToggle = attachPanelToggle(elements.panelToggle);
  const description = createCanvasDescription(elements.description, language.t);
  /** @type {ReturnType<typeof buildChrome> | undefined} */
  let parts;
  /** @type {ReturnType<typeof createTimingPlots> | undefined} */
  let plots;
  /** @type {unknown[] | null} what the panels were last written from */
  let shown = null;
  // A control the user changed shows what the state says on the next frame, even when the
  // change was refused and the state stayed as it was.
  const touched = () => (shown = null);
  host.addEventListener('input', touched, true);
  host.addEventListener('change', touched, true);
  // A field skips writing while it has the focus: the frame after it loses it catches up.
  host.addEventListener('focusout', touched, true);
  const updateRecent = () => parts?.recentPanel.update(recentList());
  // The page's language, title and names: at once (the panel itself is built after the first frame).
  const namePage = () => {
    const { t } = language;
    page.documentElement.lang = language.lang() === 'zh' ? 'zh-CN' : 'en';
    page.title = t('app.title');
    panelToggle.setText(t('panel.toggle'));
    canvas.setAttribute('aria-label', t('app.title'));
    host.setAttribute('aria-label', t('panel.toggle'));
    hint.setText(t(win.matchMedia?.('(pointer: coarse)').matches ? 'canvas.firstHint.touch' : 'canvas.firstHint'));
  };
  namePage();
  win.addEventListener('storage', (e) => {
    if (e.key === RECENT_KEY) updateRecent();
  });
  return {
    /** Builds it all in the current language; the focused control keeps the focus. */
    rebuild() {
      const { t } = language;
      const lang = language.lang();
      namePage();
      const { switchLanguage } = handlers;
      parts = buildChrome({ host, lang, t, handlers, carHandlers: car, openRecent, switchLanguage, prefs });
      updateRecent();
      plots = createTimingPlots(parts.carPanel.plots, win, car);
    },
    /**
     * Writes the state into the panels and the canvas's description.
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     * @param {{ canUndo: boolean, canRedo: boolean, actualSpeed: number, trace: import('../car/speedTrace.js').SpeedTrace }} extra
     */
    update(state, derived, { canUndo, canRedo, actualSpeed, trace }) {
      if (!parts) return;
      // A playing car changes only the car: the panels that do not show it are written when
      // something they show changes (or the user touched one of their controls).
      /** @type {unknown[]} */
      const shows = [parts, state.doc, state.view, state.selected, state.selection, state.hoverSegment, state.hoverU];
      shows.push(derived, canUndo, canRedo);
      if (!shown || shows.some((v, i) => !Object.is(v, shown?.[i]))) {
        parts.matrix.update(state, derived);
        parts.libraries.update(state);
        parts.panel.update(state, canUndo, canRedo);
        description.update(state.doc);
        shown = shows;
      }
      parts.carPanel.update(state, derived, actualSpeed);
      plots?.draw(state, derived, trace, language.t);
    },
    /** Shows a link to copy by hand in the File section ('' hides it). @param {string} url */
    showShareLink: (url) => parts?.panel.showShareLink(url),
    /** Opens "Import SVG path" (a dropped SVG file's shapes in it). @param {Blob & { name?: string }} [svg] */
    openImport: (svg) => parts?.panel.openImport(svg),
    updateRecent,
  };
}
