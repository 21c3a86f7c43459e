/** Elements where Space already means something: it does not play there. */
const SPACE_TAKEN = Object.freeze(['BUTTON', 'INPUT', 'SELECT', 'TEXTAREA', 'LABEL', 'SUMMARY']);

/**
 * The page-wide input that belongs to no panel: the phone's Controls button, a JSON file
 * dropped on the canvas, and Space to play and pause.
 * @param {object} deps
 * @param {Document} deps.doc
 * @param {HTMLCanvasElement} deps.canvas
 * @param {(file: File) => void} deps.importFile
 * @param {() => void} deps.togglePlay
 */
export function attachPageInput({ doc, canvas, importFile, togglePlay }) {
  const toggle = /** @type {HTMLButtonElement} */ (doc.getElementById('panel-toggle'));
  toggle.addEventListener('click', () => {
    const open = doc.body.classList.toggle('panel-open');
    toggle.setAttribute('aria-expanded', String(open));
  });
  canvas.addEventListener('dragover', (e) => e.preventDefault());
  canvas.addEventListener('drop', (e) => {
    e.preventDefault();
    const file = e.dataTransfer?.files?.[0];
    if (file) importFile(file);
  });
  doc.addEventListener('keydown', (e) => {
    if (e.key !== ' ' || e.ctrlKey || e.metaKey || e.altKey) return;
    if (SPACE_TAKEN.includes(/** @type {HTMLElement} */ (e.target)?.tagName)) return;
    e.preventDefault();
    togglePlay();
  });
}
