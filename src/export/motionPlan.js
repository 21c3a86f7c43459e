import { createTiming } from '../motion/createTiming.js';
import { bezierOf, parseEasing } from '../motion/easing.js';
import { progressStops } from '../motion/progressStops.js';
import { coefficientsToBezier, createPath, splineToSvgPath } from '../spline/index.js';
import { timingProfile } from '../state/timingSettings.js';
import { show, UserError, valueOf } from '../state/userError.js';

/**
 * What every animation export says about the car's motion, worked out once from the work: the
 * path as SVG `d` (the exact Bézier form, world units, full precision: a browser measures
 * offset-distance along it), the pass's duration, how progress goes in time as a CSS easing,
 * and the loop mode. Pure: the exports only write this down in their own syntax.
 * @param {import('../state/document.js').Doc} doc
 * @param {{ loop?: 'once' | 'loop' | 'pingpong', tolerance?: number }} [options] the loop mode
 *   (the car's; 'loop' by default) and, for 'keys' and 'limits', how far (px) the piecewise-linear
 *   progress may stray from the timing (0.25 by default: half of what the exports promise, the
 *   rest for the browser's own measure of the path)
 * @returns {{ path: import('../spline/createPath.js').Path, d: string, closed: boolean, length: number,
 *   duration: number, easing: string,
 *   loop: 'once' | 'loop' | 'pingpong', stops: number, bezier: number[] | null,
 *   progress: () => { t: ArrayLike<number>, d: ArrayLike<number> } }}
 *   duration s (0: nothing moves); easing a CSS <easing-function>; stops: how many linear() has;
 *   bezier: the timing's cubic Bézier (x1, y1, x2, y2) when it is one and stays within the path
 *   (constant: the straight one);
 *   progress: the piecewise-linear progress within the tolerance, for formats that cannot say the
 *   Bézier (made when first asked for, once); path: the path measured, for formats that place
 *   keyframes along it
 */
export function motionPlan(doc, options = {}) {
  const path = createPath(doc.points, doc);
  const timing = createTiming(path, timingProfile(doc.timing, doc.points));
  const d = splineToSvgPath(doc.points, doc);
  const loop = checkLoop(options.loop ?? 'loop');
  const moves = timing.duration > 0 && path.length > 0;
  /** @type {{ t: ArrayLike<number>, d: ArrayLike<number> } | null} */
  let made = null;
  const progress = () =>
    (made ??= moves ? progressStops(timing, path.length, options.tolerance ?? 0.25) : { t: [0, 1], d: [0, 1] });
  const { kind } = doc.timing;
  const eased = kind === 'eased' ? bezierOf(doc.timing.easing) : null;
  // An easing that overshoots takes the distance past an end, where the app's car waits; a
  // browser would wrap round a closed path there and the libraries extrapolate, so such an
  // easing goes out as its progress, clamped, like the timings no easing names.
  const overshoots = kind === 'eased' && parseEasing(doc.timing.easing).leaves;
  const bezier = kind === 'constant' ? [0, 0, 1, 1] : overshoots ? null : eased;
  const base = {
    path,
    d,
    closed: path.spline.closed,
    length: path.length,
    duration: timing.duration,
    loop,
    stops: 0,
    bezier,
    progress,
  };
  if (!moves) return { ...base, duration: 0, easing: 'linear' };
  if (kind === 'constant') return { ...base, easing: 'linear' };
  if (kind === 'eased' && !overshoots) return { ...base, easing: parseEasing(doc.timing.easing).text };
  const { t, d: ds } = progress();
  const stops = Array.from(t, (x, i) => `${num(ds[i])} ${num(100 * x)}%`);
  return { ...base, easing: `linear(${stops.join(', ')})`, stops: t.length };
}

/**
 * The box that holds the whole curve: its Bézier control points' (the curve lies in their hull,
 * and swings out past the points it passes through), with room for a car of `size` turned any
 * way round it (its half-diagonal, √5/4 of its length) and a margin.
 * @param {ReturnType<typeof motionPlan>} plan @param {number} size the car's length, px
 * @param {ArrayLike<{ x: number, y: number }>} points where the car stands when there is no curve
 * @returns {{ minX: number, minY: number, maxX: number, maxY: number, pad: number }} world px
 */
