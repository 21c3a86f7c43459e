import { THEME } from '../render/theme.js';
import { splineToSvgPath } from '../spline/index.js';
import { visibleWorld } from '../view/camera.js';

/**
 * The curve as an SVG file, the size of the canvas, showing what the canvas shows (as the PNG
 * does): its viewBox is the part of the world on screen.
 * @param {{ doc: import('../state/document.js').Doc, view?: { camera?: import('../view/camera.js').Camera | null },
 *   width: number, height: number }} work width, height: CSS px
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportSvg({ doc, view, width, height }) {
  return { filename: 'cardinal-path.svg', mime: 'image/svg+xml', text: toSvg(doc, width, height, view?.camera ?? null) };
}

/**
 * The curve as a standalone SVG document: the exact curve from the Bézier form, and the
 * control points. Numbers only; no user text goes into the markup.
 * The line width and the points keep their size on screen at any zoom, as on the canvas.
 * @param {import('../state/document.js').Doc} doc
 * @param {number} width CSS px, > 0 @param {number} height CSS px, > 0
 * @param {import('../view/camera.js').Camera | null} [camera] the view; none: world = canvas px
 * @returns {string}
 */
export function toSvg(doc, width, height, camera = null) {
  const d = splineToSvgPath(doc.points, doc, 2);
  const box = camera ? visibleWorld(camera, { width, height }) : { x: 0, y: 0, width, height };
  const r = num(THEME.pointRadius / (camera?.zoom ?? 1));
  const dots = doc.points.map((p) => `<circle cx="${num(p.x)}" cy="${num(p.y)}" r="${r}"/>`).join('');
  const viewBox = [box.x, box.y, box.width, box.height].map(num).join(' ');
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" width="${num(width)}" height="${num(height)}" viewBox="${viewBox}">` +
    `<title>${svgTitle(doc)}</title>` +
    (d
      ? `<path d="${d}" fill="none" stroke="${THEME.curve}" stroke-width="${THEME.curveWidth}" stroke-linecap="round" stroke-linejoin="round" vector-effect="non-scaling-stroke"/>`
      : '') +
    `<g fill="${THEME.point}">${dots}</g></svg>`
  );
}

/** @param {number} v */
const num = (v) => String(Math.round(v * 100) / 100);

/** ", 2 points with their own tension" when some have one. @param {import('../state/document.js').Doc} doc */
function ownTitle(doc) {
  const n = doc.points.filter((p) => p.tension !== undefined).length;
  return n === 0 ? '' : `, ${n} point${n === 1 ? '' : 's'} with ${n === 1 ? 'its' : 'their'} own tension`;
}

/**
 * What the file says it is: the family, and for the Cardinal its tension (and the points' own).
 * @param {import('../state/document.js').Doc} doc
 */
function svgTitle(doc) {
  if (doc.curve === 'b-spline') return 'Uniform cubic B-spline';
  if (doc.curve === 'natural') return 'Natural cubic spline';
  if (doc.curve === 'kochanek-bartels') {
    const own = doc.points.some((p) => p.continuity !== undefined || p.bias !== undefined)
      ? ', points with their own continuity or bias'
      : '';
    return `Kochanek–Bartels spline, tension ${num(doc.tension)}, continuity ${num(doc.continuity)}, bias ${num(doc.bias)}${ownTitle(doc)}${own}`;
  }
  return `Cardinal spline, tension ${num(doc.tension)}${ownTitle(doc)}`;
}
