import fc from 'fast-check';

/** A finite coordinate in a screen-like range, with some exact repeats to make coincident points. */
export const coord = fc.oneof(
  fc.double({ min: -2000, max: 2000, noNaN: true, noDefaultInfinity: true }),
  fc.constantFrom(0, 100, -50.5),
);

/** @param {number} min @param {number} max */
export const pointsArb = (min = 2, max = 12) => fc.array(fc.record({ x: coord, y: coord }), { minLength: min, maxLength: max });

export const optionsArb = fc.record({
  tension: fc.double({ min: -0.5, max: 1.5, noNaN: true }),
  grain: fc.integer({ min: 1, max: 30 }),
  closed: fc.boolean(),
  ends: fc.constantFrom('duplicate', 'reflect'),
  alpha: fc.constantFrom(0, 0.5, 1, 0.25),
});

/**
 * A point set whose consecutive points are at least `gap` apart: for properties that need
 * a curve with extent (C1 directions, monotone distances).
 */
export const spreadPointsArb = (min = 2, max = 10, gap = 1) =>
  pointsArb(min, max).filter((pts) => pts.every((p, i) => i === 0 || Math.hypot(p.x - pts[i - 1].x, p.y - pts[i - 1].y) >= gap));

/** @param {ArrayLike<number>} a */
export function allFinite(a) {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) return false;
  return true;
}

/** Scale of a point set, for relative tolerances. @param {{x:number,y:number}[]} pts */
export function scaleOf(pts) {
  let s = 1;
  for (const p of pts) s = Math.max(s, Math.abs(p.x), Math.abs(p.y));
  return s;
}

/** The example road, as seven fixed points: a path with gentle and tight turns. */
export const ROAD = Object.freeze([
  { x: 80, y: 540 },
  { x: 210, y: 330 },
  { x: 370, y: 210 },
  { x: 510, y: 330 },
  { x: 610, y: 490 },
  { x: 750, y: 530 },
  { x: 860, y: 280 },
]);
