// Tests added after mutation testing (npm run mutate): where the tangent vanishes, which
// neighbour headingAt borrows from (forward first, wrapping only on a closed curve, the end of
// a segment behind and the start of one ahead), and the higher-derivative fallbacks.
import { describe, expect, it } from 'vitest';
import { headingAt } from '../../src/spline/index.js';

/** Segments from [ax, bx, cx, dx, ay, by, cy, dy] rows. @param {number[][]} rows */
const segs = (...rows) => Float64Array.from(rows.flat());
/** A segment that is a single point. */
const spot = (x = 5, y = 5) => [0, 0, 0, x, 0, 0, 0, y];
/** x = u, y = u + u²: heading π/4 at u = 0 and atan2(3, 1) at u = 1. */
const bend = [0, 0, 1, 5, 0, 1, 1, 5];
const START = Math.PI / 4;
const END = Math.atan2(3, 1);

describe('headingAt on a segment without a direction', () => {
  it('on an open curve, takes the start of the nearest real segment ahead', () => {
    const c = segs(spot(), spot(), bend);
    expect(headingAt(c, 3, false, 0, 0.5)).toBeCloseTo(START, 12);
    expect(headingAt(c, 3, false, 1, 0.5)).toBeCloseTo(START, 12);
  });

  it('on a closed curve, wraps around to the end of the segment behind', () => {
    const c = segs(spot(), spot(), bend);
    expect(headingAt(c, 3, true, 0, 0.5)).toBeCloseTo(END, 12);
  });

  it('looks ahead before it looks behind, at the same distance', () => {
    // segment 1 heads +x, segment 3 (behind 0, closing the loop) heads +y
    const c = segs(spot(), [0, 0, 1, 5, 0, 0, 0, 5], spot(), [0, 0, 0, 5, 0, 0, 1, 5]);
    expect(headingAt(c, 4, true, 0, 0.5)).toBe(0);
    expect(headingAt(c, 4, true, 2, 0.5)).toBeCloseTo(Math.PI / 2, 12);
  });

  it('never reads past `segments`, whatever the buffer holds after them', () => {
    // a reused coefficient buffer: the third row is stale, the curve has two point segments
    const c = segs(spot(), spot(), bend);
    expect(headingAt(c, 2, false, 0, 0.5)).toBe(0);
    expect(headingAt(c, 2, false, 1, 0.5)).toBe(0);
  });

  it('goes on past the first neighbours to segments two away', () => {
    const c = segs(bend, spot(), spot(), spot(), spot());
    expect(headingAt(c, 5, false, 2, 0.5)).toBeCloseTo(END, 12);
  });
});

describe('headingAt on a segment of its own', () => {
  it('uses its own tangent whichever coordinate moves: x constant, y = u³', () => {
    const c = segs([0, 0, 0, 5, 1, 0, 0, 5], spot());
    expect(headingAt(c, 2, false, 0, 0.5)).toBeCloseTo(Math.PI / 2, 12);
  });

  it('falls back to the cubic term where P′ and P″ both vanish: y = −u³ at u = 0 heads −y', () => {
    const c = segs([0, 0, 0, 5, -1, 0, 0, 5]);
    expect(headingAt(c, 1, false, 0, 0)).toBeCloseTo(-Math.PI / 2, 12);
  });

  it('takes a tangent below 1e-9 of the segment’s size for rounding noise, and follows P″', () => {
    // x = 1000u², y = −1e-8·u: at u = 0 the tangent is (0, −1e-8), noise on a 1000-px segment;
    // the curve leaves along +x.
    const c = segs([0, 1000, 0, 0, 0, 0, -1e-8, 0]);
    expect(headingAt(c, 1, false, 0, 0)).toBe(0);
    // the same tangent on a segment of that size is a real direction
    const small = segs([0, 0, 0, 0, 0, 0, -1e-8, 0]);
    expect(headingAt(small, 1, false, 0, 0)).toBeCloseTo(-Math.PI / 2, 12);
  });
});
