/**
 * Snapping a candidate world position while a point is added or dragged: to the grid, to a round
 * angle from the previous point, or into line with other points. Pure functions, world units in
 * and out, no DOM. The caller turns its pixel reach into world units (e.g. 8 px / zoom), so a snap
 * feels the same at every zoom.
 *
 * Angles are measured from +x towards +y. The y axis points down, as on screen, so +90° is
 * straight down and a positive angle turns clockwise on screen.
 *
 * @typedef {import('./camera.js').Point} Point
 * @typedef {{ axis: 'x' | 'y' | 'angle', value: number, from: Point, to: Point }} Guide the thin
 *   line to draw for a snap: axis 'x' is the vertical line x = value, from the other point to the
 *   snapped one; axis 'y' the horizontal line y = value; 'angle' the ray at `value` degrees from
 *   the previous point to the snapped one. World units.
 * @typedef {'none' | 'grid' | 'angle' | 'align' | 'grid+align'} SnapKind which rules set the
 *   coordinates: 'grid+align' means one axis from a point, the other from the grid
 * @typedef {{ grid: number | null, from: Point | null, others: ReadonlyArray<Point>, reach: number,
 *   angleStep?: number, skip?: ReadonlySet<number> }} SnapContext skip: indices of `others` not
 *   to align with (the points being dragged), so a caller need not copy a long list on every move
 * @typedef {{ x: number, y: number, guides: Guide[], kind: SnapKind }} Snapped
 */

const RAD = Math.PI / 180;
const DEFAULT_ANGLE_STEP = 15;

/**
 * The nearest grid intersection: each coordinate rounded to a multiple of step, as
 * Math.round(v / step)·step, the same k·step gridLines draws, so the point sits on a drawn line.
 * @param {Point} p world units @param {number} step world units, > 0; otherwise p is returned
 * @returns {Point} a copy; never -0
 */
export function snapToGrid(p, step) {
  if (!positive(step)) return { x: p.x, y: p.y };
  return { x: roundTo(p.x, step), y: roundTo(p.y, step) };
}

/**
 * The point at the same distance from `from` as p, its direction from `from` rounded to the
 * nearest multiple of stepDeg (0° = +x, +90° = +y = down on screen). Multiples of 90° are exact
 * (a horizontal snap keeps from.y to the bit) and 45° gives equal |dx| and |dy|.
 * @param {Point} p world units @param {Point} from world units, the point the angle is taken at
 * @param {number} [stepDeg] degrees, > 0 (15 gives 0°, 15°, 30°, …)
 * @returns {Point} a copy of p when p equals from, or stepDeg or a coordinate is unusable
 */
export function snapAngle(p, from, stepDeg = DEFAULT_ANGLE_STEP) {
  const a = angleSnap(p, from, stepDeg);
  return a ? { x: a.x, y: a.y } : { x: p.x, y: p.y };
}

/**
 * Lines p up with other points: x takes the x of the other point nearest p in x, if within reach,
 * and y independently the y of the one nearest in y. On equal distance the lower index wins.
 * @param {Point} p world units
 * @param {ReadonlyArray<Point>} others world units; the caller leaves out the point being dragged
 * @param {number} reach world units; ≤ 0 (or NaN) aligns nothing
 * @returns {{ x: number, y: number, guides: Guide[] }} one guide per aligned axis, x first
 */
export function snapAlign(p, others, reach) {
  const ix = nearestOnAxis(p, others, reach, 'x');
  const iy = nearestOnAxis(p, others, reach, 'y');
  const x = ix < 0 ? p.x : others[ix].x;
  const y = iy < 0 ? p.y : others[iy].y;
  return { x, y, guides: guidesFor(others, ix, iy, { x, y }) };
}

/**
 * Every snap in one call, with this precedence:
 * 1. `from` given (adding a point, angle snapping on) and p within reach of a round direction
 *    from it (the point moved onto that ray by at most `reach`): the angle snap alone decides,
 *    kind 'angle', its ray as the guide; grid and alignment are ignored, so the segment keeps its
 *    round direction. Far from every ray (or on `from`, where there is no direction) it does not
 *    capture, as no snap does past its reach: the rules below apply.
 * 2. Otherwise, on each axis separately: alignment to another point beats the grid (lining up
 *    with a point is what a user aims for; the grid is the fallback), then the grid if it is on,
 *    else p's own coordinate. kind 'align' when points set every snapped axis, 'grid' when only
 *    the grid did, 'grid+align' when one of each, 'none' when nothing applied.
 * Guides are the alignment guides or the angle's ray, ending at the returned point. Finite input
 * gives finite output.
 * @param {Point} p world units
 * @param {SnapContext} context grid: step in world units, or null when grid snapping is off;
 *   from: the previous point, or null; others: points to align with; reach: world units;
 *   angleStep: degrees, 15 when left out
 * @returns {Snapped}
 */
