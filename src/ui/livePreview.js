import { h } from './dom.js';

/** @typedef {import('../export/formats.js').ExportRow} ExportRow */
/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * The formats that play through a library or a script, which the page's Content-Security-Policy
 * (script-src 'self') does not let run here, and whose pages the CSS export moves the same way
 * (each proven against the app's car in tests/e2e/exportMotion.spec.js).
 */
const PLAYED_AS_CSS = Object.freeze({ gsap: 'GSAP', anime: 'anime.js', lottie: 'lottie-web' });

/**
 * A motion export playing inside the export dialog, under the page's Content-Security-Policy:
 * the exported page's own stylesheet adopted into a shadow root (a constructed stylesheet is
 * not inline style), its markup parsed inert and its scripts left out; the animated SVG as it
 * is (SMIL needs no script). Scaled to fit its box; the shadow root keeps its ids apart from the
 * page's.
 * @param {T} t
 */
export function createLivePreview(t) {
  const caption = h('p', { class: 'hint', id: 'export-preview-caption' });
  const box = h('div', { class: 'export-preview', id: 'export-preview' });
  const replay = h('button', { type: 'button', 'data-action': 'export.replay', text: t('exportDialog.replay') });
  const element = h('div', { class: 'export-live', hidden: true }, [
    h('h3', { text: t('exportDialog.preview') }),
    box,
    h('div', { class: 'row' }, [caption, replay]),
  ]);
  const root = box.attachShadow({ mode: 'open' });
  replay.addEventListener('click', () => restart(root));
  return {
    element,
    /**
     * Plays a motion format's page.
     * @param {ExportRow} row
     * @param {Record<string, unknown>} options the dialog's (a snippet's selector means nothing here)
     * @param {(name: string, options?: Record<string, unknown>) => Promise<import('../export/formats.js').ExportFile | null>} makeFile
     * @param {() => boolean} [current] false once the dialog has moved on: nothing is shown then
     */
    async show(row, options, makeFile, current = () => true) {
      const name = /** @type {string} */ (row.name);
      const engine = name === 'svg-smil' ? 'svg-smil' : 'css';
      // At world size, fitted here to the path: a responsive page's own scaling means nothing in a box.
      const file = await makeFile(engine, { ...options, page: true, responsive: false, selector: undefined });
      if (!current()) return;
      element.hidden = false;
      const library = /** @type {Record<string, string>} */ (PLAYED_AS_CSS)[name];
      caption.textContent = library
        ? t('exportDialog.previewVia', { library })
        : t(name === 'waapi' ? 'exportDialog.previewScript' : 'exportDialog.previewOwn');
      if (engine === 'svg-smil') showSvg(root, file?.text ?? '');
      else showPage(root, file?.text ?? '', box);
    },
    hide() {
      element.hidden = true;
      root.replaceChildren();
      root.adoptedStyleSheets = [];
    },
  };
}

/** Room round the path in the preview, px of the world: half a car, and a little more. */
const MARGIN = 36;

/** @param {ShadowRoot} root @param {string} text an SVG that plays by itself */
function showSvg(root, text) {
  const svg = new DOMParser().parseFromString(text, 'image/svg+xml').documentElement;
  for (const s of svg.querySelectorAll('script')) s.remove();
  svg.setAttribute('width', '100%');
  svg.setAttribute('height', '100%');
  // A CSS preview's stylesheet would move this SVG's #follower too.
  root.adoptedStyleSheets = [];
  root.replaceChildren(root.ownerDocument.importNode(svg, true));
  // Fitted to the path itself rather than to the points' box and its margin.
  const road = /** @type {SVGGraphicsElement | null} */ (root.querySelector('#cps-road'));
  const b = road?.getBBox?.();
  if (b && b.width + b.height > 0) {
    const box = [b.x - MARGIN, b.y - MARGIN, b.width + 2 * MARGIN, b.height + 2 * MARGIN];
    root.querySelector('svg')?.setAttribute('viewBox', box.join(' '));
  }
}

/**
 * @param {ShadowRoot} root @param {string} text an exported page (CSS)
 * @param {HTMLElement} box what it is scaled to fit
 */
function showPage(root, text, box) {
  // The style and the scripts come out before parsing: a parsed <style> is refused by the policy
  // (and reported) even in an inert document.
  const css = Array.from(text.matchAll(/<style>([\s\S]*?)<\/style>/g), (m) => m[1]).join('\n');
  const markup = text.replace(/<style>[\s\S]*?<\/style>|<script\b[\s\S]*?<\/script>/g, '');
  const page = new DOMParser().parseFromString(markup, 'text/html');
  const fit = root.ownerDocument.createElement('div');
  fit.append(...Array.from(page.body.children, (el) => root.ownerDocument.importNode(el, true)));
  if (typeof CSSStyleSheet === 'function' && 'adoptedStyleSheets' in root) {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(`:host { display: block; } ${css}`);
    root.adoptedStyleSheets = [sheet];
  }
  root.replaceChildren(fit);
  fitToPath(fit, box);
}

/**
 * Scales and centres a page's stage so that its path (with room for the car) fills the box. The
 * stage sits at its offset from the world's origin; the path's box is in world px (CSSOM: the
 * policy allows it, as it does not an inline style attribute).
 * @param {HTMLElement} fit @param {HTMLElement} box
 */
function fitToPath(fit, box) {
  const stage = /** @type {HTMLElement | null} */ (fit.querySelector('#stage'));
  const road = /** @type {SVGGraphicsElement | null} */ (fit.querySelector('svg.road path'));
  const b = road?.getBBox?.();
  if (!stage || !b || !(b.width + b.height > 0)) return;
  const style = getComputedStyle(stage);
  const x0 = parseFloat(style.left) + b.x - MARGIN;
  const y0 = parseFloat(style.top) + b.y - MARGIN;
  const w = b.width + 2 * MARGIN;
  const h = b.height + 2 * MARGIN;
  const k = Math.min(2, box.clientWidth / w, box.clientHeight / h);
  if (!(Number.isFinite(k) && k > 0)) return;
  const dx = (box.clientWidth - w * k) / 2 - x0 * k;
  const dy = (box.clientHeight - h * k) / 2 - y0 * k;
  fit.style.transformOrigin = '0 0';
  fit.style.transform = `translate(${dx}px, ${dy}px) scale(${k})`;
}

/** Plays the preview again from its start. @param {ShadowRoot} root */
function restart(root) {
  const svg = /** @type {SVGSVGElement | null} */ (root.querySelector('svg'));
  if (svg && 'setCurrentTime' in svg && !root.querySelector('#stage')) {
    svg.setCurrentTime(0);
    svg.unpauseAnimations();
    return;
  }
  for (const a of root.getAnimations?.() ?? []) {
    a.cancel();
    a.play();
  }
}
