import { gaussLength, partLength, smoothOn } from './arcLength.js';
import { buildSpline } from './buildSpline.js';
import { curvatureNear, directionFloor } from './curvature.js';
import { STRIDE } from './coefficients.js';
import { ddxAt, ddyAt, dxAt, dyAt, speedAt, xAt, yAt } from './evaluate.js';
import { headingAt } from './heading.js';
import { speedRoots } from './speedRoots.js';

/** Pieces per segment in the distance table (quarters of u): inversion starts inside one. */
const PIECES = 4;
/** speedRoots' answer for the segment being measured: [r₁, w₁, r₂, w₂, lead]. */
const roots = new Float64Array(5);

/**
 * @typedef {object} PathPoint
 * @property {number} x
 * @property {number} y
 * @property {number} angle heading, radians in (−π, π], atan2 of the analytic tangent
 * @property {number} segment segment index, 0 ≤ segment < segments (0 when there are none)
 * @property {number} u parameter within the segment, ∈ [0, 1]
 */

/**
 * @typedef {object} Path
 * @property {number} length total arc length, in the points' units
 * @property {import('./buildSpline.js').Spline} spline the curve it measures
 * @property {Float64Array} pieces arc length of each quarter [j/4, (j+1)/4] of every segment
 * @property {Uint8Array} refined 1 where a quarter is near a cusp or a tight turn (a root of
 *   P′ near it, see speedRoots) and was measured by partLength's finer rules; 0 where one
 *   Gauss–Legendre rule measures it
 * @property {Float64Array} table cumulative length at the start of every quarter, and the total
 * @property {number} floor lengths below this are rounding noise for this drawing
 * @property {(distance: number, out?: PathPoint) => PathPoint} pointAt
 *   the point at a distance ∈ [0, length] from the start (clamped), O(log n)
 * @property {() => (distance: number, out?: PathPoint) => PathPoint} cursor a pointAt for queries
 *   that move on a little at a time (a car, a sampled motion): it tries the last answer's piece
 *   first and starts Newton's method from the last answer's u; the same points as pointAt's,
 *   to 1e-12 of a piece
 * @property {(segment: number, u: number) => number} distanceAt arc length from the start to (segment, u)
 * @property {(distance: number) => number} curvatureAt signed curvature κ (1/px, positive turning
 *   clockwise on screen) at a distance from the start, finite everywhere: where |P′| vanishes,
 *   the limit from the side the car arrives on; 0 on a path with no segment
 */

/**
 * An arc-length parametrized path over the Cardinal spline through `points`. Lengths come from
 * the polynomials themselves (Gauss–Legendre on |P′(u)|, and near a cusp a rule that integrates
 * the kink exactly, placed where the roots of P′ say it is), never from the grain polyline, so
 * they do not depend on grain.
 * @param {ArrayLike<import('./readPoints.js').PointLike>} points
 * @param {import('./resolveOptions.js').SplineOptions} [options]
 * @returns {Path}
 */
export function createPath(points, options) {
  return createPathFromSpline(buildSpline(points, options));
}

/**
 * As createPath, over an already built spline (which the path then reads, not copies).
 * @param {import('./buildSpline.js').Spline} spline
 * @returns {Path}
 */
export function createPathFromSpline(spline) {
  const count = spline.segments * PIECES;
  let extent = 0;
  for (let i = 0; i < spline.xy.length; i++) extent = Math.max(extent, Math.abs(spline.xy[i]));
  /** @type {Path} */
  const path = {
    length: 0,
    spline,
    pieces: new Float64Array(count),
    refined: new Uint8Array(count),
    table: new Float64Array(count + 1),
    // Without a floor, a segment 1e-158 across squares its speed into subnormals and the
    // refinement never converges.
    floor: 1e-15 * extent + 1e-300,
    pointAt: (distance, out) => pointAt(path, distance, out),
    cursor() {
      /** @type {Memo} */
      const memo = { piece: -1, u: 0, d: 0 };
      return (distance, out) => pointAt(path, distance, out, memo);
    },
    distanceAt: (segment, u) => distanceAt(path, segment, u),
    curvatureAt: (distance) => curvatureAt(path, distance),
  };
  for (let k = 0; k < spline.segments; k++) measureSegment(path, k);
  accumulate(path, 0);
  return path;
}

/**
 * Re-measures a path after moveSplinePoint changed some segments of its spline. Only those
 * segments are integrated again; the running totals after the first of them are re-added
 * (O(n) additions, the same sums a full recompute makes).
 * @param {Path} path updated in place
 * @param {number[]} changed segment indices, as moveSplinePoint returns them
 * @returns {Path} path
 */
export function updatePath(path, changed) {
  if (changed.length === 0) return path;
  for (const k of changed) measureSegment(path, k);
  accumulate(path, Math.min(...changed) * PIECES);
  return path;
}