export function snapPoint(p, context) {
  const { grid, from, others, reach, skip } = context;
  if (from) {
    const a = angleSnap(p, from, context.angleStep ?? DEFAULT_ANGLE_STEP);
    if (a && Math.hypot(a.x - p.x, a.y - p.y) <= reach) {
      const to = { x: a.x, y: a.y };
      const ray = { axis: /** @type {const} */ ('angle'), value: a.deg, from: { x: from.x, y: from.y }, to };
      return { x: a.x, y: a.y, guides: [ray], kind: 'angle' };
    }
  }
  const ix = nearestOnAxis(p, others, reach, 'x', skip);
  const iy = nearestOnAxis(p, others, reach, 'y', skip);
  const gridOn = grid != null && positive(grid);
  const g = gridOn ? snapToGrid(p, grid) : p;
  const x = ix < 0 ? g.x : others[ix].x;
  const y = iy < 0 ? g.y : others[iy].y;
  const aligned = ix >= 0 || iy >= 0;
  const gridded = gridOn && (ix < 0 || iy < 0);
  /** @type {SnapKind} */
  const kind = aligned ? (gridded ? 'grid+align' : 'align') : gridded ? 'grid' : 'none';
  return { x, y, guides: guidesFor(others, ix, iy, { x, y }), kind };
}

/**
 * The angle snap, or null when there is no direction to round.
 * @param {Point} p @param {Point} from @param {number} stepDeg
 * @returns {{ x: number, y: number, deg: number } | null} deg: the rounded direction, degrees
 */
function angleSnap(p, from, stepDeg) {
  const dx = p.x - from.x;
  const dy = p.y - from.y;
  const r = Math.hypot(dx, dy);
  if (!positive(r) || !positive(stepDeg)) return null;
  // + 0: never -0 (from.x = -0 plus r·0, or a direction rounded to −0°).
  const deg = Math.round(Math.atan2(dy, dx) / RAD / stepDeg) * stepDeg + 0;
  const [c, s] = unitAt(deg);
  return { x: from.x + r * c + 0, y: from.y + r * s + 0, deg };
}

/**
 * (cos, sin) of an angle in degrees, exact at multiples of 90° and symmetric about 45°: Math.cos
 * of π/2 is 6e-17, not 0, and cos(π/4) and sin(π/4) differ in the last bit. The angle is reduced
 * to [0°, 90°) and turned back by whole quarter turns, which only swap and negate.
 * @param {number} deg degrees @returns {[number, number]}
 */
function unitAt(deg) {
  const turn = ((deg % 360) + 360) % 360;
  const quadrant = Math.floor(turn / 90);
  const q = turn - 90 * quadrant;
  let c = Math.SQRT1_2;
  let s = Math.SQRT1_2;
  if (q < 45) [c, s] = [Math.cos(q * RAD), Math.sin(q * RAD)];
  else if (q > 45) [c, s] = [Math.sin((90 - q) * RAD), Math.cos((90 - q) * RAD)];
  if (quadrant === 1) return [-s, c];
  if (quadrant === 2) return [-c, -s];
  if (quadrant === 3) return [s, -c];
  return [c, s];
}

/**
 * The index of the other point nearest p on one axis, within reach; the lower index on a tie.
 * @param {Point} p @param {ReadonlyArray<Point>} others @param {number} reach
 * @param {'x' | 'y'} axis @param {ReadonlySet<number>} [skip] indices to pass over
 * @returns {number} -1 for none
 */
function nearestOnAxis(p, others, reach, axis, skip) {
  if (!(reach > 0) || !others) return -1;
  let best = -1;
  let bestD = Infinity;
  for (let i = 0; i < others.length; i++) {
    if (skip?.has(i)) continue;
    const o = others[i];
    const d = Math.abs(o[axis] - p[axis]);
    // A point with a non-finite coordinate would put NaN in a guide; strict <: an equal
    // distance later in the list does not displace the earlier one.
    if (Number.isFinite(o.x) && Number.isFinite(o.y) && d <= reach && d < bestD) {
      best = i;
      bestD = d;
    }
  }
  return best;
}

/**
 * @param {ReadonlyArray<Point>} others @param {number} ix @param {number} iy indices, -1 for none
 * @param {Point} to the snapped point @returns {Guide[]}
 */
function guidesFor(others, ix, iy, to) {
  /** @type {Guide[]} */
  const guides = [];
  if (ix >= 0) guides.push({ axis: 'x', value: others[ix].x, from: { x: others[ix].x, y: others[ix].y }, to: { ...to } });
  if (iy >= 0) guides.push({ axis: 'y', value: others[iy].y, from: { x: others[iy].x, y: others[iy].y }, to: { ...to } });
  return guides;
}

/**
 * v rounded to a multiple of step; v itself if that overflows.
 * @param {number} v @param {number} step > 0
 */
function roundTo(v, step) {
  // + 0: Math.round(-0.4) is -0, which a label or a saved file would show as "-0".
  const r = Math.round(v / step) * step + 0;
  return Number.isFinite(r) ? r : v;
}

/** @param {number} v @returns {boolean} finite and > 0 */
function positive(v) {
  return v > 0 && v < Infinity;
}
