import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTiming } from '../../src/motion/createTiming.js';
import { stretchTime } from '../../src/motion/keysTiming.js';
import { parseEasing } from '../../src/motion/easing.js';
import { createPath } from '../../src/spline/createPath.js';
import { ROAD } from '../spline/helpers.js';

const road = createPath(ROAD);
const loop = createPath(ROAD.slice(0, 5), { closed: true });

/** distanceAt(timeAt(d)) = d, and distanceAt never goes back. */
function expectConsistent(timing, length) {
  for (let i = 0; i <= 200; i++) {
    const d = (length * i) / 200;
    expect(Math.abs(timing.distanceAt(timing.timeAt(d)) - d)).toBeLessThan(1e-6 * length);
  }
  let last = -Infinity;
  for (let i = 0; i <= 500; i++) {
    const d = timing.distanceAt((timing.duration * i) / 500);
    expect(d).toBeGreaterThanOrEqual(last - 1e-9);
    last = d;
  }
  expect(timing.distanceAt(0)).toBe(0);
  expect(timing.distanceAt(timing.duration)).toBeCloseTo(length, 6);
}

describe('constant', () => {
  it('is today’s car: duration = length / speed', () => {
    const t = createTiming(road, { kind: 'constant', speed: 200 });
    expect(t.duration).toBe(road.length / 200);
    expect(t.distanceAt(1.5)).toBe(300);
    expect(t.timeAt(300)).toBe(1.5);
    expect(t.speedAt(123)).toBe(200);
    expectConsistent(t, road.length);
  });
});

describe('eased', () => {
  it('puts the car at length · easing(t / duration)', () => {
    const t = createTiming(road, { kind: 'eased', duration: 4, easing: 'ease-in-out' });
    const e = parseEasing('ease-in-out');
    expect(t.duration).toBe(4);
    for (const s of [1, 2, 3]) expect(t.distanceAt(s)).toBeCloseTo(road.length * e.at(s / 4), 9);
    expect(t.distanceAt(2)).toBeCloseTo(road.length / 2, 9);
    expectConsistent(t, road.length);
    // The speed is the slope of the distance in time.
    const d = t.distanceAt(1);
    expect(t.speedAt(d)).toBeCloseTo((t.distanceAt(1 + 1e-5) - t.distanceAt(1 - 1e-5)) / 2e-5, 2);
  });

  it('steps hold the car, then move it on', () => {
    const t = createTiming(road, { kind: 'eased', duration: 2, easing: 'steps(4)' });
    expect(t.distanceAt(0.4)).toBe(0);
    expect(t.distanceAt(0.6)).toBeCloseTo(road.length / 4, 9);
    expect(t.timeAt(road.length / 4)).toBeCloseTo(0.5, 9);
  });

  it('an overshooting easing takes the distance past the end, and timeAt finds its first crossing', () => {
    const t = createTiming(road, { kind: 'eased', duration: 1, easing: 'cubic-bezier(0.3, 1.8, 0.6, 1)' });
    const most = Math.max(...Array.from({ length: 101 }, (_, i) => t.distanceAt(i / 100)));
    expect(most).toBeGreaterThan(road.length);
    const first = t.timeAt(road.length);
    expect(t.distanceAt(first)).toBeGreaterThanOrEqual(road.length - 1e-6);
    expect(t.distanceAt(first - 1e-3)).toBeLessThan(road.length);
  });
});

