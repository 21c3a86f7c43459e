// The report's results table (docs/report.*.md, "results against τ"): computed here from the
// core, written into both reports by `npm run figures`, and checked against them by
// tests/scripts/resultsTable.test.js. Never typed by hand.
import { subscript } from '../../src/render/drawGuides.js';
import { createPath, jointBreaks } from '../../src/spline/index.js';
import { curvatureNear, directionFloor } from '../../src/spline/curvature.js';
import { xAt, yAt } from '../../src/spline/evaluate.js';
import { STRIDE } from '../../src/spline/stride.js';
import { examplePoints } from '../../src/state/examples.js';

/** The figures' canvas (a 1280 × 720 page less the panel): the road example is laid out in it. */
export const FIGURE_CANVAS = Object.freeze({ width: 940, height: 720 });

/** The tensions the table compares. */
export const TABLE_TENSIONS = Object.freeze([0, 0.25, 0.5, 0.75, 1]);

/** Samples per segment for the two maxima (distance and |κ|): a dense, even grid in u. */
const DENSE = 4000;

/**
 * @typedef {object} ResultsRow one tension's measurements of the road example
 * @property {number} tension τ ∈ [0, 1]
 * @property {number} length arc length, px (Gauss–Legendre, as the car measures it)
 * @property {number} fromPolygon the largest distance of the curve from its control polygon, px
 * @property {number} maxCurvature the largest |κ| over the curve, 1/px
 * @property {number} headingJump the largest turn of the heading at a joint, degrees (0 when
 *   every joint turns less than jointBreaks' 0.5°)
 * @property {number} jumpAt the point where that turn is (its index k, for p_k), or −1 when none
 */

/**
 * The road example (duplicate ends, uniform, grain 20, as in the figures) measured at each tension.
 * @returns {ResultsRow[]}
 */
export function resultsTable() {
  const { points } = examplePoints('road', FIGURE_CANVAS.width, FIGURE_CANVAS.height);
  return TABLE_TENSIONS.map((tension) => measure(points, tension));
}

/**
 * @param {{ x: number, y: number }[]} points
 * @param {number} tension
 * @returns {ResultsRow}
 */
function measure(points, tension) {
  const path = createPath(points, { tension, grain: 20, closed: false, ends: 'duplicate', alpha: 0 });
  const { coeffs, segments } = path.spline;
  const floor = directionFloor(path);
  let fromPolygon = 0;
  let maxCurvature = 0;
  for (let k = 0; k < segments; k++) {
    const o = STRIDE * k;
    for (let j = 0; j <= DENSE; j++) {
      const u = j / DENSE;
      fromPolygon = Math.max(fromPolygon, polygonDistance(points, xAt(coeffs, o, u), yAt(coeffs, o, u)));
      maxCurvature = Math.max(maxCurvature, Math.abs(curvatureNear(coeffs, o, u, floor)));
    }
  }
  // The joints where the heading jumps (the comb's triangles; turns under 0.5° are rounding).
  let headingJump = 0;
  let jumpAt = -1;
  for (const b of jointBreaks(path.spline)) if (b.angle > headingJump) [headingJump, jumpAt] = [b.angle, b.joint];
  return { tension, length: path.length, fromPolygon, maxCurvature, headingJump, jumpAt };
}

/**
 * The distance from (x, y) to the nearest chord of the control polygon.
 * @param {{ x: number, y: number }[]} points @param {number} x @param {number} y
 * @returns {number} px
 */
function polygonDistance(points, x, y) {
  let best = Infinity;
  for (let i = 0; i + 1 < points.length; i++) {
    const a = points[i];
    const b = points[i + 1];
    const dx = b.x - a.x;
    const dy = b.y - a.y;
    const t = Math.max(0, Math.min(1, ((x - a.x) * dx + (y - a.y) * dy) / (dx * dx + dy * dy)));
    best = Math.min(best, Math.hypot(x - a.x - t * dx, y - a.y - t * dy));
  }
  return best;
}

const HEAD = {
  en: [
    'τ',
    'arc length (px)',
    'largest distance from the control polygon (px)',
    'max \\|κ\\| (1/px)',
    'largest heading jump at a joint',
  ],
  zh: ['τ', '弧长 (px)', '距控制多边形的最大距离 (px)', '最大 \\|κ\\| (1/px)', '连接点处朝向的最大跳变'],
};

/**
 * The table as Markdown, in one of the report's languages.
 * @param {'en' | 'zh'} lang
 * @param {ResultsRow[]} [rows] resultsTable() when not given
 * @returns {string} lines ending in a newline
 */
export function resultsMarkdown(lang, rows = resultsTable()) {
  const at = lang === 'zh' ? '（在 p' : ' (at p';
  const close = lang === 'zh' ? '）' : ')';
  const lines = [`| ${HEAD[lang].join(' | ')} |`, `|${HEAD[lang].map(() => '---:').join('|')}|`];
  for (const r of rows) {
    const jump = r.headingJump < 0.05 ? '0.0°' : `${r.headingJump.toFixed(1)}°${at}${subscript(r.jumpAt)}${close}`;
    lines.push(
      `| ${r.tension} | ${r.length.toFixed(1)} | ${r.fromPolygon.toFixed(1)} | ${r.maxCurvature.toFixed(4)} | ${jump} |`,
    );
  }
  return lines.join('\n') + '\n';
}

/** The marker after which `npm run figures` writes the table. */
export const TABLE_BEGIN = '<!-- results-table: written by npm run figures from scripts/report/resultsTable.mjs -->';
/** The marker the table ends before. */
export const TABLE_END = '<!-- /results-table -->';

/**
 * A report's text with the table between its markers replaced by a fresh one.
 * @param {string} text the report @param {'en' | 'zh'} lang
 * @returns {string}
 * @throws {Error} when the report lacks the markers
 */
export function withResults(text, lang) {
  const start = text.indexOf(TABLE_BEGIN);
  const end = text.indexOf(TABLE_END);
  if (start < 0 || end < start) throw new Error(`the ${lang} report has no results-table markers`);
  return text.slice(0, start + TABLE_BEGIN.length) + '\n' + resultsMarkdown(lang) + text.slice(end);
}