export function curveBounds(plan, size, points) {
  const bez = coefficientsToBezier(plan.path.spline);
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  const take = (/** @type {number} */ x, /** @type {number} */ y) => {
    [minX, minY, maxX, maxY] = [Math.min(minX, x), Math.min(minY, y), Math.max(maxX, x), Math.max(maxY, y)];
  };
  for (let i = 0; i < bez.length; i += 2) take(bez[i], bez[i + 1]);
  for (let i = 0; i < points.length; i++) take(points[i].x, points[i].y);
  if (!Number.isFinite(minX)) [minX, minY, maxX, maxY] = [0, 0, 0, 0];
  return { minX, minY, maxX, maxY, pad: Math.max(80, (size * Math.sqrt(5)) / 4 + 16) };
}

/** Whether text has a control character (a line break among them). @param {string} text */
const hasControl = (text) => Array.from(text).some((c) => c.charCodeAt(0) < 0x20 || c === '\u007f');

/** A number for CSS: up to 9 significant digits, no exponent for the sizes that occur. @param {number} v */
export function num(v) {
  const r = Number(v.toPrecision(9));
  return Object.is(r, -0) ? '0' : String(r);
}

const LOOPS = Object.freeze(['once', 'loop', 'pingpong']);

/** @param {unknown} loop @returns {'once' | 'loop' | 'pingpong'} */
function checkLoop(loop) {
  if (!LOOPS.includes(/** @type {string} */ (loop))) {
    throw new UserError(
      'option.notOneOf',
      { name: 'loop', values: LOOPS.join('|'), got: valueOf(loop) },
      `loop must be "once", "loop" or "pingpong", got ${show(loop)}`,
    );
  }
  return /** @type {'once' | 'loop' | 'pingpong'} */ (loop);
}

/**
 * Checks what an animation export is given beyond the work (from cardinal.exportAs): the car's
 * length, a library's address, a selector. Each goes into markup or code, so anything that could
 * leave its place there is refused, naming it: a selector goes into a CSS rule (no braces,
 * semicolons, comments or at-rules), a string in a script or a comment (no quotes, backslashes
 * or line breaks) and markup (no angle brackets).
 * @param {{ size?: unknown, url?: unknown, selector?: unknown, page?: unknown, responsive?: unknown }} options
 * @returns {{ size: number, selector: string }} selector: trimmed, '.car' when not given
 * @throws {UserError}
 */
export function checkMotionOptions(options) {
  const size = options.size ?? 48;
  if (typeof size !== 'number' || !Number.isFinite(size) || size < 4 || size > 1000) {
    throw new UserError(
      'number.outOfRange',
      { name: 'size', min: 4, max: 1000, value: valueOf(size) },
      `size must be a number in [4, 1000], got ${show(size)}`,
    );
  }
  for (const key of /** @type {const} */ (['page', 'responsive'])) {
    const v = options[key];
    if (v !== undefined && typeof v !== 'boolean') {
      throw new UserError('export.notBoolean', { name: key, got: valueOf(v) }, `${key} must be true or false, got ${show(v)}`);
    }
  }
  const { url, selector } = options;
  if (url !== undefined && (typeof url !== 'string' || !/^(https?:\/\/|\.{0,2}\/)[^\s"'<>`\\]*$/.test(url))) {
    throw new UserError('export.badUrl', { got: valueOf(url) }, `url must be an http(s) or relative address, got ${show(url)}`);
  }
  if (
    selector !== undefined &&
    (typeof selector !== 'string' ||
      selector.trim() === '' ||
      /[{}<>;/@'"\\`\u2028\u2029]/.test(selector) ||
      hasControl(selector))
  ) {
    throw new UserError(
      'export.badSelector',
      { got: valueOf(selector) },
      `selector must be a CSS selector, got ${show(selector)}`,
    );
  }
  return { size, selector: selector === undefined ? '.car' : /** @type {string} */ (selector).trim() };
}