describe('keys', () => {
  const speeds = [100, 300, 50, 200, 400, 80, 150];
  const t = createTiming(road, { kind: 'keys', speeds });
  const knots = ROAD.map((_, i) => (i < ROAD.length - 1 ? road.distanceAt(i, 0) : road.length));

  it('the lap takes the closed form: Σ Δ·ln(b/a)/(b − a), within 1e-9', () => {
    let closedForm = 0;
    for (let i = 0; i + 1 < knots.length; i++) {
      const [a, b, delta] = [speeds[i], speeds[i + 1], knots[i + 1] - knots[i]];
      closedForm += (delta * Math.log(b / a)) / (b - a);
    }
    expect(Math.abs(t.duration - closedForm) / closedForm).toBeLessThan(1e-9);
  });

  it('goes through every knot at its speed, linearly in distance between them', () => {
    knots.forEach((d, i) => expect(t.speedAt(d)).toBeCloseTo(speeds[i], 9));
    const mid = (knots[1] + knots[2]) / 2;
    expect(t.speedAt(mid)).toBeCloseTo((speeds[1] + speeds[2]) / 2, 9);
    expectConsistent(t, road.length);
  });

  it('its time is ∫ ds / v: a dense midpoint sum agrees', () => {
    let sum = 0;
    const n = 200000;
    for (let i = 0; i < n; i++) sum += road.length / n / t.speedAt(((i + 0.5) * road.length) / n);
    expect(Math.abs(sum - t.duration) / t.duration).toBeLessThan(1e-6);
  });

  it('stays exact with very unequal speeds (a speed near 0), where atanh of a rounded ratio would not', () => {
    const path = createPath(ROAD.slice(0, 3));
    for (const speeds of [
      [1e-17, 100, 100],
      [1e-10, 100, 1e-10],
    ]) {
      const k = createTiming(path, { kind: 'keys', speeds });
      let closedForm = 0;
      for (let i = 0; i < 2; i++) {
        const delta = (i < 1 ? path.distanceAt(1, 0) : path.length) - (i < 1 ? 0 : path.distanceAt(1, 0));
        const [a, b] = [speeds[i], speeds[i + 1]];
        closedForm += a === b ? delta / a : (delta * Math.log(b / a)) / (b - a);
      }
      expect(Number.isFinite(k.duration)).toBe(true);
      expect(Math.abs(k.duration - closedForm) / closedForm).toBeLessThan(1e-9);
      expect(Math.abs(k.timeAt(path.length) - k.duration) / k.duration).toBeLessThan(1e-9);
    }
  });

  it('stays exact as neighbouring speeds become equal', () => {
    expect(stretchTime(100, 50, 50)).toBe(2);
    // Δ·ln(b/a)/(b − a) with b = a(1 + ε) is (Δ/a)(1 − ε/2 + …): 2(1 − 5e-13).
    expect(Math.abs(stretchTime(100, 50, 50 * (1 + 1e-12)) - 2 * (1 - 5e-13))).toBeLessThan(1e-15);
    expect(stretchTime(0, 10, 20)).toBe(0);
  });

  it('a closed path’s last stretch runs back to the first speed', () => {
    const k = createTiming(loop, { kind: 'keys', speeds: [100, 200, 300, 400, 500] });
    expect(k.speedAt(loop.length)).toBeCloseTo(100, 9);
    expect(k.speedAt(loop.length - 1e-9)).toBeCloseTo(100, 3);
    expectConsistent(k, loop.length);
  });
});

