import { drawFitPreview } from '../render/drawFitPreview.js';
import { h } from './dom.js';
import { errorText } from './errorText.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */
/** @typedef {ReturnType<typeof import('../export/importPath.js').importPath>} PathFit */

/**
 * @typedef {object} ImportHandlers what the dialog asks of the page (src/ui/fileActions.js does it)
 * @property {(d: string, options: { tolerance: number }) => Generator<void, PathFit, void>} fitSteps
 *   fits in steps (importPathSteps), changing nothing
 * @property {(file: Blob) => Promise<import('../export/importSvg.js').SvgShape[]>} readSvg
 * @property {(fit: PathFit, how: 'path', about: { name?: string, tolerance: number }) => void} applyFit
 * @property {() => { curve: string, tension: number, continuity: number, bias: number, ends: 'duplicate' | 'reflect', alpha: number }} curve the
 *   curve's settings the fit uses (for the preview)
 */

/** The preview's size, CSS px (it scales down with the dialog on a phone). */
const PREVIEW = Object.freeze({ width: 720, height: 240 });
/** How long typing pauses before the path is fitted again, ms. */
const SETTLE_MS = 250;
/** How long the fit works before the page gets a turn, ms: a large path never freezes it. */
const SLICE_MS = 30;

/**
 * "Import SVG path": a modal dialog that takes an SVG file (and, when it has several shapes, the
 * one chosen) or pasted path data, fits it with the fewest knots within a tolerance, shows the
 * fit — "n knots, max deviation x px", and the path under the fitted curve — and applies it as
 * one undoable replacement. Nothing changes until Import; a path that cannot be read says why.
 * A long fit runs in slices, saying how long it has taken; Cancel (or Escape) stops it.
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
  const failed = (/** @type {unknown} */ e) => t('importPath.failed', { reason: errorText(t, e) });
  const runner = createRunner(t, result);

  const show = (/** @type {PathFit | null} */ made, /** @type {string} */ message) => {
    fit = made;
    fitted = made ? asked() : '';
    apply.disabled = made === null;
    result.textContent = message;
    preview(canvas, made && { ...on.curve(), curve: made.curve, d: text.value, points: made.points, closed: made.closed });
  };
  // What Import would apply is always the fit of the text shown: none while a new one is due.
  const stale = () => {
    clearTimeout(timer);
    runner.stop();
    fit = null;
    apply.disabled = true;
  };
  /** @returns {Promise<void>} done when the fit is shown (or given up) */
  const refit = async () => {
    // The same text and tolerance again (a field left with what it had): the fit stands.
    if (fit && fitted === asked()) return;
    stale();
    if (text.value.trim() === '') return show(null, t('importPath.empty'));
    const [d, value] = [text.value, Number(tolerance.value)];
    const outcome = await runner.run(() => on.fitSteps(d, { tolerance: value }));
    if (outcome === null) return;
    if ('error' in outcome) return show(null, failed(outcome.error));
    show(outcome.fit, fitReport(t, outcome.fit, value, on.curve().curve));
  };
  /** @param {Blob & { name?: string }} file */
  const load = async (file) => {
    try {
      shapes = await on.readSvg(file);
    } catch (e) {
      // The last file's shapes and name go with it: what stays in the box is only path data.
      [shapes, name, shapeRow.hidden] = [[], '', true];
      return show(null, failed(e));
    }
    name = file.name ?? '';
    shapeSelect.replaceChildren(...shapes.map((s, i) => h('option', { value: i, text: `${s.label} — ${s.d.slice(0, 48)}` })));
    shapeRow.hidden = shapes.length < 2;
    text.value = shapes[0].d;
    return refit();
  };

  pickFile(fileInput, fileLabel, load);
  shapeSelect.addEventListener('change', () => {
    text.value = shapes[Number(shapeSelect.value)]?.d ?? '';
    void refit();
  });
  const typed = () => {
    if (fit && fitted === asked()) return;
    stale();
    timer = window.setTimeout(refit, SETTLE_MS);
  };
  for (const field of [text, tolerance]) field.addEventListener('input', typed);
  tolerance.addEventListener('change', refit);
  apply.addEventListener('click', () => {
    if (!fit) return;
    try {
      on.applyFit(fit, 'path', {
        name: sourceName(shapes, shapeSelect.value, text.value, name),
        tolerance: Number(tolerance.value),
      });
      dialog.close?.();
    } catch (e) {
      show(null, failed(e));
    }
  });
  cancel.addEventListener('click', () => dialog.close?.());
  dialog.addEventListener('close', stale);

  return {
    element: dialog,
    /**
     * Opens the dialog, with a file's shapes when one is given (a dropped SVG file).
     * @param {Blob & { name?: string }} [file]
     * @returns {Promise<void>} done when the fit is shown: Import has the focus when it can be pressed
     */
    async open(file) {
      if (!dialog.open) dialog.showModal?.();
      text.focus();
      await (file ? load(file) : refit());
      if (!apply.disabled) apply.focus();
    },
  };
}

