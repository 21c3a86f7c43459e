import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { snapAlign, snapAngle, snapPoint, snapToGrid } from '../../src/view/snap.js';

const coord = fc.double({ min: -1e4, max: 1e4, noNaN: true });
const pointArb = fc.record({ x: coord, y: coord });
const stepArb = fc.constantFrom(0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500);
const reachArb = fc.double({ min: -5, max: 200, noNaN: true });
const othersArb = fc.array(pointArb, { maxLength: 12 });

/** @param {{ x: number, y: number }} p */
function finite(p) {
  return Number.isFinite(p.x) && Number.isFinite(p.y);
}

describe('snapToGrid', () => {
  it.each([
    [{ x: 12, y: 27 }, 10, { x: 10, y: 30 }],
    [{ x: -12, y: 0.24 }, 0.5, { x: -12, y: 0 }],
    [{ x: 0.26, y: -0.74 }, 0.5, { x: 0.5, y: -0.5 }],
    [{ x: 249, y: 251 }, 500, { x: 0, y: 500 }],
  ])('%o on a %s grid is %o', (p, step, snapped) => {
    expect(snapToGrid(p, step)).toEqual(snapped);
  });

  it('never gives -0, and leaves p alone for a step that is not a positive number', () => {
    const s = snapToGrid({ x: -0.4, y: -3 }, 10);
    expect(Object.is(s.x, 0)).toBe(true);
    expect(Object.is(s.y, 0)).toBe(true);
    for (const step of [0, -1, NaN, Infinity]) expect(snapToGrid({ x: 3.3, y: -7 }, step)).toEqual({ x: 3.3, y: -7 });
  });

  it('gives a multiple of step within step/2·√2 of p, and a point already on the grid stays', () => {
    fc.assert(
      fc.property(pointArb, stepArb, (p, step) => {
        const s = snapToGrid(p, step);
        for (const v of [s.x, s.y]) {
          expect(v).toBe(Math.round(v / step) * step + 0);
          expect(Number.isInteger(Math.round(v / step))).toBe(true);
        }
        expect(Math.hypot(s.x - p.x, s.y - p.y)).toBeLessThanOrEqual((step / 2) * Math.SQRT2 * (1 + 1e-12));
        expect(Math.abs(s.x - p.x)).toBeLessThanOrEqual(step / 2 + 1e-9);
        expect(snapToGrid(s, step)).toEqual(s);
      }),
    );
  });
});