/** @param {Path} path @param {number} from first piece whose running total is stale */
function accumulate(path, from) {
  const { table, pieces } = path;
  for (let i = from; i < pieces.length; i++) table[i + 1] = table[i] + pieces[i];
  path.length = table[table.length - 1];
}

/** @param {Path} path @param {number} k */
function measureSegment(path, k) {
  const { coeffs } = path.spline;
  const { pieces, refined } = path;
  const o = STRIDE * k;
  const i = k * PIECES;
  const count = speedRoots(coeffs, o, roots);
  for (let j = 0; j < PIECES; j++) {
    const a = j / PIECES;
    const b = (j + 1) / PIECES;
    refined[i + j] = smoothOn(roots, count, a, b) ? 0 : 1;
    pieces[i + j] = refined[i + j] ? partLength(coeffs, o, a, b, roots, count) : gaussLength(coeffs, o, a, b);
  }
}

/**
 * Length from the start of piece i (at u = ua) to u, by the rule the piece was measured with:
 * the whole quarter then comes out as its table length exactly, and pointAt never stands still
 * at a quarter's end.
 * @param {Path} path @param {number} i piece index @param {number} ua @param {number} u
 */
function lengthWithin(path, i, ua, u) {
  const o = STRIDE * ((i / PIECES) | 0);
  const { coeffs } = path.spline;
  if (!path.refined[i]) return gaussLength(coeffs, o, ua, u);
  return partLength(coeffs, o, ua, u, roots, speedRoots(coeffs, o, roots));
}

/**
 * What a cursor remembers of its last answer: the piece, and the u and distance found there.
 * @typedef {{ piece: number, u: number, d: number }} Memo
 */

/**
 * @param {Path} path @param {number} distance @param {PathPoint} [out]
 * @param {Memo} [memo] a cursor's: its piece is tried first, its u is Newton's start
 * @returns {PathPoint}
 */
