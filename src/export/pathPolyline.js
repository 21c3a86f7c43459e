import svgpath from 'svgpath';
import { LIMITS } from '../state/limits.js';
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
 * @throws {UserError} naming what is wrong and where (see PATH_ERRORS), or 'import.tooLarge' when
 *   the polyline would have more than LIMITS.maxSamples points
 */
export function pathPolyline(d, step) {
  if (typeof d !== 'string' || d.trim() === '') {
    throw new UserError(
      'import.notPath',
      { got: valueOf(d) },
      `a path must be SVG path data such as "M0 0 L10 10", got ${String(d)}`,
    );
  }
  // svgpath would first complain of what follows a stray letter ("hello": h is a command).
  if (!/^[\s,]*[Mm]/.test(d)) throw new UserError('import.startM', {}, 'a path must start with M (a move to its first point)');
  const parsed = /** @type {any} */ (svgpath(d));
  if (parsed.err) throw pathError(String(parsed.err));
  const segments = /** @type {(string | number)[][]} */ (parsed.abs().unarc().unshort().segments);
  const count = pieceCount(segments, step);
  if (count > LIMITS.maxSamples) {
    throw new UserError(
      'import.tooLarge',
      { count, limit: LIMITS.maxSamples, step },
      `the path is too long for its tolerance: it would be ${count} points, the limit is ${LIMITS.maxSamples}`,
    );
  }
  const out = [];
  /** @type {number[]} */
  const joints = [];
  let [x, y] = [0, 0];
  let [closed, subpaths, last] = [false, 0, ''];
  for (const [command, ...a] of segments) {
    const v = /** @type {number[]} */ (a);
    // After a Z, a command that is not a move begins another subpath where the last one began.
    if (command === 'M' || last === 'Z') subpaths++;
    last = String(command);
    if (subpaths > 1) continue;
    if (command === 'M') {
      [x, y] = v;
      out.push(x, y);
    } else if (command === 'Z') {
      // The closing line is part of the outline: in pieces like any other, back to the start.
      cubicPoints(out, [x, y, x, y, out[0], out[1], out[0], out[1]], step);
      closed = true;
    } else if (command === 'L' || command === 'H' || command === 'V') {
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

/**
 * What svgpath says is wrong, as the page says it: its message's pattern, the error's code and
 * what it names. The position svgpath gives counts from 0; a user counts from 1.
 * @type {ReadonlyArray<{ pattern: RegExp, code: string, params: (m: RegExpExecArray) => Record<string, string | number> }>}
 */
const PATH_ERRORS = Object.freeze([
  {
    pattern: /^SvgPath: bad command (.) \(at pos (\d+)\)$/,
    code: 'import.badCommand',
    params: (m) => ({ command: m[1], at: +m[2] + 1 }),
  },
  { pattern: /^SvgPath: missed param \(at pos (\d+)\)$/, code: 'import.missingNumber', params: (m) => ({ at: +m[1] + 1 }) },
  {
    pattern: /^SvgPath: arc flag can be 0 or 1 only \(at pos (\d+)\)$/,
    code: 'import.arcFlag',
    params: (m) => ({ at: +m[1] + 1 }),
  },
  { pattern: /^SvgPath: string should start with `M` or `m`$/, code: 'import.startM', params: () => ({}) },
  // A number that does not start right, starts with a 0 it should not, or has a bad exponent.
  { pattern: /^SvgPath: .*\(at pos (\d+)\)$/, code: 'import.badNumber', params: (m) => ({ at: +m[1] + 1 }) },
]);

/** svgpath's message as a UserError in the page's words. @param {string} message */
function pathError(message) {
  // "SvgPath: param should start with 0..9 or `.` (at pos 13)": what, and where from 0.
  const [, reason, pos] = /^SvgPath: (.*?)(?: \(at pos (\d+)\))?$/.exec(message) ?? [message, message];
  const said =
    pos === undefined ? `the path cannot be read: ${reason}` : `the path cannot be read at character ${+pos + 1}: ${reason}`;
  for (const { pattern, code, params } of PATH_ERRORS) {
    const m = pattern.exec(message);
    if (m) return new UserError(code, params(m), said);
  }
  return new UserError('import.badPath', { reason }, said);
}

/**
 * How many points the first subpath's polyline will have at `step`, counted before any is made;
 * a coordinate that is not finite or lies beyond the editor's limit is refused here too.
 * @param {(string | number)[][]} segments absolute, cubic or line @param {number} step
 * @throws {UserError} 'import.unreadNumber', 'import.farCoordinate'
 */
function pieceCount(segments, step) {
  let [x, y, count, moves] = [0, 0, 1, 0];
  for (const [command, ...a] of segments) {
    const v = /** @type {number[]} */ (a);
    if (command === 'M' && ++moves > 1) break;
    if (v.some(Number.isNaN)) {
      throw new UserError('import.unreadNumber', {}, 'the path has a number that cannot be read (a lone "." or "-")');
    }
    const far = v.find((c) => !(Math.abs(c) <= LIMITS.maxCoordinate));
    if (far !== undefined) {
      throw new UserError(
        'import.farCoordinate',
        { value: String(far), limit: LIMITS.maxCoordinate },
        `the path reaches ${far}, outside ±${LIMITS.maxCoordinate} px`,
      );
    }
    if (command === 'M') [x, y] = v;
    else if (command === 'L' || command === 'H' || command === 'V') {
      const [x1, y1] = command === 'L' ? v : command === 'H' ? [v[0], y] : [x, v[0]];
      count += Math.min(10000, Math.max(1, Math.ceil(Math.hypot(x1 - x, y1 - y) / step)));
      [x, y] = [x1, y1];
    } else if (command === 'C' || command === 'Q') {
      const c = command === 'Q' ? quadraticToCubic(x, y, v) : v;
      const hull = Math.hypot(c[0] - x, c[1] - y) + Math.hypot(c[2] - c[0], c[3] - c[1]) + Math.hypot(c[4] - c[2], c[5] - c[3]);
      count += Math.min(10000, Math.max(1, Math.ceil(hull / step)));
      [x, y] = [c[4], c[5]];
    }
  }
  return count;
}