/**
 * Runs one fit at a time in slices of SLICE_MS, the page painting between them and the status
 * saying how long it has taken; a new run or stop() gives up the one under way.
 * @param {T} t @param {HTMLElement} status
 */
function createRunner(t, status) {
  let job = 0;
  return {
    stop: () => void job++,
    /**
     * @param {() => Generator<void, PathFit, void>} start
     * @returns {Promise<{ fit: PathFit } | { error: unknown } | null>} null: given up
     */
    run(start) {
      const mine = ++job;
      const began = Date.now();
      status.textContent = t('importPath.fitting');
      return new Promise((resolve) => {
        /** @type {Generator<void, PathFit, void> | null} */
        let steps = null;
        const slice = () => {
          if (mine !== job) return resolve(null);
          try {
            steps ??= start();
            const end = performance.now() + SLICE_MS;
            for (let step = steps.next(); ; step = steps.next()) {
              if (step.done) return resolve({ fit: step.value });
              if (performance.now() >= end) break;
            }
          } catch (error) {
            return resolve({ error });
          }
          status.textContent = t('importPath.fittingFor', { seconds: Math.round((Date.now() - began) / 1000) });
          return window.setTimeout(slice, 0);
        };
        // After the page has painted "Fitting…".
        window.setTimeout(slice, 0);
      });
    },
  };
}

/**
 * "n knots, max deviation x px", and what it means when that is more than was asked, or when the
 * fit is in another family than the work's (a natural spline's is a Cardinal).
 * @param {T} t @param {PathFit} fit @param {number} tolerance @param {string} family the work's
 */
function fitReport(t, fit, tolerance, family) {
  const counts = t('importPath.result', { knots: fit.knots, deviation: fit.maxDeviation.toFixed(2) });
  const notes = [counts];
  if (fit.maxDeviation > tolerance) notes.push(t('importPath.over'));
  if (fit.subpaths > 1) notes.push(t('importPath.subpaths', { count: fit.subpaths }));
  if (fit.curve !== family) notes.push(t('importPath.asFamily', { family: t(`curve.${fit.curve}`) }));
  return notes.join(' ');
}

/**
 * What the import is called in the status line: the file's name (and the shape's, when it had
 * several) while the box holds that shape's path as it came; '' once the path has been edited.
 * @param {import('../export/importSvg.js').SvgShape[]} shapes @param {string} chosen the select's value
 * @param {string} d the box's path @param {string} file
 */
function sourceName(shapes, chosen, d, file) {
  const shape = shapes[Number(chosen)] ?? shapes[0];
  if (!shape || shape.d !== d) return '';
  return shapes.length > 1 ? `${file} ${shape.label}` : file;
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
    h('input', { id: 'import-tolerance', type: 'number', min: 0.05, max: 100, step: 'any', value: 1 })
  );
  const canvas = /** @type {HTMLCanvasElement} */ (
    h('canvas', { class: 'import-preview', role: 'img', 'aria-label': t('importPath.preview') })
  );
  const result = h('p', { class: 'hint', id: 'import-result', role: 'status' });
  const apply = /** @type {HTMLButtonElement} */ (
    h('button', { type: 'button', 'data-action': 'import.apply', class: 'primary', text: t('importPath.apply') })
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
