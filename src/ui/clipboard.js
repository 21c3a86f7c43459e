import { exportJson } from '../export/exportJson.js';
import { importJson } from '../export/importJson.js';
import { UserError } from '../state/userError.js';
import { pointBounds, showsWhole } from '../view/camera.js';

/** Pasted points land this far (CSS px on screen) down and right of the copies, so both show. */
const PASTE_OFFSET = 24;
/** Elements where copy and paste are the text's: the points are left alone there. */
const TEXT = Object.freeze(['INPUT', 'TEXTAREA', 'SELECT']);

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
  const inText = () => TEXT.includes(/** @type {HTMLElement | null} */ (page.activeElement)?.tagName ?? '');
  /** The last text copied or pasted here, and how many times it was pasted since. */
  let last = { text: '', pasted: 0 };

  page.addEventListener('copy', (e) => {
    const { doc, view, selection } = store.getState();
    if (inText() || selection.length === 0 || !e.clipboardData) return;
    const points = selection.map((i) => doc.points[i]);
    const text = exportJson({ doc: { ...doc, points }, view }).text;
    e.clipboardData.setData('text/plain', text);
    e.preventDefault();
    last = { text, pasted: 0 };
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
    const times = text === last.text ? last.pasted + 1 : 1;
    importJson(new Blob([text]))
      .then(({ doc }) => {
        const n = doc.points.length;
        if (paste(store, camera, doc.points, times)) notify(t(`status.pasted.${n === 1 ? 'one' : 'many'}`, { n }));
        last = { text, pasted: times };
      })
      .catch(refused);
  });
}

/** Whether text could be a file's JSON (an object): anything else is no points at all. @param {string} text */
const looksLikeJson = (text) => text.trimStart().startsWith('{');

/**
 * Inserts copies of points after the selection (at the end when none), offset, in view.
 * @param {import('../state/store.js').Store} store @param {import('./viewCamera.js').ViewCamera} camera
 * @param {ReadonlyArray<import('../state/document.js').DocPoint>} points world units
 * @param {number} times the how-manyth paste of this copy: the offset is that many steps
 * @returns {boolean} whether any point went in
 */
function paste(store, camera, points, times) {
  if (points.length === 0) return false;
  const { selection, doc } = store.getState();
  const zoom = camera.current().zoom;
  let dx = (times * PASTE_OFFSET) / zoom;
  let dy = (times * PASTE_OFFSET) / zoom;
  const box = /** @type {import('../view/camera.js').Bounds} */ (pointBounds(points));
  const moved = { minX: box.minX + dx, minY: box.minY + dy, maxX: box.maxX + dx, maxY: box.maxY + dy };
  const size = { width: camera.visible().width * zoom, height: camera.visible().height * zoom };
  if (!showsWhole(camera.current(), size, moved)) {
    // From far away (another tab's view): centred on this view instead.
    const c = camera.current();
    dx = c.x - (box.minX + box.maxX) / 2;
    dy = c.y - (box.minY + box.maxY) / 2;
  }
  const at = selection.length > 0 ? /** @type {number} */ (selection.at(-1)) + 1 : doc.points.length;
  store.actions.insertPoints(
    at,
    points.map((p) => ({ ...p, x: p.x + dx, y: p.y + dy })),
  );
  // Only the pasted points must show: a view zoomed into part of a long path stays where it is.
  camera.reveal({ minX: box.minX + dx, minY: box.minY + dy, maxX: box.maxX + dx, maxY: box.maxY + dy });
  return true;
}
