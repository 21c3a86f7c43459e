import { drawFitPreview } from '../render/drawFitPreview.js';
import { h } from './dom.js';
import { errorText } from './errorText.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {ReturnType<typeof import('../export/importPath.js').importPath>} PathFit */

/**
 * @typedef {object} ImportHandlers what the dialog asks of the page (src/ui/fileActions.js does it)
 * @property {(d: string, options: { tolerance: number }) => PathFit} fitPath fits, changing nothing
 * @property {(file: Blob) => Promise<import('../export/importSvg.js').SvgShape[]>} readSvg
 * @property {(fit: PathFit, how: 'path', about: { name?: string, tolerance: number }) => void} applyFit
 * @property {() => { tension: number, ends: 'duplicate' | 'reflect', alpha: number }} curve the
 *   curve's settings the fit uses (for the preview)
 */

/** The preview's size, CSS px (it scales down with the dialog on a phone). */
const PREVIEW = Object.freeze({ width: 720, height: 240 });
/** How long typing pauses before the path is fitted again, ms. */
const SETTLE_MS = 250;

/**
 * "Import SVG path": a modal dialog that takes an SVG file (and, when it has several shapes, the
 * one chosen) or pasted path data, fits it with the fewest knots within a tolerance, shows the
 * fit — "n knots, max deviation x px", and the path under the fitted curve — and applies it as
 * one undoable replacement. Nothing changes until Import; a path that cannot be read says why.
 * @param {T} t @param {ImportHandlers} on
 */
export function createImportDialog(t, on) {
  const { dialog, fileInput, fileLabel, shapeSelect, shapeRow, text, tolerance, canvas, result, apply, cancel } = elementsOf(t);
  /** @type {import('../export/importSvg.js').SvgShape[]} */
  let shapes = [];
  let [name, fitted, timer] = ['', '', 0];
  /** @type {PathFit | null} the fit of `fitted` (the tolerance and the text): what Import applies */
  let fit = null;
  const asked = () => `${Number(tolerance.value)} ${text.value}`;

  const show = (/** @type {PathFit | null} */ made, /** @type {string} */ message) => {
    fit = made;
    fitted = made ? asked() : '';
    apply.disabled = made === null;
    result.textContent = message;
    preview(canvas, made && { ...on.curve(), d: text.value, points: made.points, closed: made.closed });
  };
  // What Import would apply is always the fit of the text shown: none while a new one is due.
  const stale = () => {
    clearTimeout(timer);
    fit = null;
    apply.disabled = true;
  };
  const refit = () => {
    // The same text and tolerance again (a field left with what it had): the fit stands.
    if (fit && fitted === asked()) return;
    stale();
    if (text.value.trim() === '') return show(null, t('importPath.empty'));
    result.textContent = t('importPath.fitting');
    // Fitted after the page has painted "Fitting…": a long path takes a moment.
    timer = window.setTimeout(() => {
      try {
        const made = on.fitPath(text.value, { tolerance: Number(tolerance.value) });
        const counts = t('importPath.result', { knots: made.knots, deviation: made.maxDeviation.toFixed(2) });
        show(made, made.subpaths > 1 ? `${counts} ${t('importPath.subpaths', { count: made.subpaths })}` : counts);
      } catch (e) {
        show(null, t('importPath.failed', { reason: errorText(t, e) }));
      }
    }, 0);
  };
  /** @param {Blob & { name?: string }} file */
  const load = async (file) => {
    try {
      shapes = await on.readSvg(file);
    } catch (e) {
      return show(null, t('importPath.failed', { reason: errorText(t, e) }));
    }
    name = file.name ?? '';
    shapeSelect.replaceChildren(...shapes.map((s, i) => h('option', { value: i, text: `${s.label} — ${s.d.slice(0, 48)}` })));
    shapeRow.hidden = shapes.length < 2;
    text.value = shapes[0].d;
    refit();
  };

  pickFile(fileInput, fileLabel, load);
  shapeSelect.addEventListener('change', () => {
    text.value = shapes[Number(shapeSelect.value)]?.d ?? '';
    refit();
  });
  const typed = () => {
    if (fit && fitted === asked()) return;
    stale();
    timer = window.setTimeout(refit, SETTLE_MS);
  };
  text.addEventListener('input', typed);
  tolerance.addEventListener('input', typed);
  tolerance.addEventListener('change', refit);
  apply.addEventListener('click', () => {
    if (!fit) return;
    // The shape by its name too when the file had several.
    const label = shapes.length > 1 ? `${name} ${shapes[Number(shapeSelect.value)].label}` : name;
    try {
      on.applyFit(fit, 'path', { name: label, tolerance: Number(tolerance.value) });
      dialog.close?.();
    } catch (e) {
      show(null, t('importPath.failed', { reason: errorText(t, e) }));
    }
  });
  cancel.addEventListener('click', () => dialog.close?.());
  dialog.addEventListener('close', () => clearTimeout(timer));

  return {
    element: dialog,
    /**
     * Opens the dialog, with a file's shapes when one is given (a dropped SVG file).
     * @param {Blob & { name?: string }} [file]
     * @returns {Promise<void>} done when the file is read (its fit follows)
     */
    async open(file) {
      if (!dialog.open) dialog.showModal?.();
      if (file) await load(file);
      else refit();
      (file ? apply : text).focus();
    },
  };
}

