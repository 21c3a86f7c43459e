import { CODE_LIBRARIES } from '../export/exportCode.js';
import { EXPORT_FORMATS, exportFormat, importFormat } from '../export/formats.js';
import { importPath, importPathSteps } from '../export/importPath.js';
import { readSvgFile } from '../export/importSvg.js';
import { validateDoc } from '../state/document.js';
import { UserError, valueOf } from '../state/userError.js';
import { errorText } from './errorText.js';
import { download } from './files.js';
import { pageAddress } from './links.js';

/** @typedef {import('../export/formats.js').ExportFile} ExportFile */
/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * What the rows of src/export/formats.js do in the page. The formats only make files from the
 * state; here an export's file is downloaded, or its link copied, and an import's work comes
 * in as one undoable replacement (the previous work goes to Recent).
 * @param {object} deps
 * @param {Window} deps.win
 * @param {Document} deps.page
 * @param {import('../state/store.js').Store} deps.store
 * @param {HTMLCanvasElement} deps.canvas the drawn canvas (what PNG exports)
 * @param {() => { width: number, height: number }} deps.size the canvas's CSS size
 * @param {ReturnType<typeof import('./work.js').createWork>} deps.work
 * @param {(text: string) => void} deps.notify
 * @param {T} deps.t
 * @param {(url: string) => void} deps.showByHand shows a link to copy by hand ('' hides it)
 */
export function createFileActions({ win, page, store, canvas, size, work, notify, t, showByHand }) {
  /** What every export may read, now. @returns {import('../export/formats.js').ExportContext} */
  const context = () => {
    const { doc, view, car } = store.getState();
    return { doc, view, ...size(), canvas, address: pageAddress(win), car: { loop: car.loop, size: car.size } };
  };
  /** @type {Record<import('../export/formats.js').ExportRow['kind'], (file: ExportFile) => void>} */
  const deliver = {
    download: (file) => download(page, file),
    code: (file) => download(page, file),
    copyLink: (file) => copyLink(win, file.text ?? '', { notify, t, showByHand }),
  };
  return {
    /** Makes export `key`'s file from the current work and hands it over. @param {string} key */
    exportAs(key) {
      const row = exportFormat(key);
      if (!row) return;
      void Promise.resolve(row.run(context())).then((file) => file && deliver[row.kind](file));
    },
    /**
     * Makes export `name`'s file from the current work and returns it (`cardinal.exportAs`).
     * @param {string} name e.g. 'css' @param {Record<string, unknown>} [options] the format's own
     * @returns {Promise<ExportFile | null>}
     * @throws {UserError} for an unknown format or a bad option
     */
    async makeFile(name, options) {
      const row = exportFormat(name);
      if (!row) {
        const names = EXPORT_FORMATS.flatMap((r) => ('name' in r ? [r.name] : [])).join(', ');
        throw new UserError(
          'export.unknown',
          { name: valueOf(name), names },
          `there is no export ${String(name)}: use one of ${names}`,
        );
      }
      return row.run(context(), options);
    },
    /**
     * Whether a code format's library draws the current curve exactly, and if not why.
     * @param {string} name e.g. 'three'
     * @returns {{ exact: boolean, reasons: string[] } | null} reasons: message keys; null: not a code format
     */
    codeVerdict(name) {
      const library = CODE_LIBRARIES.find((l) => l.name === name);
      if (!library) return null;
      const { exact, reasons } = library.make(store.getState().doc);
      return { exact, reasons };
    },
    /** Offers a file made by makeFile as a download (the export dialog's Download). @param {ExportFile} file */
    download: (file) => download(page, file),
    /**
     * Puts text on the clipboard (the export dialog's Copy).
     * @param {string} text
     * @returns {Promise<boolean>} false when the clipboard is refused or missing: the caller shows it to copy by hand
     */
    async copyText(text) {
      try {
        await win.navigator.clipboard.writeText(text);
        return true;
      } catch {
        return false;
      }
    },
    /**
     * Fits an SVG path's first subpath with the current curve's τ, ends and α; nothing changes
     * yet (the import dialog shows the fit before it is applied).
     * @param {unknown} d @param {{ tolerance?: unknown }} [options] px, in [0.05, 100]
     * @returns {ReturnType<typeof importPath>}
     * @throws {import('../state/userError.js').UserError} for a bad path or tolerance
     */
    fitPath: (d, options) => importPath(store.getState().doc, d, options),
    /**
     * fitPath in steps (the import dialog runs it in slices, so that a large path never
     * freezes the page). @param {unknown} d @param {{ tolerance?: unknown }} [options]
     */
    fitSteps: (d, options) => importPathSteps(store.getState().doc, d, options),
    /** The shapes of an SVG file (the import dialog's choice). @param {Blob} file */
    readSvg: (file) => readSvgFile(file),
    /**
     * Makes a fit the work: one undoable replacement, the previous work kept in Recent, the
     * view fitted to it; the page says how many knots and how far they stray.
     * @param {{ points: { x: number, y: number }[], closed: boolean, curve: 'cardinal' | 'kochanek-bartels' | 'b-spline', knots: number, maxDeviation: number }} fit
     *   curve: the family it was fitted in, which the work takes (a natural spline's becomes a Cardinal, and the page says so)
     * @param {'path' | 'sketch'} how @param {{ name?: string, tolerance: number }} about
     * @throws {import('../state/userError.js').UserError} too many knots for the editor, changing nothing
     */
    applyFit(fit, how, { name = '', tolerance }) {
      const { doc } = store.getState();
      const next = validateDoc({ ...doc, points: fit.points, closed: fit.closed, curve: fit.curve });
      const deviation = fit.maxDeviation.toFixed(2);
      // A natural spline is global: the fit is a Cardinal one, and the work becomes one.
      const family = fit.curve === doc.curve ? '' : t('import.asFamily', { family: t(`curve.${fit.curve}`) });
      const vars = { name: name || t('import.pathData'), knots: fit.knots, deviation, tolerance: String(tolerance), family };
      work.replace(next, how, vars);
    },
    /**
     * Reads a file with import `key` (the first import when not given) and opens its work;
     * a file that cannot be read changes nothing, and the page says why.
     * @param {Blob & { name?: string }} file @param {string} [key]
     */
    async importFile(file, key) {
      try {
        const row = /** @type {import('../export/formats.js').ImportRow} */ (importFormat(key));
        const { doc, view } = await row.run(file);
        work.replace(doc, 'import', { name: file.name ?? 'file' }, view);
      } catch (e) {
        notify(t('status.importFailed', { reason: errorText(t, e) }));
      }
    },
  };
}

/**
 * Copies a link; when the clipboard is refused (or missing), shows it to copy by hand.
 * @param {Window} win @param {string} url
 * @param {{ notify: (text: string) => void, t: T, showByHand: (url: string) => void }} deps
 */
function copyLink(win, url, { notify, t, showByHand }) {
  const byHand = () => {
    showByHand(url);
    notify(t('status.linkReady'));
  };
  showByHand('');
  let copy;
  try {
    copy = win.navigator.clipboard?.writeText(url);
  } catch {
    copy = undefined;
  }
  if (copy) copy.then(() => notify(t('status.linkCopied')), byHand);
  else byHand();
}
