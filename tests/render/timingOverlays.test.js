import { describe, expect, it } from 'vitest';
import { createTiming } from '../../src/motion/createTiming.js';
import { drawKnotSpeeds } from '../../src/render/drawKnotSpeeds.js';
import { drawSpeedColours, speedColour } from '../../src/render/drawSpeedColours.js';
import { drawTimeTicks } from '../../src/render/drawTimeTicks.js';
import { IDENTITY_LENS } from '../../src/render/lens.js';
import { createPath } from '../../src/spline/index.js';
import { fakeContext, named } from './fakeContext.js';

const line = createPath([
  { x: 0, y: 100 },
  { x: 1000, y: 100 },
]);

describe('equal-time ticks', () => {
  it('puts a tick across the path where the car is every Δt, a longer one each second, labelled', () => {
    const ctx = fakeContext();
    const timing = createTiming(line, { kind: 'constant', speed: 400 }); // 2.5 s
    drawTimeTicks(/** @type {any} */ (ctx), line, timing, 0.5, IDENTITY_LENS, (n) => `${n} s`);
    const moves = named(ctx.calls, 'moveTo');
    expect(moves).toHaveLength(6); // 0, 0.5, … 2.5 s
    // across the path (it runs along x): each tick is vertical, at 200 px a tick
    expect(moves.map((m) => Math.round(/** @type {number} */ (m[1])))).toEqual([0, 200, 400, 600, 800, 1000]);
    const lines = named(ctx.calls, 'lineTo');
    const half = (i) => Math.abs(/** @type {number} */ (lines[i][2]) - 100);
    expect(half(2)).toBeGreaterThan(half(1)); // t = 1 s is a whole second
    expect(named(ctx.calls, 'fillText').map((c) => c[1])).toEqual(['1 s', '2 s']);
  });

  it('bunches where the car is slow: eased ticks are closer at the ends than in the middle', () => {
    const ctx = fakeContext();
    const timing = createTiming(line, { kind: 'eased', duration: 2, easing: 'ease-in-out' });
    drawTimeTicks(/** @type {any} */ (ctx), line, timing, 0.1, IDENTITY_LENS, String);
    const xs = named(ctx.calls, 'moveTo').map((m) => /** @type {number} */ (m[1]));
    expect(xs).toHaveLength(21);
    expect(xs[1] - xs[0]).toBeLessThan((xs[11] - xs[10]) / 4);
  });

  it('widens Δt rather than draw a solid band, and draws nothing without a duration', () => {
    const ctx = fakeContext();
    const slow = createTiming(line, { kind: 'constant', speed: 1 }); // 1000 s
    drawTimeTicks(/** @type {any} */ (ctx), line, slow, 0.05, IDENTITY_LENS, String);
    expect(named(ctx.calls, 'moveTo').length).toBeLessThanOrEqual(2001);
    const empty = fakeContext();
    const point = createPath([{ x: 1, y: 1 }]);
    drawTimeTicks(
      /** @type {any} */ (empty),
      point,
      createTiming(point, { kind: 'constant', speed: 100 }),
      0.1,
      IDENTITY_LENS,
      String,
    );
    expect(empty.calls).toHaveLength(0);
  });
});

describe('the path coloured by speed', () => {
  it('goes from red (slow) to blue (fast)', () => {
    expect(speedColour(0)).toBe('hsl(0, 80%, 42%)');
    expect(speedColour(1)).toBe('hsl(210, 80%, 42%)');
    expect(speedColour(2)).toBe(speedColour(1));
  });

  it('colours each piece by the timing’s speed there, with a legend up to the fastest', () => {
    const ctx = fakeContext();
    const timing = createTiming(line, { kind: 'keys', speeds: [100, 500] });
    drawSpeedColours(/** @type {any} */ (ctx), line, timing, IDENTITY_LENS, { label: 'speed (px/s)' });
    const strokes = ctx.calls.filter((c) => c[0] === 'set strokeStyle').map((c) => String(c[1]));
    expect(strokes).toHaveLength(400);
    const hue = (s) => Number(/hsl\((\d+)/.exec(s)?.[1]);
    // slow at the start, fast at the end, and faster all the way
    expect(hue(strokes[0])).toBeLessThan(50);
    expect(hue(strokes[399])).toBe(210);
    for (let i = 1; i < strokes.length; i++) expect(hue(strokes[i])).toBeGreaterThanOrEqual(hue(strokes[i - 1]));
    expect(named(ctx.calls, 'fillText').map((c) => c[1])).toEqual([
      'speed (px/s)',
      '0',
      String(Math.round(timing.speedAt(line.length * (399.5 / 400)))),
    ]);
  });
});

describe('the knots’ speeds', () => {
  it('writes each knot’s speed beside it, its own in bold', () => {
    const ctx = fakeContext();
    drawKnotSpeeds(
      /** @type {any} */ (ctx),
      [
        { x: 0, y: 0 },
        { x: 50, y: 0, speed: 340 },
      ],
      200,
      IDENTITY_LENS,
      (v) => `${v} 像素/秒`,
    );
    expect(named(ctx.calls, 'fillText').map((c) => c[1])).toEqual(['200 像素/秒', '340 像素/秒']);
    const fonts = ctx.calls.filter((c) => c[0] === 'set font').map((c) => String(c[1]));
    expect(fonts[0].startsWith('bold')).toBe(false);
    expect(fonts[1].startsWith('bold')).toBe(true);
  });
});
