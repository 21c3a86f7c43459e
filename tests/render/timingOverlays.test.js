import { describe, expect, it } from 'vitest';
import { createTiming } from '../../src/motion/createTiming.js';
import { drawKnotSpeeds } from '../../src/render/drawKnotSpeeds.js';
import { drawSpeedColours, speedColour } from '../../src/render/drawSpeedColours.js';
import { speedPieces } from '../../src/motion/speedPieces.js';
import { MAX_TICKS, timeTicks } from '../../src/motion/timeTicks.js';
import { THEME } from '../../src/render/theme.js';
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
    const ticks = timeTicks(line, timing, 0.5);
    expect([...ticks.second]).toEqual([0, 0, 1, 0, 2, 0]);
    drawTimeTicks(/** @type {any} */ (ctx), ticks, IDENTITY_LENS, (n) => `${n} s`);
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
    const timing = createTiming(line, { kind: 'eased', duration: 2, easing: 'ease-in-out' });
    const { x } = timeTicks(line, timing, 0.1);
    expect(x).toHaveLength(21);
    expect(x[1] - x[0]).toBeLessThan((x[11] - x[10]) / 4);
  });

  it('widens Δt through steps that divide a second, so whole seconds stay ticks and are labelled right', () => {
    for (const [speed, step] of [
      [1000 / 250, 0.05], // a 250 s pass: 5 000 ticks of 0.05 s are too many
      [1000 / 500, 0.1],
      [1, 0.05],
    ]) {
      const timing = createTiming(line, { kind: 'constant', speed });
      const ticks = timeTicks(line, timing, step);
      expect(ticks.x.length).toBeLessThanOrEqual(MAX_TICKS + 1);
      expect(Number.isInteger(1 / ticks.dt) || Number.isInteger(ticks.dt)).toBe(true);
      // each labelled tick is where the car is at that whole second
      for (let k = 0; k < ticks.x.length; k++) {
        if (ticks.second[k] > 0) expect(ticks.x[k]).toBeCloseTo(speed * ticks.second[k], 6);
      }
      expect([...ticks.second].filter((s) => s > 0).length).toBe(Math.floor(timing.duration));
    }
    const point = createPath([{ x: 1, y: 1 }]);
    expect(timeTicks(point, createTiming(point, { kind: 'constant', speed: 100 }), 0.1).x).toHaveLength(0);
  });
});

describe('the path coloured by speed', () => {
  it('runs from dark (slow) to light green (fast) along the legend’s stops', () => {
    expect(speedColour(0)).toBe('rgb(68, 1, 84)');
    expect(speedColour(1)).toBe('rgb(160, 218, 57)');
    expect(speedColour(2)).toBe(speedColour(1));
    expect(speedColour(NaN)).toBe(speedColour(0));
  });

  it('colours each piece by the timing’s speed there, one stroke a band, with a legend up to the fastest', () => {
    const ctx = fakeContext();
    const timing = createTiming(line, { kind: 'keys', speeds: [100, 500] });
    const pieces = speedPieces(line, timing);
    expect(pieces.top).toBeCloseTo(timing.speedAt(line.length * (399.5 / 400)), 9);
    // faster all the way along
    for (let i = 1; i < pieces.fraction.length; i++) expect(pieces.fraction[i]).toBeGreaterThan(pieces.fraction[i - 1]);
    expect(pieces.fraction[0]).toBeCloseTo(timing.speedAt(line.length / 800) / pieces.top, 9);
    drawSpeedColours(/** @type {any} */ (ctx), pieces, IDENTITY_LENS, { label: 'speed (px/s)' });
    const strokes = named(ctx.calls, 'stroke');
    const bands = THEME.speedLegend.bands;
    // 100 → 500 px/s covers the bands from 0.2 of the fastest up: each drawn once
    expect(strokes.length).toBeGreaterThan(bands / 2);
    expect(strokes.length).toBeLessThanOrEqual(bands);
    expect(named(ctx.calls, 'moveTo')).toHaveLength(400);
    expect(named(ctx.calls, 'fillText').map((c) => c[1])).toEqual(['speed (px/s)', '0', String(Math.round(pieces.top))]);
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
