import { collapsible } from './collapsible.js';
import { createCarPanel } from './carPanel.js';
import { h } from './dom.js';
import { createLibrariesPanel } from './librariesPanel.js';
import { createMatrixPanel } from './matrixPanel.js';
import { createPanel } from './panel.js';
import { createRecentPanel } from './recentPanel.js';

/**
 * Builds the side panel in the page's language: the curve first (τ and grain, the lab's two
 * sliders), the car second, then what is shown, editing, files, Recent, the matrix and
 * the tension in other libraries. Each
 * section collapses from its heading and remembers it. Called again on a language switch:
 * the focused control keeps the focus.
 * @param {object} deps
 * @param {HTMLElement} deps.host the panel's element
 * @param {import('./i18n.js').Lang} deps.lang
 * @param {(key: string, vars?: Record<string, string | number>) => string} deps.t
 * @param {import('./panel.js').PanelHandlers} deps.handlers
 * @param {import('./carPanel.js').CarHandlers} deps.carHandlers
 * @param {(index: number) => void} deps.openRecent
 * @param {() => void} deps.switchLanguage
 * @param {{ get: (key: string) => unknown, set: (key: string, value: unknown) => void }} deps.prefs
 */
export function buildChrome({ host, lang, t, handlers, carHandlers, openRecent, switchLanguage, prefs }) {
  const focused = focusKey(host.ownerDocument.activeElement);
  const number = new Intl.NumberFormat(lang === 'zh' ? 'zh-CN' : 'en').format;
  const panel = createPanel(t, handlers, number);
  const matrix = createMatrixPanel(t);
  const precise = new Intl.NumberFormat(lang === 'zh' ? 'zh-CN' : 'en', { maximumFractionDigits: 6 }).format;
  const libraries = createLibrariesPanel(t, precise);
  const carPanel = createCarPanel(t, carHandlers);
  const recentPanel = createRecentPanel(t, openRecent, lang);
  const langButton = h('button', {
    type: 'button',
    class: 'lang',
    'data-action': 'lang',
    'aria-label': t('lang.label'),
    text: t('lang.switch'),
  });
  langButton.addEventListener('click', switchLanguage);
  const { curve, show, edit, file } = panel.sections;
  host.replaceChildren(
    h('header', { class: 'panel-header' }, [h('h1', { text: t('app.title') }), langButton]),
    collapsible(curve, 'curve', prefs),
    collapsible(carPanel.element, 'car', prefs),
    collapsible(show, 'show', prefs),
    collapsible(edit, 'edit', prefs),
    collapsible(file, 'file', prefs),
    collapsible(recentPanel.element, 'recent', prefs),
    collapsible(matrix.element, 'matrix', prefs),
    collapsible(libraries.element, 'libraries', prefs, false),
  );
  if (focused) /** @type {HTMLElement | SVGElement | null} */ (host.querySelector(focused))?.focus();
  return { panel, matrix, libraries, carPanel, recentPanel };
}

/** A selector that finds the same control again after a rebuild. @param {Element | null} el */
function focusKey(el) {
  // Any element: the easing picker's handles are SVG.
  if (!el || !(el instanceof Element)) return '';
  if (el.id) return `#${CSS.escape(el.id)}`;
  const action = el.getAttribute('data-action');
  if (action) return `[data-action="${CSS.escape(action)}"]`;
  const section = el.tagName === 'SUMMARY' ? el.parentElement?.getAttribute('data-section') : null;
  if (section) return `[data-section="${CSS.escape(section)}"] > summary`;
  const forId = el.getAttribute('for');
  if (forId) return `label[for="${CSS.escape(forId)}"]`;
  const explainKey = el.getAttribute('data-explain');
  return explainKey ? `[data-explain="${CSS.escape(explainKey)}"]` : '';
}
