import { h } from './dom.js';
import { ZOOM_STEP } from './viewCamera.js';

/**
 * The view's buttons, in the canvas's corner: zoom out, the zoom (pressing it goes back to
 * 100 %), zoom in, Fit, the hand (a drag pans while it is pressed: the way to pan for a
 * mouse without a middle button, or a pen) and the Sketch tool's pencil. Rebuilt in the page's language on a switch.
 * @param {HTMLElement} host where the toolbar goes (the canvas's container)
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {{ toggleHand: () => void, hand: () => boolean }} deps.gestures
 * @param {() => { on: () => boolean, toggle: () => void } | undefined} deps.sketch
 */
export function createViewTools(host, { store, camera, gestures, sketch }) {
  // A labelled group, not a toolbar: a toolbar promises arrow-key movement between its buttons.
  const bar = h('div', { class: 'view-tools', role: 'group' });
  host.append(bar);
  /** @type {(key: string, vars?: Record<string, string | number>) => string} */
  let t = (k) => k;
  /** @type {HTMLButtonElement | null} */
  let zoomButton = null;
  /** @type {HTMLButtonElement | null} */
  let handButton = null;
  /** @type {HTMLButtonElement | null} */
  let sketchButton = null;
  let shown = '';

  /** @param {string} action @param {string} text @param {string} label @param {() => void} run */
  const button = (action, text, label, run) => {
    const b = h('button', { type: 'button', 'data-action': action, 'aria-label': label, title: label, text });
    b.addEventListener('click', run);
    return b;
  };

  function update() {
    const percent = `${formatZoom(camera.current().zoom)} %`;
    if (zoomButton && percent !== shown) {
      shown = percent;
      zoomButton.textContent = percent;
      const label = t('view.zoomReset', { zoom: percent });
      zoomButton.setAttribute('aria-label', label);
      zoomButton.title = label;
    }
    // This runs on every change (the car moving too): the DOM is written only when it differs.
    const pressed = String(gestures.hand());
    if (handButton && handButton.getAttribute('aria-pressed') !== pressed) handButton.setAttribute('aria-pressed', pressed);
    const drawing = String(sketch()?.on() ?? false);
    if (sketchButton && sketchButton.getAttribute('aria-pressed') !== drawing) sketchButton.setAttribute('aria-pressed', drawing);
  }

  // Every change: a camera also arrives with a whole view (a Recent entry, an import); update
  // only writes what differs.
  store.subscribe(() => update());

  return {
    /** Builds the buttons in a language. @param {(key: string, vars?: Record<string, string | number>) => string} translate */
    rebuild(translate) {
      t = translate;
      shown = '';
      bar.setAttribute('aria-label', t('view.label'));
      zoomButton = button('view.zoomReset', '', '', () => camera.resetZoom());
      handButton = button('view.hand', '', t('view.hand'), () => gestures.toggleHand());
      handButton.append(panIcon(bar.ownerDocument));
      sketchButton = button('view.sketch', '', t('view.sketch'), () => sketch()?.toggle());
      sketchButton.append(icon(bar.ownerDocument, PENCIL));
      bar.replaceChildren(
        button('view.zoomOut', '−', t('view.zoomOut'), () => camera.zoomBy(1 / ZOOM_STEP)),
        zoomButton,
        button('view.zoomIn', '+', t('view.zoomIn'), () => camera.zoomBy(ZOOM_STEP)),
        button('view.fit', t('view.fit'), t('view.fitHint'), () => camera.fit()),
        handButton,
        sketchButton,
      );
      update();
    },
    update,
  };
}

/** The zoom as a percentage: whole above 10 %, one decimal below (5 % is 0.05×). @param {number} zoom */
export function formatZoom(zoom) {
  const p = zoom * 100;
  return p >= 10 ? String(Math.round(p)) : p.toFixed(1);
}

/** A pencil: the Sketch tool's usual picture. */
const PENCIL = 'M11.3 1.3l3.4 3.4-9 9H2.3v-3.4zM10 4.4l1.6 1.6 1.2-1.2-1.6-1.6z';

/** Four arrows: the pan tool's usual picture (an emoji hand needs a font the page may lack). @param {Document} page */
const panIcon = (page) =>
  icon(page, 'M8 1l2.5 2.5H9v3.5h3.5V5.5L15 8l-2.5 2.5V9H9v3.5h1.5L8 15l-2.5-2.5H7V9H3.5v1.5L1 8l2.5-2.5V7H7V3.5H5.5z');

/** A 16 px icon of one filled path. @param {Document} page @param {string} d */
function icon(page, d) {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = page.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '16');
  svg.setAttribute('height', '16');
  svg.setAttribute('aria-hidden', 'true');
  const path = page.createElementNS(ns, 'path');
  path.setAttribute('d', d);
  path.setAttribute('fill', 'currentColor');
  svg.append(path);
  return svg;
}