describe('limits', () => {
  const limits = { kind: 'limits', maxSpeed: 150, maxLateral: 300, maxAccel: 250, maxDecel: 400 };

  /** The speed bound, accelerations, and the rest at the ends, checked on a dense grid. */
  function expectWithinLimits(path, timing, { maxSpeed, maxLateral, maxAccel, maxDecel }) {
    const n = 4000;
    const h = path.length / n;
    for (let i = 0; i <= n; i++) {
      const d = i * h;
      const v = timing.speedAt(d);
      expect(v).toBeLessThanOrEqual(maxSpeed * 1.001);
      const k = Math.abs(path.curvatureAt(d));
      expect(v * v * k).toBeLessThanOrEqual(maxLateral * 1.001 + 1e-9);
      if (i < n) {
        // dv/dt = (v₁² − v₀²) / (2h) over the step.
        const w = timing.speedAt(d + h);
        const a = (w * w - v * v) / (2 * h);
        expect(a).toBeLessThanOrEqual(maxAccel * 1.005);
        expect(a).toBeGreaterThanOrEqual(-maxDecel * 1.005);
      }
    }
  }

  it('respects the speed, lateral and acceleration limits, starting and ending at rest', () => {
    const t = createTiming(road, limits);
    expect(t.speedAt(0)).toBe(0);
    expect(t.speedAt(road.length)).toBe(0);
    expectWithinLimits(road, t, limits);
    expectConsistent(t, road.length);
    // Somewhere each limit holds: it is the fastest such motion, not a timid one.
    const held = new Set(Array.from({ length: 400 }, (_, i) => t.limitAt((road.length * i) / 399)));
    expect([...held].sort()).toEqual(['accel', 'decel', 'lateral', 'speed']);
  });

  it('its duration agrees with a dense reference profile within 1e-4', () => {
    const t = createTiming(road, limits);
    // A reference on 400 000 equal arc-length steps, with the same three constraints.
    const n = 400000;
    const h = road.length / n;
    const v = new Float64Array(n + 1);
    for (let i = 0; i <= n; i++)
      v[i] = Math.min(limits.maxSpeed, Math.sqrt(limits.maxLateral / Math.abs(road.curvatureAt(i * h))));
    v[0] = v[n] = 0;
    for (let i = 0; i < n; i++) v[i + 1] = Math.min(v[i + 1], Math.sqrt(v[i] ** 2 + 2 * limits.maxAccel * h));
    for (let i = n; i > 0; i--) v[i - 1] = Math.min(v[i - 1], Math.sqrt(v[i] ** 2 + 2 * limits.maxDecel * h));
    let reference = 0;
    for (let i = 0; i < n; i++) reference += (2 * h) / (v[i] + v[i + 1]);
    expect(Math.abs(t.duration - reference) / reference).toBeLessThan(1e-4);
  });

  it('stops at a corner: a knot with a zero tangent (τ = 1) where the path turns at once', () => {
    const steps = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 100 },
      { x: 200, y: 100 },
    ];
    const round = createTiming(createPath(steps, { tension: 0.5 }), limits);
    const sharp = createPath(steps, { tension: 1 });
    const t = createTiming(sharp, limits);
    for (const k of [1, 2]) {
      expect(round.speedAt(createPath(steps, { tension: 0.5 }).distanceAt(k, 0))).toBeGreaterThan(10);
      expect(t.speedAt(sharp.distanceAt(k, 0))).toBe(0);
      expect(t.limitAt(sharp.distanceAt(k, 0))).toBe('lateral');
    }
    // Each straight is driven from rest to rest: accelerate, perhaps cruise, brake.
    expect(t.duration).toBeGreaterThan(round.duration);
    expectWithinLimits(sharp, t, limits);
    expectConsistent(t, sharp.length);
    // Collinear points at τ = 1 make no corner: the car goes straight through.
    const line = createPath(
      [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 300, y: 0 },
      ],
      { tension: 1 },
    );
    expect(createTiming(line, limits).speedAt(100)).toBeGreaterThan(10);
    // A closed square at τ = 1 stops at every corner, the first knot (the lap's ends) included.
    const square = createPath(steps.slice(0, 3).concat([{ x: 0, y: 100 }]), { tension: 1, closed: true });
    const sq = createTiming(square, limits);
    expect(sq.speedAt(0)).toBe(0);
    expect(sq.speedAt(square.length)).toBe(0);
    for (const k of [1, 2, 3]) expect(sq.speedAt(square.distanceAt(k, 0))).toBe(0);
  });

  it('stays within 1e-4 of the continuum on a path of many segments (a 100-point wiggle)', () => {
    const wiggle = createPath(Array.from({ length: 100 }, (_, i) => ({ x: i * 40, y: 60 * Math.sin(i * 1.3) })));
    /** A reference profile on n equal arc-length steps: it is first order in the step (it sees
     * the bound only at its samples), so two of them are extrapolated (Richardson). */
    const reference = (n) => {
      const h = wiggle.length / n;
      const v = new Float64Array(n + 1);
      for (let i = 0; i <= n; i++)
        v[i] = Math.min(limits.maxSpeed, Math.sqrt(limits.maxLateral / Math.abs(wiggle.curvatureAt(i * h))));
      v[0] = v[n] = 0;
      for (let i = 0; i < n; i++) v[i + 1] = Math.min(v[i + 1], Math.sqrt(v[i] ** 2 + 2 * limits.maxAccel * h));
      for (let i = n; i > 0; i--) v[i - 1] = Math.min(v[i - 1], Math.sqrt(v[i] ** 2 + 2 * limits.maxDecel * h));
      let total = 0;
      for (let i = 0; i < n; i++) total += (2 * h) / (v[i] + v[i + 1]);
      return total;
    };
    const continuum = 2 * reference(600000) - reference(300000);
    const t = createTiming(wiggle, limits);
    expect(Math.abs(t.duration - continuum) / continuum).toBeLessThan(1e-4);
    expectWithinLimits(wiggle, t, limits);
  }, 60000);

  it('on a closed path it is periodic: the same speed where the lap ends and begins', () => {
    const t = createTiming(loop, limits);
    expect(t.speedAt(0)).toBeGreaterThan(0);
    expect(t.speedAt(loop.length)).toBeCloseTo(t.speedAt(0), 9);
    expectWithinLimits(loop, t, limits);
    expectConsistent(t, loop.length);
  });

  it('holds at hairpins that fast-check found: a 180° turn at a knot, and a near-cusp', () => {
    for (const [points, closed] of [
      [
        [
          { x: 34, y: 6 },
          { x: 289, y: 0 },
          { x: 0, y: 6 },
        ],
        true,
      ],
      [
        [
          { x: 0, y: 200 },
          { x: 0, y: 0 },
          { x: 1, y: 0 },
        ],
        true,
      ],
    ]) {
      const path = createPath(points, { closed });
      expectWithinLimits(path, createTiming(path, limits), limits);
    }
  });

  it('never exceeds a limit on random paths', () => {
    const coord = fc.integer({ min: 0, max: 800 });
    fc.assert(
      fc.property(fc.array(fc.record({ x: coord, y: coord }), { minLength: 3, maxLength: 8 }), fc.boolean(), (points, closed) => {
        const path = createPath(points, { closed });
        if (!(path.length > 1)) return;
        const t = createTiming(path, limits);
        expect(Number.isFinite(t.duration)).toBe(true);
        expectWithinLimits(path, t, limits);
      }),
      { numRuns: 15 },
    );
  }, 60000);
});

