import { exportCss } from './exportCss.js';
import { codeCardinalSplineJs, codeD3, codeExport, codeThree } from './exportCode.js';
import { exportCsv, exportJsonFrames } from './exportFrames.js';
import { exportAnime } from './exportAnime.js';
import { exportGsap } from './exportGsap.js';
import { exportJson } from './exportJson.js';
import { exportLottie } from './exportLottie.js';
import { exportPng } from './exportPng.js';
import { exportShareLink } from './exportShareLink.js';
import { exportSmil } from './exportSmil.js';
import { exportSvg } from './exportSvg.js';
import { exportWaapi } from './exportWaapi.js';
import { importJson } from './importJson.js';

/**
 * @typedef {object} ExportFile what an export makes: a file's name, its type and its contents
 * @property {string} [filename] what a download is called (a link to copy has none)
 * @property {string} mime
 * @property {string} [text] the contents as text (JSON, SVG, a link); one of text and bytes
 * @property {Blob} [bytes] the contents as bytes (PNG)
 */

/**
 * @typedef {object} ExportContext all an export may read; each format takes only what it needs
 * @property {import('../state/document.js').Doc} doc the curve and its settings
 * @property {import('../state/document.js').View} view the display settings
 * @property {number} width the canvas's width, CSS px
 * @property {number} height the canvas's height, CSS px
 * @property {{ toBlob: (callback: (blob: Blob | null) => void, type?: string) => void }} canvas the drawn canvas
 * @property {string} address this page's address, without its hash
 * @property {{ loop: 'once' | 'loop' | 'pingpong', size: number }} car what the car does at the end,
 *   and its length (px): what a motion export plays
 */

/**
 * @typedef {object} ExportRow
 * @property {string} key the button's `data-action`
 * @property {string} name the format's name for `cardinal.exportAs(name, options)`
 * @property {string} label the button's text: an i18n key (en and zh in src/ui/i18n.js)
 * @property {'download' | 'copyLink' | 'code'} kind how the page hands the result over: a download,
 *   or the clipboard (shown in a field to copy by hand when the clipboard refuses); 'code' is
 *   code for another library, which only cardinal.exportAs gives (no button)
 * @property {'document' | 'motion' | 'frames' | 'code' | 'link'} group where the page offers it: the
 *   File section has the document's own files and the link; the export dialog lists the document,
 *   the motion, the frames and the code, with their text to read and copy
 * @property {boolean} [binary] bytes, not text (PNG): a download only, nothing to read or copy
 * @property {(context: ExportContext, options?: Record<string, unknown>) => ExportFile | Promise<ExportFile | null>} run
 *   pure: no DOM; options are the format's own (a motion export's page, selector, loop, size)
 */

/**
 * @typedef {object} ImportRow
 * @property {string} key
 * @property {string} label the picker's text: an i18n key
 * @property {'import'} kind
 * @property {string} accept the file picker's filter
 * @property {string} inputId the id of its (hidden) file input
 * @property {(file: Blob) => Promise<{ doc: import('../state/document.js').Doc, view?: Partial<import('../state/document.js').View> }>} run
 *   reads a file into work, or throws a message for the user
 */

/** @typedef {ExportRow | ImportRow} FormatRow */

/**
 * A motion export's run: as a page by default (a format may ignore it), playing what the car does
 * at the end at its length, unless the options say otherwise.
 * @param {(work: ExportContext, options: Record<string, unknown>) => ExportFile} exporter
 */
const motion =
  (exporter) =>
  (/** @type {ExportContext} */ context, /** @type {Record<string, unknown>} */ options = {}) =>
    exporter(context, { page: true, loop: context.car.loop, size: context.car.size, ...options });

/**
 * Every way work leaves or enters the page through a file or a link, in the File section's
 * order: one row per format, and the section's buttons are built from these rows. Import is a
 * row too (its control is a file picker, and a file dropped on the canvas goes to the first
 * import row). Adding a format: one file in src/export/, one row here, its label in both
 * languages.
 * @type {ReadonlyArray<FormatRow>}
 */
