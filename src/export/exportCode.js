import { num } from './motionPlan.js';

/**
 * The curve as code for other libraries, each with the tension translated into that library's
 * parameter, and a comment at the top that says whether the library draws exactly this curve
 * and, where it does not, what differs (then the SVG export is the exact one).
 *
 * @typedef {{ text: string, exact: boolean, why: string, reasons: string[], call: string, value: number }} Code
 *   why: what differs, in English ('' when exact), for the code's comment; reasons: the same as
 *   message keys (src/ui/i18n.js), for the page; call: how the library is given the tension,
 *   with {s} where the number goes; value: the number it is given
 */

/**
 * What differs, each as a message key for the page and its English for the code's comment; only
 * those whose condition holds.
 * @param {[boolean, string, string][]} rows [holds, key, English]
 */
function differences(rows) {
  const held = rows.filter(([holds]) => holds);
  return { why: held.map(([, , text]) => text), reasons: held.map(([, key]) => key) };
}

/**
 * The difference every library shares: each draws a Cardinal spline, not a B-spline or a natural one.
 * @param {import('../state/document.js').Doc} doc @returns {[boolean, string, string]}
 */
const familyRow = (doc) => [
  doc.curve !== 'cardinal',
  'libraries.why.family',
  `it draws Cardinal splines, and this curve is a ${doc.curve} one`,
];
/**
 * The work as the libraries can take it: a Kochanek–Bartels curve whose every continuity and
 * bias is 0 is the Cardinal spline with t = τ (and uniform: α does not enter it), so a library
 * draws it exactly; any other work as it is.
 * @param {import('../state/document.js').Doc} doc
 * @returns {import('../state/document.js').Doc}
 */
export function asLibraryDoc(doc) {
  if (doc.curve !== 'kochanek-bartels' || doc.continuity !== 0 || doc.bias !== 0) return doc;
  if (doc.points.some((p) => (p.continuity ?? 0) !== 0 || (p.bias ?? 0) !== 0)) return doc;
  return { ...doc, curve: 'cardinal', alpha: 0 };
}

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
 * @param {import('../state/document.js').Doc} work
 * @returns {Code}
 */
export function codeCardinalSplineJs(work) {
  const doc = asLibraryDoc(work);
  const { why, reasons } = differences([
    familyRow(doc),
    [doc.alpha !== 0, 'libraries.why.uniformOnly', 'it has only the uniform parametrization (α = 0)'],
    [
      !isClosed(doc) && doc.ends !== 'duplicate',
      'libraries.why.doubledEnds',
      'it doubles the end points (our "duplicate" ends), not reflected ones',
    ],
    [ownTension(doc), 'libraries.why.oneTension', 'it has one tension for every point'],
  ]);
  const value = (1 - doc.tension) / 2;
  const text = () =>
    [
      header('cardinal-spline-js', why),
      "import { getCurvePoints } from 'cardinal-spline-js';",
      `const points = ${pointList(doc)}.flat();`,
      `// tension = (1 − τ) / 2 with τ = ${num(doc.tension)}; ${doc.grain} samples a segment (our grain)`,
      `// (a Float32Array: each number to the nearest float32)`,
      `export const samples = getCurvePoints(points, ${num(value)}, ${doc.grain}, ${isClosed(doc)});`,
    ].join('\n');
  return codeOf(text, { why, reasons }, `getCurvePoints(points, {s}, ${doc.grain}, ${isClosed(doc)})`, value);
}

/**
 * three.js: `new CatmullRomCurve3(points, closed, 'catmullrom', tension)`; its tension is our
 * s = (1 − τ)/2, and an open curve's phantom end points are reflected (2p₀ − p₁), our 'reflect'.
 * @param {import('../state/document.js').Doc} work
 * @returns {Code}
 */
export function codeThree(work) {
  const doc = asLibraryDoc(work);
  const { why, reasons } = differences([
    familyRow(doc),
    [
      doc.alpha !== 0,
      'libraries.why.noTensionCentripetal',
      "its 'centripetal' and 'chordal' curves take no tension; this is the uniform one (α = 0)",
    ],
    [
      !isClosed(doc) && doc.ends !== 'reflect',
      'libraries.why.reflectedEnds',
      'it reflects the end points (our "reflect" ends), not duplicates',
    ],
    [ownTension(doc), 'libraries.why.oneTension', 'it has one tension for every point'],
  ]);
  const value = (1 - doc.tension) / 2;
  const n = doc.points.length;
  const segments = isClosed(doc) ? n : Math.max(1, n - 1);
  const text = () =>
    [
      header('three.js', why),
      "import { CatmullRomCurve3, Vector3 } from 'three';",
      `const points = ${pointList(doc)}.map(([x, y]) => new Vector3(x, y, 0));`,
      `// tension = (1 − τ) / 2 with τ = ${num(doc.tension)}`,
      `export const curve = new CatmullRomCurve3(points, ${isClosed(doc)}, 'catmullrom', ${num(value)});`,
      `// getPoint(t): t = (segment + u) / ${segments}, by the parameter (getPointAt is by arc length)`,
      `export const samples = curve.getPoints(${segments * doc.grain});`,
    ].join('\n');
  const call = `CatmullRomCurve3(points, ${isClosed(doc)}, 'catmullrom', {s})`;
  return codeOf(text, { why, reasons }, call, value);
}