describe('snapAngle', () => {
  const from = { x: 100, y: 100 };
  it.each([
    [
      { x: 150, y: 103 },
      { x: 100 + Math.hypot(50, 3), y: 100 },
    ], // 3.4° → 0°, right
    [
      { x: 103, y: 150 },
      { x: 100, y: 100 + Math.hypot(3, 50) },
    ], // 86.6° → 90°, down (y points down)
    [
      { x: 60, y: 98 },
      { x: 100 - Math.hypot(40, 2), y: 100 },
    ], // 182.9° → 180°, left
    [
      { x: 99, y: 40 },
      { x: 100, y: 100 - Math.hypot(1, 60) },
    ], // -89° → -90°, up
    [
      { x: 140, y: 120 },
      { x: 100 + Math.hypot(40, 20) * Math.cos(Math.PI / 6), y: 100 + Math.hypot(40, 20) / 2 },
    ], // 26.6° → 30°
    [
      { x: 80, y: 60 },
      { x: 100 - Math.hypot(20, 40) / 2, y: 100 - Math.hypot(20, 40) * Math.cos(Math.PI / 6) },
    ], // -116.6° → -120°
  ])('snaps %o to %o: horizontal and vertical exactly', (p, snapped) => {
    const s = snapAngle(p, from);
    expect(s.x).toBeCloseTo(snapped.x, 12);
    expect(s.y).toBeCloseTo(snapped.y, 12);
    // Exact, not 1e-14 off: a horizontal segment keeps its y to the bit.
    if (snapped.y === 100) expect(s.y).toBe(100);
    if (snapped.x === 100) expect(s.x).toBe(100);
  });

  it('gives 45° with |dx| = |dy| exactly, and 30° / 60° as mirror images', () => {
    const d = snapAngle({ x: 10, y: 11 }, { x: 0, y: 0 });
    expect(d.x).toBe(d.y);
    expect(Math.hypot(d.x, d.y)).toBeCloseTo(Math.hypot(10, 11), 12);
    const a = snapAngle({ x: 8.66, y: 5 }, { x: 0, y: 0 });
    const b = snapAngle({ x: 5, y: 8.66 }, { x: 0, y: 0 });
    expect(a.x).toBe(b.y);
    expect(a.y).toBe(b.x);
    expect(a.y).toBeCloseTo(Math.hypot(8.66, 5) / 2, 12);
  });

  it('honours another step, and returns p when it equals from or the step is unusable', () => {
    const s = snapAngle({ x: 10, y: 6 }, { x: 0, y: 0 }, 45);
    expect(s.x).toBe(s.y);
    expect(s.x).toBeCloseTo(Math.hypot(10, 6) * Math.SQRT1_2, 12);
    expect(snapAngle({ x: 10, y: 4 }, { x: 0, y: 0 }, 90)).toEqual({ x: Math.hypot(10, 4), y: 0 });
    expect(snapAngle({ x: 5, y: 5 }, { x: 5, y: 5 })).toEqual({ x: 5, y: 5 });
    for (const step of [0, -15, NaN, Infinity]) expect(snapAngle({ x: 3, y: 1 }, { x: 0, y: 0 }, step)).toEqual({ x: 3, y: 1 });
  });

  it('keeps the distance from `from`, lands on a multiple of 15°, the nearest one, and never NaN', () => {
    fc.assert(
      fc.property(pointArb, pointArb, (p, from) => {
        const s = snapAngle(p, from);
        expect(finite(s)).toBe(true);
        const r = Math.hypot(p.x - from.x, p.y - from.y);
        if (r < 1e-3) return;
        const scale = 1 + Math.abs(from.x) + Math.abs(from.y) + r;
        expect(Math.abs(Math.hypot(s.x - from.x, s.y - from.y) - r)).toBeLessThan(1e-12 * scale);
        const deg = (Math.atan2(s.y - from.y, s.x - from.x) * 180) / Math.PI;
        const slack = (1e-9 * scale) / r;
        expect(Math.abs(deg / 15 - Math.round(deg / 15))).toBeLessThan(slack);
        // The nearest multiple: never more than 7.5° from the raw direction.
        const raw = (Math.atan2(p.y - from.y, p.x - from.x) * 180) / Math.PI;
        const turn = Math.abs(((deg - raw + 540) % 360) - 180);
        expect(turn).toBeLessThanOrEqual(7.5 + slack);
      }),
      { numRuns: 1000 },
    );
  });
});

describe('snapAlign', () => {
  it('lines up x and y with the nearest points in reach, and draws a guide from each to the result', () => {
    const others = [
      { x: 40, y: 300 },
      { x: 103, y: 10 },
      { x: 98, y: 52 },
    ];
    const a = snapAlign({ x: 100, y: 50 }, others, 5);
    expect(a.x).toBe(98); // 98 is 2 away, 103 is 3
    expect(a.y).toBe(52);
    expect(a.guides).toEqual([
      { axis: 'x', value: 98, from: { x: 98, y: 52 }, to: { x: 98, y: 52 } },
      { axis: 'y', value: 52, from: { x: 98, y: 52 }, to: { x: 98, y: 52 } },
    ]);
    const b = snapAlign({ x: 42, y: 20 }, others, 5);
    expect(b).toEqual({ x: 40, y: 20, guides: [{ axis: 'x', value: 40, from: { x: 40, y: 300 }, to: { x: 40, y: 20 } }] });
  });

  it('breaks a tie by the lower index, includes the edge of reach, and does nothing for reach ≤ 0', () => {
    const p = { x: 10, y: 0 };
    expect(
      snapAlign(
        p,
        [
          { x: 8, y: 99 },
          { x: 12, y: 99 },
        ],
        5,
      ).x,
    ).toBe(8);
    expect(
      snapAlign(
        p,
        [
          { x: 12, y: 99 },
          { x: 8, y: 99 },
        ],
        5,
      ).x,
    ).toBe(12);
    expect(snapAlign(p, [{ x: 15, y: 99 }], 5).x).toBe(15);
    expect(snapAlign(p, [{ x: 15.001, y: 99 }], 5).x).toBe(10);
    for (const reach of [0, -1, NaN]) expect(snapAlign(p, [{ x: 10, y: 0 }], reach)).toEqual({ x: 10, y: 0, guides: [] });
    expect(snapAlign(p, [], 5)).toEqual({ x: 10, y: 0, guides: [] });
    // A point with a NaN coordinate is never aligned with (its guide would hold NaN).
    expect(snapAlign(p, [{ x: 10, y: NaN }], 5)).toEqual({ x: 10, y: 0, guides: [] });
  });

  it('moves a coordinate by at most reach, onto the nearest other, with one consistent guide per axis', () => {
    fc.assert(
      fc.property(pointArb, othersArb, reachArb, (p, others, reach) => {
        const a = snapAlign(p, others, reach);
        expect(finite(a)).toBe(true);
        for (const axis of /** @type {const} */ (['x', 'y'])) {
          const moved = a[axis] - p[axis];
          const guide = a.guides.find((g) => g.axis === axis);
          const inReach = others.filter((o) => Math.abs(o[axis] - p[axis]) <= reach);
          if (reach <= 0 || inReach.length === 0) {
            expect(moved).toBe(0);
            expect(guide).toBeUndefined();
            continue;
          }
          expect(Math.abs(moved)).toBeLessThanOrEqual(reach);
          const best = Math.min(...inReach.map((o) => Math.abs(o[axis] - p[axis])));
          expect(Math.abs(a[axis] - p[axis])).toBe(best);
          if (!guide) throw new Error('no guide');
          expect(guide.value).toBe(a[axis]);
          expect(guide.from[axis]).toBe(a[axis]);
          expect(guide.to).toEqual({ x: a.x, y: a.y });
          expect(others).toContainEqual(guide.from);
        }
      }),
      { numRuns: 500 },
    );
  });
});

