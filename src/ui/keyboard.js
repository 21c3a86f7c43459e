import { pointOnSegment } from '../spline/index.js';
import { typesText } from './typesText.js';
import { ZOOM_STEP } from './viewCamera.js';

/** How far a point added after the last one lands, in world units, when there is no chord to follow. */
const APPEND_STEP = 60;

/** Elements where Space already means something: it does not play there. */
const SPACE_TAKEN = Object.freeze(['BUTTON', 'INPUT', 'SELECT', 'TEXTAREA', 'LABEL', 'SUMMARY']);

/**
 * @typedef {object} Keys what the keys act on
 * @property {HTMLCanvasElement} canvas
 * @property {import('../state/store.js').Store} store
 * @property {(error: unknown) => void} notify says why an edit was refused
 * @property {() => boolean} dragging whether a pointer is dragging a point
 * @property {() => void} cancelDrag
 * @property {() => import('../state/derive.js').Derived} derived
 * @property {() => void} togglePlay plays or pauses the car
 * @property {import('./viewCamera.js').ViewCamera} camera
 * @property {{ holdHand: (down: boolean) => void }} gestures the hand (H held: a drag pans)
 * @property {{ toggle: () => void }} sketch the Sketch tool (P switches it)
 */

/**
 * Keyboard editing. On the canvas: `]` / `[` or Page Down / Page Up step through the points
 * (Home / End: first / last), arrows nudge 1 unit (Shift: 10) as one undo step per burst,
 * Insert or N adds a point after the selected one (at its segment's midpoint), Delete /
 * Backspace remove, Escape deselects. Tab is left to the browser: one Tab leaves the canvas,
 * however many points there are. Anywhere: Ctrl/Cmd+Z undo, Ctrl/Cmd+Shift+Z or Ctrl+Y redo,
 * Space plays and pauses the car (except where Space already means something: a button, a
 * field, a label), and outside text fields `+` / `-` zoom about the centre, `0` goes back to
 * 100 %, F fits the path, H held makes a drag pan and P switches the Sketch tool. While a pointer drags a point, keys that
 * change the points wait for its release: they never act on a point the drag is about to move.
 * @param {HTMLCanvasElement} canvas
 * @param {import('../state/store.js').Store} store
 * @param {(error: unknown) => void} notify
 * @param {Pick<Keys, 'dragging' | 'cancelDrag' | 'derived' | 'togglePlay' | 'camera' | 'gestures' | 'sketch'>} tools
 */
export function attachKeyboard(canvas, store, notify, tools) {
  /** @type {Keys} */
  const keys = { canvas, store, notify, ...tools };
  const page = canvas.ownerDocument;
  canvas.addEventListener('keydown', (e) => canvasKey(e, keys));
  page.addEventListener('keydown', (e) => {
    // A modal dialog (export, import) has the keyboard: nothing acts behind it.
    if (/** @type {Element | null} */ (e.target)?.closest?.('dialog')) return;
    if (e.key === ' ') playKey(e, keys);
    else if (!viewKey(e, keys) && !selectAllKey(e, keys)) undoKey(e, keys);
  });
  page.addEventListener('keyup', (e) => {
    if (e.key === 'h' || e.key === 'H') keys.gestures.holdHand(false);
  });
  // A key released in another window never arrives: the hand must not stay on.
  page.defaultView?.addEventListener('blur', () => keys.gestures.holdHand(false));
}

/**
 * The view's keys, outside text fields: + (or =) and − zoom by ZOOM_STEP about the centre, 0
 * resets to 100 %, F fits the path, H held pans, P switches the Sketch tool. Ctrl/Cmd with them is the browser's own zoom.
 * @param {KeyboardEvent} e @param {Keys} keys @returns {boolean} whether the key was one of them
 */
function viewKey(e, { camera, gestures, sketch }) {
  if (e.ctrlKey || e.metaKey || e.altKey) return false;
  if (typesText(e.target)) return false;
  const key = e.key.toLowerCase();
  const act = /** @type {Record<string, () => void>} */ ({
    '+': () => camera.zoomBy(ZOOM_STEP),
    '=': () => camera.zoomBy(ZOOM_STEP),
    '-': () => camera.zoomBy(1 / ZOOM_STEP),
    0: () => camera.resetZoom(),
    f: () => camera.fit(),
    h: () => gestures.holdHand(true),
    p: () => sketch.toggle(),
  })[key];
  if (!act) return false;
  e.preventDefault();
  act();
  return true;
}

