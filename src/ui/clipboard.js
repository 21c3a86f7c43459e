import { exportJson } from '../export/exportJson.js';
import { importJson } from '../export/importJson.js';
import { UserError } from '../state/userError.js';
import { pointBounds, showsWhole } from '../view/camera.js';
import { typesText } from './typesText.js';

/** Pasted points land this far (CSS px on screen) down and right of the copies, so both show. */
const PASTE_OFFSET = 24;

/**
 * Copy and paste of the selected points (Ctrl/Cmd+C, V) through the system clipboard, so they go
 * between tabs: the clipboard holds the same JSON as the file export (the selected points, the
 * curve's settings and the view), and pasting reads it as an import would, refusing anything
 * else with a message and changing nothing. Pasted points go in after the selection, offset so
 * they are seen (each paste of the same copy one offset further, so none hides another; moved
 * into view when they would not be seen), and become the selection; one undo step. Both say
 * what they did in the status line.
 * @param {Document} page
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {import('./viewCamera.js').ViewCamera} deps.camera
 * @param {(error: unknown) => void} deps.refused says why a paste was refused
 * @param {(text: string) => void} [deps.notify] says what was copied or pasted
 * @param {(key: string, vars?: Record<string, string | number>) => string} [deps.t]
 */
export function attachClipboard(page, { store, camera, refused, notify = () => {}, t = (k) => k }) {
  // In a text field copy and paste are the text's; after a click on a checkbox they are the points'.
  const inText = () => typesText(page.activeElement);
  /**
   * The last text copied or pasted here, and how far (world units) its last paste was moved
   * from where the copies were: the next paste of it goes one offset further from there.
   */
  let last = { text: '', shift: { x: 0, y: 0 } };
  /** Pastes are read one after another: each goes on from where the one before it went. */
  let queue = Promise.resolve();

  page.addEventListener('copy', (e) => {
    const { doc, view, selection } = store.getState();
    if (inText() || !e.clipboardData) return;
    if (selection.length === 0) {
      // Text selected in the page is the browser's to copy; with none, say why nothing was.
      if (!page.getSelection()?.toString()) notify(t('status.copied.none'));
      return;
    }
    const points = selection.map((i) => doc.points[i]);
    const text = exportJson({ doc: { ...doc, points }, view }).text;
    e.clipboardData.setData('text/plain', text);
    e.preventDefault();
    last = { text, shift: { x: 0, y: 0 } };
    notify(t(`status.copied.${points.length === 1 ? 'one' : 'many'}`, { n: points.length }));
  });

  page.addEventListener('paste', (e) => {
    if (inText() || !e.clipboardData) return;
    const text = e.clipboardData.getData('text/plain');
    if (text === '') return;
    e.preventDefault();
    if (!looksLikeJson(text)) {
      refused(new UserError('clipboard.noPoints', {}, 'the clipboard holds no points'));
      return;
    }
    queue = queue
      .then(() => importJson(new Blob([text])))
      .then(({ doc }) => {
        const shift = paste(store, camera, doc.points, text === last.text ? last.shift : { x: 0, y: 0 });
        if (!shift) return;
        last = { text, shift };
        const n = doc.points.length;
        notify(t(`status.pasted.${n === 1 ? 'one' : 'many'}`, { n }));
      })
      .catch(refused);
  });
}

/** Whether text could be a file's JSON (an object): anything else is no points at all. @param {string} text */
const looksLikeJson = (text) => text.trimStart().startsWith('{');

/**
 * Inserts copies of points after the selection (at the end when none), one offset on from the
 * last paste of them, in view: where that would not be seen, centred in the view (and one
 * offset on from there if the last paste went there already).
 * @param {import('../state/store.js').Store} store @param {import('./viewCamera.js').ViewCamera} camera
 * @param {ReadonlyArray<import('../state/document.js').DocPoint>} points world units, as copied
 * @param {{x: number, y: number}} after how far the last paste of them was moved, world units
 * @returns {{x: number, y: number} | null} how far these were moved; null when none went in
 */
function paste(store, camera, points, after) {
  if (points.length === 0) return null;
  const { selection, doc } = store.getState();
  const c = camera.current();
  const step = PASTE_OFFSET / c.zoom;
  const box = /** @type {import('../view/camera.js').Bounds} */ (pointBounds(points));
  const shifted = (/** @type {{x: number, y: number}} */ d) => ({
    minX: box.minX + d.x,
    minY: box.minY + d.y,
    maxX: box.maxX + d.x,
    maxY: box.maxY + d.y,
  });
  const size = { width: camera.visible().width * c.zoom, height: camera.visible().height * c.zoom };
  let shift = { x: after.x + step, y: after.y + step };
  if (!showsWhole(c, size, shifted(shift))) {
    // From far away (another tab's view), or walked off the view: centred on this view instead.
    shift = { x: c.x - (box.minX + box.maxX) / 2, y: c.y - (box.minY + box.maxY) / 2 };
    if (shift.x === after.x && shift.y === after.y) shift = { x: shift.x + step, y: shift.y + step };
  }
  const at = selection.length > 0 ? /** @type {number} */ (selection.at(-1)) + 1 : doc.points.length;
  const pasted = points.map((p) => ({ ...p, x: p.x + shift.x, y: p.y + shift.y }));
  store.actions.insertPoints(at, pasted);
  // Only the pasted points must show: a view zoomed into part of a long path stays where it is.
  camera.reveal(pasted);
  return shift;
}
