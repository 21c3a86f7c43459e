import { h } from './dom.js';

/** @typedef {import('../export/formats.js').ExportRow} ExportRow */
/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * The formats that play through a library or a script, which the page's Content-Security-Policy
 * (script-src 'self') does not let run here, and whose pages the CSS export moves the same way
 * (each proven against the app's car in tests/e2e/exportMotion.spec.js).
 */
const PLAYED_AS_CSS = Object.freeze({ waapi: 'Web Animations', gsap: 'GSAP', anime: 'anime.js', lottie: 'lottie-web' });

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
     */
    async show(row, options, makeFile) {
      const name = /** @type {string} */ (row.name);
      const engine = name === 'svg-smil' ? 'svg-smil' : 'css';
      const file = await makeFile(engine, { ...options, page: true, selector: undefined });
      element.hidden = false;
      const library = /** @type {Record<string, string>} */ (PLAYED_AS_CSS)[name];
      caption.textContent = library ? t('exportDialog.previewVia', { library }) : t('exportDialog.previewOwn');
      if (engine === 'svg-smil') showSvg(root, file?.text ?? '');
      else showPage(root, file?.text ?? '', box);
    },
    hide() {
      element.hidden = true;
      root.replaceChildren();
    },
  };
}

/** @param {ShadowRoot} root @param {string} text an SVG that plays by itself */
function showSvg(root, text) {
  const svg = new DOMParser().parseFromString(text, 'image/svg+xml').documentElement;
  for (const s of svg.querySelectorAll('script')) s.remove();
  svg.setAttribute('width', '100%');
  svg.setAttribute('height', '100%');
  root.replaceChildren(root.ownerDocument.importNode(svg, true));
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
  // The stage's box in world px: its offset from the world's origin and its size.
  const stage = /** @type {HTMLElement | null} */ (fit.querySelector('#stage'));
  if (!stage) return;
  const style = getComputedStyle(stage);
  const world = {
    w: parseFloat(style.left) + parseFloat(style.width),
    h: parseFloat(style.top) + parseFloat(style.height),
  };
  const k = Math.min(1, box.clientWidth / world.w, box.clientHeight / world.h);
  if (Number.isFinite(k) && k > 0) {
    // Centred in the box (CSSOM: the policy allows it, as it does not an inline style attribute).
    const dx = Math.max(0, (box.clientWidth - world.w * k) / 2);
    const dy = Math.max(0, (box.clientHeight - world.h * k) / 2);
    fit.style.transformOrigin = '0 0';
    fit.style.transform = `translate(${dx}px, ${dy}px) scale(${k})`;
  }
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
