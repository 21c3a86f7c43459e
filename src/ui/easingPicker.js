import { bezierOf, parseEasing } from '../motion/easing.js';

const SVG = 'http://www.w3.org/2000/svg';
/** The five named curves offered as buttons: the ones every CSS author knows. */
export const PICKED_EASINGS = Object.freeze(['linear', 'ease', 'ease-in', 'ease-out', 'ease-in-out']);
/** Output progress the editor shows, below 0 and above 1 for overshoot. */
const Y_RANGE = Object.freeze({ min: -0.35, max: 1.35 });
/** The handles' hit circle, in units of the editor: about 24 CSS px across at its size. */
const HIT_RADIUS = 0.1;

/**
 * The easing curve picker: the five named easings as small buttons with their curves, and the
 * current easing drawn large (progress of time across, progress of distance up), with the two
 * handles of a cubic-bezier() to drag (or move with the arrow keys, 0.01 a press; Shift 0.1).
 * SVG, so the handles are elements to point at and focus, at any zoom. Each handle is a
 * two-dimensional slider: its value is its x (time, 0–1), its text says x and y (y may be any
 * number, as cubic-bezier() allows: dragged past the editor's edge it goes on).
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {(easing: string, dragging: boolean) => void} choose called with the new easing (CSS
 *   text); dragging: a handle moved (a drag or a key), whose steps make one undo step
 */
export function createEasingPicker(t, choose) {
  const buttons = PICKED_EASINGS.map((name) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'easing-choice';
    b.dataset.easing = name;
    b.dataset.action = `easing.${name}`;
    b.title = name;
    b.setAttribute('aria-label', name);
    b.append(thumbnail(name));
    b.addEventListener('click', () => choose(name, false));
    return b;
  });
  const row = document.createElement('div');
  row.className = 'row easing-choices';
  row.append(...buttons);

  const svg = el('svg', {
    viewBox: `-0.1 ${-Y_RANGE.max - 0.05} 1.2 ${Y_RANGE.max - Y_RANGE.min + 0.1}`,
    class: 'easing-editor',
    role: 'group',
  });
  svg.setAttribute('aria-label', t('timing.easing.editor'));
  const frame = el('rect', { x: 0, y: -1, width: 1, height: 1, class: 'easing-frame' });
  const curve = el('path', { class: 'easing-curve' });
  const arms = [el('line', { class: 'easing-arm' }), el('line', { class: 'easing-arm' })];
  /** @type {SVGGElement[]} */
  const handles = [0, 1].map((i) => {
    const g = el('g', {
      class: 'easing-handle',
      tabindex: 0,
      role: 'slider',
      id: `easing-handle-${i + 1}`,
      'data-handle': i + 1,
      'aria-valuemin': 0,
      'aria-valuemax': 1,
      'aria-roledescription': t('timing.easing.handleRole'),
    });
    g.setAttribute('aria-label', t('timing.easing.handle', { n: i + 1 }));
    // A wide, invisible circle to hit, and the small one that shows.
    g.append(el('circle', { r: HIT_RADIUS, class: 'easing-hit' }), el('circle', { r: 0.045, class: 'easing-dot' }));
    return g;
  });
  svg.append(frame, curve, ...arms, ...handles);
  /** @type {number[] | null} x1, y1, x2, y2 of the current easing, when it is a cubic-bezier */
  let control = null;

  /** @param {number} i @param {number} x @param {number} y */
  const moveHandle = (i, x, y) => {
    if (!control) return;
    const next = [...control];
    next[2 * i] = round(Math.min(1, Math.max(0, x)));
    next[2 * i + 1] = round(y);
    choose(`cubic-bezier(${next.join(', ')})`, true);
  };
  handles.forEach((c, i) => attachHandle(svg, c, i, () => control, moveHandle));

  const element = document.createElement('div');
  element.className = 'easing-picker';
  element.append(row, svg);
  let shown = '';
  return {
    element,
    /** @param {string} easing the current easing, valid (the document's) */
    update(easing) {
      if (easing === shown) return;
      shown = easing;
      curve.setAttribute('d', curvePath(easing, 200));
      control = bezierOf(easing);
      // A named curve is pressed when the easing is that curve, however it is written.
      for (const b of buttons) b.setAttribute('aria-pressed', String(sameCurve(bezierOf(b.dataset.easing ?? ''), control)));
      arms.forEach((a, i) => {
        a.setAttribute('display', control ? 'inline' : 'none');
        if (!control) return;
        const [x0, y0] = i === 0 ? [0, 0] : [1, 1];
        attrs(a, { x1: x0, y1: -y0, x2: control[2 * i], y2: -shownY(control[2 * i + 1]) });
      });
      handles.forEach((c, i) => {
        c.setAttribute('display', control ? 'inline' : 'none');
        if (!control) return;
        // A handle beyond what the editor shows is drawn at its edge (its value is kept).
        attrs(c, { transform: `translate(${control[2 * i]} ${-shownY(control[2 * i + 1])})` });
        attrs(c, {
          'aria-valuenow': control[2 * i],
          'aria-valuetext': t('timing.easing.handleValue', { x: control[2 * i], y: control[2 * i + 1] }),
        });
      });
    },
  };
}