/**
 * A file input opened by its label (a button to the eye and the one Tab stop, Enter or Space
 * opens it), each chosen file handed over.
 * @param {HTMLInputElement} input @param {HTMLElement} label @param {(file: File) => void} chosen
 */
function pickFile(input, label, chosen) {
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) chosen(file);
    input.value = '';
  });
  label.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      input.click();
    }
  });
}

/** The dialog and its controls. @param {T} t */
function elementsOf(t) {
  const fileInput = h('input', {
    type: 'file',
    accept: 'image/svg+xml,.svg',
    id: 'import-svg-file',
    class: 'visually-hidden',
    tabindex: -1,
  });
  const fileLabel = h('label', {
    for: 'import-svg-file',
    class: 'button',
    role: 'button',
    tabindex: 0,
    text: t('importPath.file'),
  });
  const shapeSelect = h('select', { id: 'import-shape' });
  const shapeRow = h('div', { class: 'field', hidden: true }, [
    h('label', { for: 'import-shape', text: t('importPath.shape') }),
    shapeSelect,
  ]);
  const text = /** @type {HTMLTextAreaElement} */ (
    h('textarea', { id: 'import-d', rows: 4, spellcheck: 'false', placeholder: t('importPath.placeholder') })
  );
  const tolerance = /** @type {HTMLInputElement} */ (
    h('input', { id: 'import-tolerance', type: 'number', min: 0.05, max: 100, step: 0.05, value: 1 })
  );
  const canvas = /** @type {HTMLCanvasElement} */ (
    h('canvas', { class: 'import-preview', role: 'img', 'aria-label': t('importPath.preview') })
  );
  const result = h('p', { class: 'hint', id: 'import-result', role: 'status' });
  const apply = /** @type {HTMLButtonElement} */ (
    h('button', { type: 'button', 'data-action': 'import.apply', text: t('importPath.apply') })
  );
  const cancel = h('button', { type: 'button', 'data-action': 'import.cancel', text: t('importPath.cancel') });
  const dialog = /** @type {HTMLDialogElement} */ (
    h('dialog', { id: 'import-dialog', class: 'export-dialog', 'aria-labelledby': 'import-dialog-title' }, [
      h('h2', { id: 'import-dialog-title', text: t('importPath.title') }),
      h('div', { class: 'row wrap' }, [fileLabel, fileInput]),
      shapeRow,
      h('div', { class: 'field' }, [h('label', { for: 'import-d', text: t('importPath.d') }), text]),
      h('div', { class: 'field' }, [h('label', { for: 'import-tolerance', text: t('importPath.tolerance') }), tolerance]),
      canvas,
      result,
      h('div', { class: 'row wrap' }, [apply, cancel]),
    ])
  );
  return { dialog, fileInput, fileLabel, shapeSelect, shapeRow, text, tolerance, canvas, result, apply, cancel };
}

/**
 * Draws a fit on the preview canvas at the device's resolution (nothing where there is no 2D
 * context, as in a test's DOM).
 * @param {HTMLCanvasElement} canvas @param {Parameters<typeof drawFitPreview>[1]} fit
 */
function preview(canvas, fit) {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = PREVIEW.width * dpr;
  canvas.height = PREVIEW.height * dpr;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  drawFitPreview(ctx, fit, PREVIEW);
}
