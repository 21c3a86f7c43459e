import { fitKnotsSteps } from '../spline/fitKnots.js';
import { UserError, valueOf } from '../state/userError.js';
import { pathPolyline } from './pathPolyline.js';

/** The tolerances a fit may be asked for, px. */
const TOLERANCE = Object.freeze({ min: 0.05, max: 100 });

/**
 * An SVG path's first subpath as the work's knots: read into a dense polyline, then fitted with
 * the fewest knots whose curve (the work's τ, ends and α) stays within the tolerance of it. A `Z`
 * makes the curve closed. Pure: the caller applies the points as one edit.
 * @param {import('../state/document.js').Doc} doc the work whose curve settings the fit uses
 * @param {unknown} d SVG path data
 * @param {{ tolerance?: unknown }} [options] tolerance px, in [0.05, 100], 1 by default
 * @returns {{ points: { x: number, y: number }[], closed: boolean, curve: 'cardinal' | 'kochanek-bartels' | 'b-spline', knots: number,
 *   maxDeviation: number, subpaths: number }} subpaths: how many the path has (only the first is
 *   fitted); curve: the family the knots are for (see fittedFamily)
 * @throws {UserError} naming what is wrong: the tolerance, or the path and where
 */
export function importPath(doc, d, options = {}) {
  const steps = importPathSteps(doc, d, options);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/**
 * importPath in steps (see fitKnotsSteps): the path is read at once, the fit made a bounded
 * piece at a time, so that a page can stay responsive, show progress and give up.
 * @param {import('../state/document.js').Doc} doc @param {unknown} d @param {{ tolerance?: unknown }} [options]
 * @returns {Generator<void, ReturnType<typeof importPath>, void>}
 * @throws {UserError} as importPath, on the first step
 */
export function* importPathSteps(doc, d, options = {}) {
  const tolerance = options.tolerance ?? 1;
  if (typeof tolerance !== 'number' || !(tolerance >= TOLERANCE.min && tolerance <= TOLERANCE.max)) {
    throw new UserError(
      'number.outOfRange',
      { name: 'tolerance', label: 'importPath.tolerance', min: TOLERANCE.min, max: TOLERANCE.max, value: valueOf(tolerance) },
      `tolerance must be a number in [${TOLERANCE.min}, ${TOLERANCE.max}], got ${String(tolerance)}`,
    );
  }
  // Pieces as long as the tolerance: a curve's chords stray from it by far less (length² · κ / 8),
  // and a corner has points within it on both sides to hold it.
  const { xy, closed, joints, subpaths } = pathPolyline(d, tolerance);
  const family = fittedFamily(doc.curve);
  const curve = {
    curve: family,
    tension: doc.tension,
    continuity: doc.continuity,
    bias: doc.bias,
    ends: doc.ends,
    alpha: doc.alpha,
    closed,
  };
  const fit = yield* fitKnotsSteps(xy, { ...curve, tolerance, anchors: joints });
  return { points: fit.points, closed, curve: family, knots: fit.points.length, maxDeviation: fit.maxDeviation, subpaths };
}

/**
 * The family a fit is made in: the work's own when it is local (the Cardinal, Kochanek–Bartels
 * with the work's c and b, the B-spline);
 * the Cardinal for the natural spline, which is global: a fit measures a segment from the knots
 * round it, and the natural spline's segments depend on all of them. The caller makes the
 * work that family and says so.
 * @param {string} curve the work's family
 * @returns {'cardinal' | 'kochanek-bartels' | 'b-spline'}
 */
export function fittedFamily(curve) {
  return curve === 'b-spline' || curve === 'kochanek-bartels' ? curve : 'cardinal';
}