describe('snapPoint', () => {
  const base = { grid: 10, from: null, others: [], reach: 4 };

  it('snaps to the grid alone when nothing is near', () => {
    expect(snapPoint({ x: 12, y: 27 }, base)).toEqual({ x: 10, y: 30, guides: [], kind: 'grid' });
  });

  it('lets alignment beat the grid on each axis separately', () => {
    const others = [{ x: 13, y: 100 }];
    // x: the point at 13 (1.5 away) beats the grid line at 10; y: nothing in reach, grid → 50.
    expect(snapPoint({ x: 11.5, y: 47 }, { ...base, others })).toEqual({
      x: 13,
      y: 50,
      guides: [{ axis: 'x', value: 13, from: { x: 13, y: 100 }, to: { x: 13, y: 50 } }],
      kind: 'grid+align',
    });
    const both = snapPoint({ x: 11.5, y: 98 }, { ...base, others });
    expect(both).toMatchObject({ x: 13, y: 100, kind: 'align' });
    expect(both.guides.map((g) => g.axis)).toEqual(['x', 'y']);
    expect(snapPoint({ x: 11.5, y: 47 }, { ...base, grid: null, others })).toMatchObject({ x: 13, y: 47, kind: 'align' });
  });

  it('leaves p alone when no snap is on, or reach ≤ 0 and no grid', () => {
    expect(snapPoint({ x: 11.5, y: 47 }, { ...base, grid: null })).toEqual({ x: 11.5, y: 47, guides: [], kind: 'none' });
    const others = [{ x: 12, y: 47 }];
    expect(snapPoint({ x: 11.5, y: 47 }, { ...base, grid: null, others, reach: 0 })).toMatchObject({ kind: 'none' });
    expect(snapPoint({ x: 11.5, y: 47 }, { ...base, grid: 0, others, reach: -1 })).toMatchObject({ x: 11.5, kind: 'none' });
  });

  it('uses the angle alone when a previous point is given and a round direction is within reach', () => {
    const from = { x: 0, y: 0 };
    const others = [{ x: 49, y: 3 }];
    const s = snapPoint({ x: 50, y: 2 }, { ...base, from, others, reach: 5 });
    const ray = { axis: 'angle', value: 0, from, to: { x: Math.hypot(50, 2), y: 0 } };
    expect(s).toEqual({ x: Math.hypot(50, 2), y: 0, guides: [ray], kind: 'angle' });
    expect(snapPoint({ x: 10, y: 4 }, { ...base, from, angleStep: 90, reach: 5 })).toMatchObject({ x: Math.hypot(10, 4), y: 0 });
    expect(snapPoint({ x: -3, y: 100 }, { ...base, from, reach: 5 }).guides[0].value).toBe(90);
  });

  it('does not capture far from every round direction: alignment and the grid apply there', () => {
    const from = { x: 0, y: 0 };
    // 7.5° off 0° at 200 units: 26 units from the ray, beyond a reach of 5.
    const p = { x: 198.3, y: 26.1 };
    expect(snapPoint(p, { ...base, from, grid: null, reach: 5 })).toEqual({ x: 198.3, y: 26.1, guides: [], kind: 'none' });
    expect(snapPoint(p, { ...base, from, grid: 10, reach: 5 })).toMatchObject({ x: 200, y: 30, kind: 'grid' });
    const others = [{ x: 197, y: 400 }];
    expect(snapPoint(p, { ...base, from, grid: null, others, reach: 5 })).toMatchObject({ x: 197, y: 26.1, kind: 'align' });
    // On the previous point there is no direction: nothing captures either.
    expect(snapPoint({ x: 0, y: 0 }, { ...base, from, grid: null })).toEqual({ x: 0, y: 0, guides: [], kind: 'none' });
  });

  it('never gives NaN, and the kind tells the truth about where each coordinate came from', () => {
    const contextArb = fc.record({
      grid: fc.option(stepArb, { nil: null }),
      from: fc.option(pointArb, { nil: null }),
      others: othersArb,
      reach: reachArb,
    });
    fc.assert(
      fc.property(pointArb, contextArb, (p, context) => {
        const s = snapPoint(p, context);
        expect(finite(s)).toBe(true);
        for (const g of s.guides) expect(finite(g.from) && finite(g.to) && Number.isFinite(g.value)).toBe(true);
        if (s.kind === 'angle') {
          // Only from a previous point, onto a ray within reach, with that ray as the guide.
          const from = /** @type {{x: number, y: number}} */ (context.from);
          expect(from).not.toBeNull();
          expect(Math.hypot(s.x - p.x, s.y - p.y)).toBeLessThanOrEqual(context.reach * (1 + 1e-12));
          expect(s.guides).toEqual([{ axis: 'angle', value: expect.any(Number), from, to: { x: s.x, y: s.y } }]);
          // The ray's angle is a multiple of the step and is the direction the point went.
          const deg = s.guides[0].value;
          expect(Math.abs(deg / 15 - Math.round(deg / 15))).toBeLessThan(1e-12);
          const r = Math.hypot(s.x - from.x, s.y - from.y);
          expect(Math.abs(s.x - from.x - r * Math.cos((deg * Math.PI) / 180))).toBeLessThanOrEqual(1e-9 * (1 + r));
          expect(Math.abs(s.y - from.y - r * Math.sin((deg * Math.PI) / 180))).toBeLessThanOrEqual(1e-9 * (1 + r));
          return;
        }
        if (context.from) {
          const a = snapAngle(p, context.from);
          const off = Math.hypot(a.x - p.x, a.y - p.y);
          if (!(p.x === context.from.x && p.y === context.from.y))
            expect(off > context.reach || !(context.reach >= 0)).toBe(true);
        }
        const aligned = snapAlign(p, context.others, context.reach);
        const grid = context.grid == null ? p : snapToGrid(p, context.grid);
        for (const axis of /** @type {const} */ (['x', 'y'])) {
          const byPoint = aligned.guides.some((g) => g.axis === axis);
          expect(s[axis]).toBe(byPoint ? aligned[axis] : grid[axis]);
        }
        const axesAligned = aligned.guides.length;
        const expected =
          axesAligned === 0 ? (context.grid ? 'grid' : 'none') : axesAligned === 2 || !context.grid ? 'align' : 'grid+align';
        expect(s.kind).toBe(expected);
        for (const g of s.guides) expect(g.to).toEqual({ x: s.x, y: s.y });
      }),
      { numRuns: 1000 },
    );
  });
});

describe('snapPoint skips the points being dragged', () => {
  it('never aligns with a skipped point, but still with the others', () => {
    const others = [
      { x: 100, y: 0 },
      { x: 50, y: 200 },
    ];
    const p = { x: 101, y: 199 };
    const all = snapPoint(p, { grid: null, from: null, others, reach: 5 });
    expect([all.x, all.y]).toEqual([100, 200]);
    const some = snapPoint(p, { grid: null, from: null, others, reach: 5, skip: new Set([0]) });
    expect([some.x, some.y]).toEqual([101, 200]);
    expect(some.guides.map((g) => g.axis)).toEqual(['y']);
  });
});