/** @param {number[] | null} a @param {number[] | null} b */
const sameCurve = (a, b) => a !== null && b !== null && a.every((v, i) => v === b[i]);

/**
 * The easing as an SVG path in unit coordinates (y up is −y), sampled evenly in time.
 * @param {string} easing @param {number} n samples
 */
export function curvePath(easing, n) {
  const { at } = parseEasing(easing);
  let d = '';
  for (let i = 0; i <= n; i++) {
    const x = i / n;
    const y = shownY(at(x));
    d += `${i === 0 ? 'M' : 'L'}${x.toFixed(4)} ${(-y).toFixed(4)}`;
  }
  return d;
}

/**
 * A handle's dragging (pointer capture, so a fast drag does not lose it) and its arrow keys.
 * @param {SVGSVGElement} svg @param {SVGGElement} c @param {number} i 0 or 1
 * @param {() => number[] | null} control the current x1, y1, x2, y2
 * @param {(i: number, x: number, y: number) => void} moveHandle
 */
function attachHandle(svg, c, i, control, moveHandle) {
  c.addEventListener('pointerdown', (/** @type {PointerEvent} */ e) => {
    if (e.button !== 0) return; // a right-click or a middle one is not a drag
    e.preventDefault();
    c.focus();
    c.setPointerCapture(e.pointerId);
  });
  c.addEventListener('pointermove', (/** @type {PointerEvent} */ e) => {
    if (!c.hasPointerCapture(e.pointerId)) return;
    const p = toUnit(svg, e);
    if (p) moveHandle(i, p.x, p.y);
  });
  c.addEventListener('keydown', (/** @type {KeyboardEvent} */ e) => {
    const d = e.shiftKey ? 0.1 : 0.01;
    /** @type {Record<string, number[]>} */
    const steps = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
    const step = steps[e.key];
    const at = control();
    if (!step || !at) return;
    e.preventDefault();
    moveHandle(i, at[2 * i] + step[0], at[2 * i + 1] + step[1]);
  });
}

/** @param {string} name */
function thumbnail(name) {
  const svg = el('svg', { viewBox: '-0.1 -1.1 1.2 1.2', class: 'easing-thumb', 'aria-hidden': 'true' });
  svg.append(el('path', { d: curvePath(name, 40) }));
  return svg;
}

/** The unit coordinates under a pointer. @param {SVGSVGElement} svg @param {PointerEvent} e */
function toUnit(svg, e) {
  const m = svg.getScreenCTM();
  if (!m) return null;
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return { x: p.x, y: -p.y };
}

/** @param {number} y output progress, clamped to what the editor shows */
const shownY = (y) => Math.min(Y_RANGE.max, Math.max(Y_RANGE.min, y));

/** @param {number} v to 0.01, the precision a hand can mean */
const round = (v) => Math.round(v * 100) / 100;

/** @param {string} tag @param {Record<string, string | number>} [a] */
function el(tag, a = {}) {
  return attrs(/** @type {any} */ (document.createElementNS(SVG, tag)), a);
}

/** @template {Element} E @param {E} node @param {Record<string, string | number>} a @returns {E} */
function attrs(node, a) {
  for (const [k, v] of Object.entries(a)) node.setAttribute(k, String(v));
  return node;
}
