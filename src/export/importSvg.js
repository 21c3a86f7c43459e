import svgpath from 'svgpath';
import { LIMITS } from '../state/limits.js';
import { UserError } from '../state/userError.js';
import { refuseLarge } from './importJson.js';

/**
 * @typedef {object} SvgShape one shape of an SVG file, as path data
 * @property {string} label how the page names it: its id, else its element and place ("circle 2")
 * @property {string} d its outline as SVG path data, in the file's user units, its own and its
 *   groups' transforms applied
 * @property {string} tag the element it came from
 */

/**
 * How each shape element becomes path data: a row per element (SVG 2's equivalent paths; a
 * rectangle's rounded corners are left square, a curve's fitter would round them anyway).
 * @type {Readonly<Record<string, (n: (name: string) => number, e: Element) => string>>}
 */
const SHAPES = Object.freeze({
  path: (_, e) => e.getAttribute('d') ?? '',
  circle: (n) => ellipse(n('cx'), n('cy'), n('r'), n('r')),
  ellipse: (n) => ellipse(n('cx'), n('cy'), n('rx'), n('ry')),
  rect: (n) => (n('width') > 0 && n('height') > 0 ? `M${n('x')} ${n('y')}h${n('width')}v${n('height')}h${-n('width')}Z` : ''),
  line: (n) => `M${n('x1')} ${n('y1')}L${n('x2')} ${n('y2')}`,
  polyline: (_, e) => polygon(e.getAttribute('points') ?? '', false),
  polygon: (_, e) => polygon(e.getAttribute('points') ?? '', true),
});

/**
 * The shapes of an SVG image that can become a curve, in document order: every path, circle,
 * ellipse, rectangle, line, polyline and polygon with an outline, each with the transforms of
 * its groups applied (what the file shows, in its user units). Reads the markup with the
 * platform's DOMParser, as XML: nothing in it runs.
 * @param {string} text an SVG file's markup
 * @returns {SvgShape[]} ≥ 1
 * @throws {UserError} 'import.notSvg' (not SVG markup), 'import.noShape' (nothing to import)
 */
export function svgShapes(text) {
  // Styles go before parsing: only the geometry is read, and a parsed style is reported as a
  // violation of the page's style-src policy even in a document that is never shown.
  const bare = text.replace(/<style[\s\S]*?<\/style\s*>/gi, '').replace(/\sstyle\s*=\s*("[^"]*"|'[^']*')/gi, '');
  const xml = new DOMParser().parseFromString(bare, 'image/svg+xml');
  const root = xml.documentElement;
  if (xml.getElementsByTagName('parsererror').length > 0 || root.localName !== 'svg') {
    throw new UserError('import.notSvg', {}, 'the file is not an SVG image');
  }
  /** @type {Record<string, number>} */
  const seen = {};
  const shapes = [];
  // Every element, in document order (a selector list is not walked in that order everywhere).
  for (const e of root.getElementsByTagName('*')) {
    const tag = e.localName;
    // SVG's own elements only (or a file without namespaces): not another vocabulary's <path> in metadata.
    if (!Object.hasOwn(SHAPES, tag) || (e.namespaceURI !== SVG_NS && e.namespaceURI !== null)) continue;
    // What is only referred to (a clip, a marker, a symbol) is not drawn where it stands.
    if (e.closest('defs, clipPath, mask, marker, pattern, symbol')) continue;
    const n = (/** @type {string} */ name) => finite(Number.parseFloat(e.getAttribute(name) ?? '0') || 0);
    const outline = SHAPES[tag](n, e).trim();
    if (outline === '') continue;
    seen[tag] = (seen[tag] ?? 0) + 1;
    const d = transformed(outline, e);
    shapes.push({ label: e.id ? `#${e.id}` : `${tag} ${seen[tag]}`, d, tag });
  }
  if (shapes.length === 0) {
    throw new UserError('import.noShape', {}, 'the SVG file has no path or shape to import');
  }
  return shapes;
}

/**
 * An SVG file read as text, refusing one too large to be a drawing before reading it.
 * @param {Blob} file
 * @returns {Promise<SvgShape[]>}
 * @throws {UserError} 'file.tooLarge', or what svgShapes throws
 */
export async function readSvgFile(file) {
  refuseLarge(file);
  return svgShapes(await file.text());
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** A shape's number, refused when it is infinite (r="1e400"). @param {number} v */
function finite(v) {
  if (Number.isFinite(v)) return v;
  throw new UserError('import.farCoordinate', { value: String(v), limit: LIMITS.maxCoordinate }, `a shape's size is ${v}`);
}

/**
 * An outline with the transforms of its element and the element's groups applied, the
 * element's own first, one element at a time (a malformed list then spoils only its own). A
 * path svgpath cannot read is kept as it was, so that the import says where it went wrong in
 * the text the user wrote.
 * @param {string} outline @param {Element} e
 * @throws {UserError} 'import.farCoordinate' when a transform sends it to infinity
 */
function transformed(outline, e) {
  let path = /** @type {any} */ (svgpath(outline));
  if (path.err) return outline;
  let moved = false;
  for (let at = /** @type {Element | null} */ (e); at && at.localName !== 'svg'; at = at.parentElement) {
    const t = at.getAttribute('transform');
    if (t) [path, moved] = [path.transform(t), true];
  }
  if (!moved) return outline;
  const d = path.toString();
  if (/Infinity|NaN/.test(d)) {
    throw new UserError(
      'import.farCoordinate',
      { value: 'Infinity', limit: LIMITS.maxCoordinate },
      'a transform sends the path to infinity',
    );
  }
  return d;
}

/** An ellipse as two arcs, from its leftmost point. @param {number} cx @param {number} cy @param {number} rx @param {number} ry */
function ellipse(cx, cy, rx, ry) {
  if (!(rx > 0 && ry > 0)) return '';
  return `M${cx - rx} ${cy}A${rx} ${ry} 0 1 0 ${cx + rx} ${cy}A${rx} ${ry} 0 1 0 ${cx - rx} ${cy}Z`;
}

/** A points list as path data. @param {string} points "x,y x,y …" @param {boolean} closed */
function polygon(points, closed) {
  const v = points
    .trim()
    .split(/[\s,]+/)
    .filter(Boolean);
  if (v.length < 4) return '';
  const pairs = [];
  for (let i = 0; i + 1 < v.length; i += 2) pairs.push(`${v[i]} ${v[i + 1]}`);
  return `M${pairs.join('L')}${closed ? 'Z' : ''}`;
}