function pointAt(path, distance, out, memo) {
  if (typeof distance !== 'number' || Number.isNaN(distance)) {
    throw new TypeError(`distance must be a number, got ${distance}`);
  }
  const result = out || { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  const { spline, table, length } = path;
  const { coeffs, segments, closed, xy, n } = spline;
  if (segments === 0) {
    result.x = n > 0 ? xy[0] : 0;
    result.y = n > 0 ? xy[1] : 0;
    result.angle = 0;
    result.segment = 0;
    result.u = 0;
    return result;
  }
  const d = distance <= 0 ? 0 : distance >= length ? length : distance;
  const lo = pieceOf(table, d, memo ? memo.piece : -1);
  const k = (lo / PIECES) | 0;
  const ua = (lo % PIECES) / PIECES;
  const o = STRIDE * k;
  // A cursor's next query is a little further on: one step from its last u is a close start.
  let guess = NaN;
  if (memo && memo.piece === lo) {
    const v = speedAt(coeffs, o, memo.u);
    if (v > 0) guess = memo.u + (d - memo.d) / v;
  }
  const u = d >= length ? 1 : invert(path, lo, ua, d - table[lo], guess);
  if (memo) {
    memo.piece = lo;
    memo.u = u;
    memo.d = d;
  }
  result.x = xAt(coeffs, o, u);
  result.y = yAt(coeffs, o, u);
  result.angle = headingAt(coeffs, segments, closed, k, u);
  result.segment = k;
  result.u = u;
  return result;
}

/**
 * The largest piece i with table[i] ≤ d. The `hint` and the piece after it are tried first (a
 * cursor's queries move on a little); otherwise the search starts where d would be if pieces
 * were equally long and gallops from there, so that a random query on a long path reads a few
 * entries near its answer instead of log₂ n scattered ones (each a cache miss).
 * @param {Float64Array} table ascending, pieces + 1 entries @param {number} d ∈ [0, length]
 * @param {number} hint a piece to try first, or −1
 */
function pieceOf(table, d, hint) {
  const last = table.length - 2;
  if (hint >= 0 && hint <= last && table[hint] <= d) {
    if (d < table[hint + 1] || hint === last) return hint;
    if (hint + 1 === last || d < table[hint + 2]) return hint + 1;
  }
  const length = table[last + 1];
  const g = length > 0 ? Math.min(last, Math.floor((d / length) * (last + 1))) : 0;
  /** @type {number} */
  let lo;
  /** @type {number} */
  let hi;
  if (table[g] <= d) {
    // Gallop up: lo stays at or below the answer, hi ends above it.
    let step = 1;
    lo = g;
    while (g + step <= last && table[g + step] <= d) {
      lo = g + step;
      step *= 2;
    }
    hi = Math.min(last, g + step - 1);
  } else {
    let step = 1;
    hi = g - 1;
    while (g - step > 0 && table[g - step] > d) {
      hi = g - step - 1;
      step *= 2;
    }
    lo = Math.max(0, g - step);
  }
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (table[mid] <= d) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/**
 * Solves length(ua → u) = r for u in piece i by Newton's method (the derivative of the
 * length is the speed), falling back to bisection whenever a step leaves the bracket. It starts
 * from `guess` when that is inside the piece, else from the inverse of the cubic that has the
 * piece's length and the speeds at its ends (within ~1e-4 of the answer on a smooth piece, so
 * that two or three steps reach 1e-12).
 * @param {Path} path @param {number} i piece index @param {number} ua start of the piece
 * @param {number} r remaining distance within the piece, ≥ 0 @param {number} guess u, or NaN
 */
function invert(path, i, ua, r, guess) {
  const pieceLength = path.pieces[i];
  const ub = ua + 1 / PIECES;
  if (!(r > 0) || !(pieceLength > 0)) return ua;
  if (r >= pieceLength) return ub;
  const o = STRIDE * ((i / PIECES) | 0);
  const { coeffs } = path.spline;
  const tol = Math.max(pieceLength * 1e-12, path.floor);
  let lo = ua;
  let hi = ub;
  let u = guess > ua && guess < ub ? guess : ua + (ub - ua) * hermiteStart(r / pieceLength, coeffs, o, ua, ub, pieceLength);
  const smooth = !path.refined[i];
  for (let iter = 0; iter < 60; iter++) {
    const f = lengthWithin(path, i, ua, u) - r;
    if (Math.abs(f) <= tol) break;
    if (f > 0) hi = u;
    else lo = u;
    const x1 = dxAt(coeffs, o, u);
    const y1 = dyAt(coeffs, o, u);
    const speed = Math.sqrt(x1 * x1 + y1 * y1);
    let next = speed > 0 ? u - f / speed : NaN;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    else if (smooth && Math.abs(next - u) < 1e-3 * (ub - ua) && Math.abs(f) <= 1e5 * tol) {
      // Newton's residual after a short step on a smooth piece is ½·s″·δu² (s″ = d|P′|/du, the
      // next term a thousandth of it): when that is within tol, the step is taken unmeasured.
      // (The measured length's slope differs from the speed by up to ~1e-6 of it near the rule's
      // limit, a residual of 1e-6·|f|: hence |f| ≤ 1e5·tol.)
      const bend = (x1 * ddxAt(coeffs, o, u) + y1 * ddyAt(coeffs, o, u)) / speed;
      const du = next - u;
      if (Math.abs(0.5 * bend * du * du) <= 0.5 * tol) return next;
    }
    if (next === u) break;
    u = next;
  }
  return u;
}

/**
 * Where in a piece, t ∈ [0, 1], the fraction `f` of its length is reached, by the cubic
 * Hermite model of its length: 0 and 1 at the ends, slopes the speeds there × the piece's u
 * span / its length. Three Newton steps on that cubic (no square roots); falls back to f.
 * @param {number} f ∈ (0, 1) @param {Float64Array} coeffs @param {number} o
 * @param {number} ua @param {number} ub @param {number} length the piece's
 */
function hermiteStart(f, coeffs, o, ua, ub, length) {
  const m0 = (speedAt(coeffs, o, ua) * (ub - ua)) / length;
  const m1 = (speedAt(coeffs, o, ub) * (ub - ua)) / length;
  // s(t) = (m0 + m1 − 2)t³ + (3 − 2m0 − m1)t² + m0·t
  const c3 = m0 + m1 - 2;
  const c2 = 3 - 2 * m0 - m1;
  let t = f;
  for (let k = 0; k < 3; k++) {
    const value = ((c3 * t + c2) * t + m0) * t - f;
    const slope = (3 * c3 * t + 2 * c2) * t + m0;
    if (!(slope > 0)) return f;
    t -= value / slope;
  }
  return t > 0 && t < 1 ? t : f;
}

/**
 * @param {Path} path @param {number} segment @param {number} u
 * @returns {number}
 */
function distanceAt(path, segment, u) {
  const { segments } = path.spline;
  if (segments === 0) return 0;
  const k = Math.min(Math.max(0, Math.floor(segment)), segments - 1);
  const t = Math.min(Math.max(0, u), 1);
  const j = Math.min(PIECES - 1, Math.floor(t * PIECES));
  const i = k * PIECES + j;
  const ua = j / PIECES;
  return path.table[i] + (t > ua ? lengthWithin(path, i, ua, t) : 0);
}

/** @param {Path} path @param {number} distance */
function curvatureAt(path, distance) {
  if (path.spline.segments === 0) return 0;
  const p = pointAt(path, distance);
  return curvatureNear(path.spline.coeffs, STRIDE * p.segment, p.u, directionFloor(path));
}
