import svgpath from 'svgpath';
import { UserError, valueOf } from '../state/userError.js';

/**
 * An SVG path's first subpath as a dense polyline: parsed by svgpath (a maintained parser; arcs
 * and the shorthand curves made cubic, everything absolute), each line kept, each curve cut into
 * pieces no longer than `step`, so that the polyline strays from the curve by far less than a
 * fitting tolerance of 4·step. What an SVG file or a pasted `d` gives fitKnots.
 * @param {unknown} d an SVG path's `d`
 * @param {number} step px, > 0: the longest piece of a curve
 * @returns {{ xy: Float64Array, closed: boolean, subpaths: number, joints: number[] }} closed: the
 *   subpath ends in Z; subpaths: how many the path has (only the first is taken); joints: the
 *   indices of the points where its commands meet (the natural knots of a path the app exported)
 * @throws {UserError} 'import.badPath' naming what is wrong and where
 */
export function pathPolyline(d, step) {
  if (typeof d !== 'string' || d.trim() === '') {
    throw new UserError(
      'import.notPath',
      { got: valueOf(d) },
      `a path must be SVG path data such as "M0 0 L10 10", got ${String(d)}`,
    );
  }
  const parsed = /** @type {any} */ (svgpath(d));
  if (parsed.err) {
    // svgpath says what and where: "param should start with 0..9 or `.` (at pos 13)".
    const m = /^SvgPath: (.*?)(?: \(at pos (\d+)\))?$/.exec(String(parsed.err));
    const reason = m ? m[1] : String(parsed.err);
    const at = m && m[2] !== undefined ? Number(m[2]) + 1 : 0;
    throw new UserError('import.badPath', { at, reason }, `the path cannot be read at character ${at}: ${reason}`);
  }
  const segments = /** @type {(string | number)[][]} */ (parsed.abs().unarc().unshort().segments);
  const out = [];
  /** @type {number[]} */
  const joints = [];
  let [x, y] = [0, 0];
  let closed = false;
  let subpaths = 0;
  for (const [command, ...a] of segments) {
    const v = /** @type {number[]} */ (a);
    if (command === 'M') {
      subpaths++;
      if (subpaths > 1) continue;
      [x, y] = v;
      out.push(x, y);
    } else if (subpaths > 1) continue;
    else if (command === 'Z') closed = true;
    else if (command === 'L' || command === 'H' || command === 'V') {
      const [x1, y1] = command === 'L' ? v : command === 'H' ? [v[0], y] : [x, v[0]];
      // A line in pieces too: a fit needs points near its corners to hold them tight.
      cubicPoints(out, [x, y, x, y, x1, y1, x1, y1], step);
      [x, y] = [x1, y1];
    } else if (command === 'C' || command === 'Q') {
      const c = command === 'Q' ? quadraticToCubic(x, y, v) : v;
      cubicPoints(out, [x, y, ...c], step);
      [x, y] = [c[4], c[5]];
    } else continue;
    joints.push((out.length >> 1) - 1);
  }
  return { xy: Float64Array.from(out), closed, subpaths, joints: [0, ...joints] };
}

/** A quadratic's control point as a cubic's two. @param {number} x0 @param {number} y0 @param {number[]} q [x1, y1, x, y] */
function quadraticToCubic(x0, y0, [qx, qy, x, y]) {
  return [x0 + (2 / 3) * (qx - x0), y0 + (2 / 3) * (qy - y0), x + (2 / 3) * (qx - x), y + (2 / 3) * (qy - y), x, y];
}

/**
 * A cubic Bézier's points after its start, cut evenly in the parameter into pieces no longer
 * than `step` (the control polygon is longer than the curve, so it bounds them).
 * @param {number[]} out @param {number[]} b [x0, y0, x1, y1, x2, y2, x3, y3] @param {number} step
 */
function cubicPoints(out, b, step) {
  const hull = Math.hypot(b[2] - b[0], b[3] - b[1]) + Math.hypot(b[4] - b[2], b[5] - b[3]) + Math.hypot(b[6] - b[4], b[7] - b[5]);
  const n = Math.min(10000, Math.max(1, Math.ceil(hull / step)));
  for (let i = 1; i <= n; i++) {
    const t = i / n;
    const s = 1 - t;
    const [w0, w1, w2, w3] = [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t];
    out.push(w0 * b[0] + w1 * b[2] + w2 * b[4] + w3 * b[6], w0 * b[1] + w1 * b[3] + w2 * b[5] + w3 * b[7]);
  }
}