describe('every profile', () => {
  const profiles = [
    { kind: 'constant', speed: 120 },
    { kind: 'eased', duration: 3, easing: 'ease' },
    { kind: 'keys', speeds: [100, 100] },
    { kind: 'limits', maxSpeed: 100, maxLateral: 100, maxAccel: 100, maxDecel: 100 },
  ];
  it.each(profiles)('a path of no length: duration 0, the car stays put, never NaN ($kind)', (profile) => {
    const path = createPath([
      { x: 5, y: 5 },
      { x: 5, y: 5 },
    ]);
    const t = createTiming(path, profile);
    expect(t.duration).toBe(0);
    for (const v of [t.distanceAt(0), t.distanceAt(1), t.timeAt(0), t.speedAt(0)]) expect(Number.isNaN(v)).toBe(false);
    expect(t.distanceAt(1)).toBe(0);
    expect(t.velocityAt(0)).toBe(0);
  });

  it.each([...profiles.filter((p) => p.kind !== 'keys'), { kind: 'keys', speeds: [80, 300, 40, 200, 120, 60, 250] }])(
    'velocityAt(t) is the rate of distanceAt at t, and 0 outside the pass ($kind)',
    (profile) => {
      const t = createTiming(road, profile);
      const h = 1e-5 * t.duration;
      for (let i = 1; i < 40; i++) {
        const at = (t.duration * i) / 40;
        const rate = (t.distanceAt(at + h) - t.distanceAt(at - h)) / (2 * h);
        expect(Math.abs(t.velocityAt(at) - rate)).toBeLessThan(1e-3 * Math.max(1, Math.abs(rate)));
      }
      expect(t.velocityAt(-1)).toBe(0);
      expect(t.velocityAt(t.duration + 1)).toBe(0);
    },
  );

  it.each([
    [{ kind: 'warp' }, TypeError, 'timing kind must be one of constant, eased, keys, limits, got warp'],
    [null, TypeError, 'timing must be an object, got null'],
    [{ kind: 'constant', speed: 0 }, RangeError, 'speed must be > 0, got 0'],
    [{ kind: 'constant', speed: '5' }, TypeError, 'speed must be a finite number, got 5'],
    [{ kind: 'eased', duration: -1, easing: 'ease' }, RangeError, 'duration must be > 0, got -1'],
    [
      { kind: 'eased', duration: 2, easing: 'cubic-bezier(2, 0, 1, 1)' },
      RangeError,
      'easing: cubic-bezier x1 must be in [0, 1], got 2',
    ],
    [{ kind: 'keys', speeds: [1, 2, 3, 4, 0, 1, 1] }, RangeError, 'speeds[4] must be > 0, got 0'],
    [{ kind: 'keys', speeds: [1, 2] }, RangeError, 'speeds must have one speed per control point (7), got 2'],
    [{ kind: 'keys', speeds: 5 }, TypeError, 'speeds must be a list of numbers, got 5'],
    [
      { kind: 'limits', maxSpeed: 1, maxLateral: 1, maxAccel: NaN, maxDecel: 1 },
      TypeError,
      'maxAccel must be a finite number, got NaN',
    ],
    [{ kind: 'limits', maxSpeed: 1, maxLateral: 1, maxAccel: 1 }, TypeError, 'maxDecel must be a finite number, got undefined'],
  ])('refuses %j, naming the field and value', (profile, kind, message) => {
    expect(() => createTiming(road, /** @type {any} */ (profile))).toThrow(kind);
    expect(() => createTiming(road, /** @type {any} */ (profile))).toThrow(message);
  });
});
