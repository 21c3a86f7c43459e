import { buildSpline } from './buildSpline.js';
import { coefficientsToBezier } from './splineToBezier.js';

/**
 * An SVG path `d` string that draws exactly the spline: `M x,y` then one `C` per segment,
 * `Z` at the end of a closed curve. One point gives a lone `M`; none gives ''.
 * @param {ArrayLike<import('./readPoints.js').PointLike>} points
 * @param {import('./resolveOptions.js').SplineOptions} [options]
 * @param {number} [digits] decimals to keep (0–15); full precision when absent
 * @returns {string}
 */
export function splineToSvgPath(points, options, digits) {
  const spline = buildSpline(points, options);
  if (spline.n === 0) return '';
  const f = digits === undefined ? String : (/** @type {number} */ v) => String(+v.toFixed(digits));
  const { xy } = spline;
  const b = coefficientsToBezier(spline);
  // The curve's own start: a B-spline begins near its first point, not on it.
  let d = b.length > 0 ? `M${f(b[0])},${f(b[1])}` : `M${f(xy[0])},${f(xy[1])}`;
  for (let i = 0; i < b.length; i += 8) {
    d += `C${f(b[i + 2])},${f(b[i + 3])} ${f(b[i + 4])},${f(b[i + 5])} ${f(b[i + 6])},${f(b[i + 7])}`;
  }
  return spline.closed ? d + 'Z' : d;
}
