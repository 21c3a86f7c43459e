import { createTiming } from '../motion/createTiming.js';
import { parseEasing } from '../motion/easing.js';
import { progressStops } from '../motion/progressStops.js';
import { createPath, splineToSvgPath } from '../spline/index.js';
import { timingProfile } from '../state/timingSettings.js';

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
 * @returns {{ d: string, closed: boolean, length: number, duration: number, easing: string,
 *   loop: 'once' | 'loop' | 'pingpong', stops: number }}
 *   duration s (0: nothing moves); easing a CSS <easing-function>; stops: how many linear() has
 */
export function motionPlan(doc, options = {}) {
  const path = createPath(doc.points, doc);
  const timing = createTiming(path, timingProfile(doc.timing, doc.points));
  const d = splineToSvgPath(doc.points, doc);
  const loop = options.loop ?? 'loop';
  const base = { d, closed: path.spline.closed, length: path.length, duration: timing.duration, loop, stops: 0 };
  if (!(timing.duration > 0) || !(path.length > 0)) return { ...base, duration: 0, easing: 'linear' };
  const { kind } = doc.timing;
  if (kind === 'constant') return { ...base, easing: 'linear' };
  if (kind === 'eased') return { ...base, easing: parseEasing(doc.timing.easing).text };
  const { t, d: ds } = progressStops(timing, path.length, options.tolerance ?? 0.25);
  const stops = Array.from(t, (x, i) => `${num(ds[i])} ${num(100 * x)}%`);
  return { ...base, easing: `linear(${stops.join(', ')})`, stops: t.length };
}

/** A number for CSS: up to 9 significant digits, no exponent for the sizes that occur. @param {number} v */
export function num(v) {
  const r = Number(v.toPrecision(9));
  return Object.is(r, -0) ? '0' : String(r);
}