export const EXPORT_FORMATS = Object.freeze([
  { key: 'export.json', group: 'document', name: 'json', label: 'export.json', kind: 'download', run: exportJson },
  { key: 'export.svg', group: 'document', name: 'svg', label: 'export.svg', kind: 'download', run: exportSvg },
  { key: 'export.png', group: 'document', binary: true, name: 'png', label: 'export.png', kind: 'download', run: exportPng },
  {
    // The car's motion as a page that plays it (CSS offset-path and @keyframes); a snippet with
    // { page: false, selector } through cardinal.exportAs('css', …).
    key: 'export.css',
    group: 'motion',
    name: 'css',
    label: 'export.css',
    kind: 'download',
    run: motion(exportCss),
  },
  {
    // The same motion through element.animate() (a script), for projects that drive it from code.
    key: 'export.waapi',
    group: 'motion',
    name: 'waapi',
    label: 'export.waapi',
    kind: 'download',
    run: motion(exportWaapi),
  },
  {
    // An SVG that plays the motion by itself (SMIL animateMotion), in any browser or viewer.
    key: 'export.smil',
    group: 'motion',
    name: 'svg-smil',
    label: 'export.smil',
    kind: 'download',
    run: motion(exportSmil),
  },
  {
    // GSAP's MotionPathPlugin and CustomEase; the page loads GSAP from an address at its top.
    key: 'export.gsap',
    group: 'motion',
    name: 'gsap',
    label: 'export.gsap',
    kind: 'download',
    run: motion(exportGsap),
  },
  {
    // anime.js v4's svg.createMotionPath; the page loads anime.js from an address at its top.
    key: 'export.anime',
    group: 'motion',
    name: 'anime',
    label: 'export.anime',
    kind: 'download',
    run: motion(exportAnime),
  },
  {
    // A Lottie animation (lottie-web, After Effects): the page plays it with lottie-web, loaded
    // from an address at its top; { page: false } is the JSON itself.
    key: 'export.lottie',
    group: 'motion',
    name: 'lottie',
    label: 'export.lottie',
    kind: 'download',
    run: motion(exportLottie),
  },
  // The motion frame by frame (60 fps by default; { fps } through cardinal.exportAs).
  { key: 'export.csv', group: 'frames', name: 'csv', label: 'export.csv', kind: 'download', run: exportCsv },
  { key: 'export.frames', group: 'frames', name: 'json-frames', label: 'export.frames', kind: 'download', run: exportJsonFrames },
  // The curve as code for other libraries, the tension translated (a comment says if it is exact).
  { key: 'code.d3', group: 'code', name: 'd3', label: 'code.d3', kind: 'code', run: codeExport(codeD3, 'cardinal-path.d3.js') },
  {
    key: 'code.three',
    group: 'code',
    name: 'three',
    label: 'code.three',
    kind: 'code',
    run: codeExport(codeThree, 'cardinal-path.three.js'),
  },
  {
    key: 'code.cardinal-spline-js',
    group: 'code',
    name: 'cardinal-spline-js',
    label: 'code.cardinalSplineJs',
    kind: 'code',
    run: codeExport(codeCardinalSplineJs, 'cardinal-path.cardinal-spline.js'),
  },
  {
    key: 'import.json',
    label: 'import.json',
    kind: 'import',
    accept: 'application/json,.json',
    inputId: 'import-file',
    run: importJson,
  },
  { key: 'share', group: 'link', name: 'share', label: 'share', kind: 'copyLink', run: exportShareLink },
]);

/**
 * @param {string} key
 * @returns {ExportRow | undefined}
 */
export function exportFormat(key) {
  const row = EXPORT_FORMATS.find((r) => r.key === key || ('name' in r && r.name === key));
  return row && row.kind !== 'import' ? row : undefined;
}

/**
 * @param {string} [key] the first import row when not given
 * @returns {ImportRow | undefined}
 */
export function importFormat(key) {
  const rows = EXPORT_FORMATS.filter((r) => r.kind === 'import');
  return /** @type {ImportRow | undefined} */ (key === undefined ? rows[0] : rows.find((r) => r.key === key));
}
