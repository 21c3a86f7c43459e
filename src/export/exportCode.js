import { num } from './motionPlan.js';

/**
 * The curve as code for other libraries, each with the tension translated into that library's
 * parameter, and a comment at the top that says whether the library draws exactly this curve
 * and, where it does not, what differs (then the SVG export is the exact one).
 *
 * @typedef {{ text: string, exact: boolean, why: string }} Code
 *   why: what differs, in English ('' when exact)
 */

/** @param {import('../state/document.js').Doc} doc */
const pointList = (doc) => `[${doc.points.map((p) => `[${num(p.x)}, ${num(p.y)}]`).join(', ')}]`;
/** @param {import('../state/document.js').Doc} doc */
const ownTension = (doc) => doc.points.some((p) => p.tension !== undefined);
/** @param {import('../state/document.js').Doc} doc */
const isClosed = (doc) => doc.closed && doc.points.length >= 3;

/**
 * cardinal-spline-js: `getCurvePoints(points, tension, segments, closed)`; its tension is our
 * s = (1 − τ)/2, it doubles the end points as our 'duplicate' ends do, and samples `segments`
 * points a segment as our grain does.
 * @param {import('../state/document.js').Doc} doc
 * @returns {Code}
 */
export function codeCardinalSplineJs(doc) {
  const why = [
    doc.alpha !== 0 ? 'it has only the uniform parametrization (α = 0)' : '',
    !isClosed(doc) && doc.ends !== 'duplicate' ? 'it doubles the end points (our "duplicate" ends), not reflected ones' : '',
    ownTension(doc) ? 'it has one tension for every point' : '',
  ].filter(Boolean);
  const text = [
    header('cardinal-spline-js', why),
    "import { getCurvePoints } from 'cardinal-spline-js';",
    `const points = ${pointList(doc)}.flat();`,
    `// tension = (1 − τ) / 2 with τ = ${num(doc.tension)}; ${doc.grain} samples a segment (our grain)`,
    `// (a Float32Array: each number to the nearest float32)`,
    `export const samples = getCurvePoints(points, ${num((1 - doc.tension) / 2)}, ${doc.grain}, ${isClosed(doc)});`,
  ].join('\n');
  return { text, exact: why.length === 0, why: why.join('; ') };
}

/**
 * three.js: `new CatmullRomCurve3(points, closed, 'catmullrom', tension)`; its tension is our
 * s = (1 − τ)/2, and an open curve's phantom end points are reflected (2p₀ − p₁), our 'reflect'.
 * @param {import('../state/document.js').Doc} doc
 * @returns {Code}
 */
export function codeThree(doc) {
  const why = [
    doc.alpha !== 0 ? "its 'centripetal' and 'chordal' curves take no tension; this is the uniform one (α = 0)" : '',
    !isClosed(doc) && doc.ends !== 'reflect' ? 'it reflects the end points (our "reflect" ends), not duplicates' : '',
    ownTension(doc) ? 'it has one tension for every point' : '',
  ].filter(Boolean);
  const n = doc.points.length;
  const segments = isClosed(doc) ? n : Math.max(1, n - 1);
  const text = [
    header('three.js', why),
    "import { CatmullRomCurve3, Vector3 } from 'three';",
    `const points = ${pointList(doc)}.map(([x, y]) => new Vector3(x, y, 0));`,
    `// tension = (1 − τ) / 2 with τ = ${num(doc.tension)}`,
    `export const curve = new CatmullRomCurve3(points, ${isClosed(doc)}, 'catmullrom', ${num((1 - doc.tension) / 2)});`,
    `// getPoint(t): t = (segment + u) / ${segments}, by the parameter (getPointAt is by arc length)`,
    `export const samples = curve.getPoints(${segments * doc.grain});`,
  ].join('\n');
  return { text, exact: why.length === 0, why: why.join('; ') };
}

/**
 * d3-shape: `line().curve(curveCardinal.tension(τ))` (or curveCardinalClosed); d3's tension is
 * our τ itself. Its open curve gives the first and last segments a zero end tangent, so only a
 * closed curve is the same throughout.
 * @param {import('../state/document.js').Doc} doc
 * @returns {Code}
 */
export function codeD3(doc) {
  const closed = isClosed(doc);
  const why = [
    doc.alpha !== 0 ? 'curveCardinal is uniform (α = 0); curveCatmullRom.alpha() takes no tension' : '',
    !closed
      ? "an open curve's first and last segments end with a zero tangent in d3 (ours take the phantom points), the segments between are the same"
      : '',
    ownTension(doc) ? 'it has one tension for every point' : '',
  ].filter(Boolean);
  const curve = closed ? 'curveCardinalClosed' : 'curveCardinal';
  const text = [
    header('d3-shape', why),
    `import { ${curve}, line } from 'd3-shape';`,
    `const points = ${pointList(doc)};`,
    `// d3's tension is τ itself: τ = ${num(doc.tension)}`,
    `export const pathData = line().digits(null).curve(${curve}.tension(${num(doc.tension)}))(points);`,
  ].join('\n');
  return { text, exact: why.length === 0, why: why.join('; ') };
}

/** @param {string} library @param {string[]} why */
function header(library, why) {
  return why.length === 0
    ? `// Cardinal Path Studio: this curve in ${library}, exactly (the same Bézier segments, to rounding).`
    : `// Cardinal Path Studio: this curve in ${library}, NOT exactly: ${why.join('; ')}.\n// The SVG export (cardinal.exportAs('svg')) is the exact curve.`;
}

/**
 * @param {(doc: import('../state/document.js').Doc) => Code} make
 * @param {string} filename
 */
export const codeExport =
  (make, filename) =>
  (/** @type {{ doc: import('../state/document.js').Doc }} */ { doc }) => ({
    filename,
    mime: 'text/javascript',
    text: make(doc).text,
  });