/** The keys that select and edit points, on the canvas. @param {KeyboardEvent} e @param {Keys} keys */
function canvasKey(e, keys) {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const { store, notify, dragging, cancelDrag } = keys;
  const { actions } = store;
  const { doc, selected, selection } = store.getState();
  const n = doc.points.length;
  const step = stepKey(e.key);
  if (step !== null) {
    e.preventDefault();
    if (n > 0 && !dragging()) actions.select(step === 'first' ? 0 : step === 'last' ? n - 1 : stepFrom(selected, step, n));
    return;
  }
  if (e.key === 'Escape') {
    // During a drag, Escape cancels it (the point goes back); otherwise it deselects.
    if (dragging()) cancelDrag();
    else actions.select(-1);
    return;
  }
  const adds = e.key === 'Insert' || e.key === 'n' || e.key === 'N';
  const edits = adds || e.key === 'Delete' || e.key === 'Backspace' || arrow(e.key);
  if (!edits) return;
  e.preventDefault();
  if (dragging()) return;
  try {
    if (adds) addAfter(selected, keys);
    else if (selected < 0) return;
    else if (e.key === 'Delete' || e.key === 'Backspace') {
      if (selection.length > 1) actions.deleteSelection();
      else actions.deletePoint(selected);
    } else {
      const [dx, dy] = /** @type {[number, number]} */ (arrow(e.key)).map((v) => v * (e.shiftKey ? 10 : 1));
      const p = doc.points[selected];
      if (selection.length > 1) {
        const places = selection.map((i) => ({ x: doc.points[i].x + dx, y: doc.points[i].y + dy }));
        actions.moveSelection(places, `nudge:${selection.join(',')}`);
      } else actions.movePoint(selected, p.x + dx, p.y + dy, `nudge:${selected}`);
    }
  } catch (err) {
    notify(err);
  }
}

/**
 * Adds a point after `selected` (the last point when none is): mid-segment, or past the end.
 * @param {number} selected @param {Pick<Keys, 'camera' | 'store' | 'derived'>} keys
 */
function addAfter(selected, { camera, store, derived }) {
  const { actions } = store;
  const { doc } = store.getState();
  const n = doc.points.length;
  const seen = camera.visible();
  if (n === 0) {
    actions.addPoint(seen.x + seen.width / 2, seen.y + seen.height / 2);
    return;
  }
  const k = selected >= 0 ? selected : n - 1;
  const { spline } = derived();
  if (k < spline.segments) {
    const p = pointOnSegment(spline.coeffs, k, 0.5);
    actions.insertPoint(k + 1, p.x, p.y);
    return;
  }
  // After the last point of an open path: continue along the last chord.
  const last = doc.points[n - 1];
  const prev = n > 1 ? doc.points[n - 2] : { x: last.x - APPEND_STEP, y: last.y };
  const len = Math.hypot(last.x - prev.x, last.y - prev.y) || 1;
  const d = Math.min(len, APPEND_STEP * 2) / len;
  // Kept in view: a point added from the keyboard is one the user can see and reach.
  const x = Math.min(Math.max(last.x + (last.x - prev.x) * d, seen.x), seen.x + seen.width);
  const y = Math.min(Math.max(last.y + (last.y - prev.y) * d, seen.y), seen.y + seen.height);
  actions.insertPoint(n, x, y);
}

/**
 * Ctrl/Cmd+A selects every point, anywhere but in a text field (where it selects the text).
 * @param {KeyboardEvent} e @param {Keys} keys @returns {boolean} whether it acted
 */
function selectAllKey(e, { store, dragging }) {
  if (!(e.ctrlKey || e.metaKey) || e.altKey || e.shiftKey || e.key.toLowerCase() !== 'a') return false;
  if (typesText(e.target)) return false;
  e.preventDefault();
  if (!dragging()) store.actions.selectAll();
  return true;
}

/** Undo and redo, anywhere but in a text or number field (which has its own). @param {KeyboardEvent} e @param {Keys} keys */
function undoKey(e, { store, dragging }) {
  if (!(e.ctrlKey || e.metaKey) || e.altKey) return;
  const target = /** @type {HTMLElement | null} */ (e.target);
  if (
    target &&
    (target.tagName === 'TEXTAREA' ||
      (target.tagName === 'INPUT' && ['text', 'number'].includes(/** @type {HTMLInputElement} */ (target).type)))
  )
    return;
  const key = e.key.toLowerCase();
  const undo = key === 'z' && !e.shiftKey;
  const redo = (key === 'z' && e.shiftKey) || (key === 'y' && e.ctrlKey);
  if (!undo && !redo) return;
  e.preventDefault();
  if (dragging()) return;
  if (undo) store.actions.undo();
  else store.actions.redo();
}

/** Space: play or pause the car. @param {KeyboardEvent} e @param {Keys} keys */
function playKey(e, { togglePlay }) {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  if (SPACE_TAKEN.includes(/** @type {HTMLElement} */ (e.target)?.tagName)) return;
  e.preventDefault();
  togglePlay();
}

/** @param {string} key @returns {1 | -1 | 'first' | 'last' | null} */
function stepKey(key) {
  if (key === ']' || key === 'PageDown') return 1;
  if (key === '[' || key === 'PageUp') return -1;
  if (key === 'Home') return 'first';
  if (key === 'End') return 'last';
  return null;
}

/** The next point in a direction, wrapping round. @param {number} selected @param {1 | -1} step @param {number} n */
function stepFrom(selected, step, n) {
  if (selected < 0) return step > 0 ? 0 : n - 1;
  return (selected + step + n) % n;
}

/** @param {string} key @returns {[number, number] | null} */
function arrow(key) {
  return (
    /** @type {Record<string, [number, number]>} */ ({
      ArrowLeft: [-1, 0],
      ArrowRight: [1, 0],
      ArrowUp: [0, -1],
      ArrowDown: [0, 1],
    })[key] ?? null
  );
}