/**
 * d3-shape: `line().curve(curveCardinal.tension(τ))` (or curveCardinalClosed); d3's tension is
 * our τ itself. Its open curve gives the first and last segments a zero end tangent, so only a
 * closed curve is the same throughout.
 * @param {import('../state/document.js').Doc} work
 * @returns {Code}
 */
export function codeD3(work) {
  const doc = asLibraryDoc(work);
  if (doc.curve === 'natural' || doc.curve === 'b-spline') return codeD3Family(doc);
  const closed = isClosed(doc);
  const { why, reasons } = differences([
    familyRow(doc),
    [doc.alpha !== 0, 'libraries.why.d3Uniform', 'curveCardinal is uniform (α = 0); curveCatmullRom.alpha() takes no tension'],
    [
      !closed,
      'libraries.why.d3OpenEnds',
      "an open curve's first and last segments end with a zero tangent in d3 (ours take the phantom points), the segments between are the same",
    ],
    [ownTension(doc), 'libraries.why.oneTension', 'it has one tension for every point'],
  ]);
  const curve = closed ? 'curveCardinalClosed' : 'curveCardinal';
  const text = () =>
    [
      header('d3-shape', why),
      `import { ${curve}, line } from 'd3-shape';`,
      `const points = ${pointList(doc)};`,
      `// d3's tension is τ itself: τ = ${num(doc.tension)}`,
      `export const pathData = line().digits(null).curve(${curve}.tension(${num(doc.tension)}))(points);`,
    ].join('\n');
  return codeOf(text, { why, reasons }, `${curve}.tension({s})`, doc.tension);
}

/**
 * d3-shape for the other families: `curveNatural` is our open natural spline (uniform, P″ = 0 at
 * the ends: the same Bézier segments, checked against d3), `curveBasisClosed` our closed
 * B-spline (the same segments, begun one joint later). d3 has no closed natural spline, and its
 * open `curveBasis` runs straight from the end points to the first and last joints.
 * @param {import('../state/document.js').Doc} doc
 * @returns {Code}
 */
function codeD3Family(doc) {
  const closed = isClosed(doc);
  const natural = doc.curve === 'natural';
  const { why, reasons } = differences([
    [natural && closed, 'libraries.why.d3NoClosedNatural', 'd3 has no closed natural spline; this is its open one'],
    [!natural && !closed, 'libraries.why.d3BasisEnds', "d3's open curveBasis runs straight from each end point to the curve"],
  ]);
  const curve = natural ? 'curveNatural' : closed ? 'curveBasisClosed' : 'curveBasis';
  const text = () =>
    [
      header('d3-shape', why),
      `import { ${curve}, line } from 'd3-shape';`,
      `const points = ${pointList(doc)};`,
      `export const pathData = line().digits(null).curve(${curve})(points);`,
    ].join('\n');
  return codeOf(text, { why, reasons }, curve, doc.tension);
}

/**
 * A library's Code: its text written when read (a panel that follows τ asks only whether it is
 * exact), and what differs.
 * @param {() => string} text @param {{ why: string[], reasons: string[] }} differs
 * @param {string} call @param {number} value
 * @returns {Code}
 */
function codeOf(text, { why, reasons }, call, value) {
  return {
    get text() {
      return text();
    },
    exact: why.length === 0,
    why: why.join('; '),
    reasons,
    call,
    value,
  };
}

/** @param {string} library @param {string[]} why */
function header(library, why) {
  return why.length === 0
    ? `// Cardinal Path Studio: this curve in ${library}, exactly (the same Bézier segments, to rounding).`
    : `// Cardinal Path Studio: this curve in ${library}, NOT exactly: ${why.join('; ')}.\n// The SVG export (Export SVG in the app, or cardinal.exportAs('svg')) is the exact curve.`;
}

/**
 * The libraries the curve goes to as code, one row each, in the order the page lists them: the
 * export's name, the library, and what makes its code (with the tension translated). The code's
 * text lists every point: `verdict` says the rest without it, for a panel that follows τ.
 * @type {ReadonlyArray<{ name: string, library: string, make: (doc: import('../state/document.js').Doc) => Code }>}
 */
export const CODE_LIBRARIES = Object.freeze([
  { name: 'd3', library: 'd3-shape', make: codeD3 },
  { name: 'three', library: 'three.js', make: codeThree },
  { name: 'cardinal-spline-js', library: 'cardinal-spline-js', make: codeCardinalSplineJs },
]);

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
