import { describe, expect, it } from 'vitest';
import { createTiming } from '../../src/motion/createTiming.js';
import { progressStops } from '../../src/motion/progressStops.js';
import { createPath } from '../../src/spline/index.js';
import { ROAD } from '../spline/helpers.js';

const road = createPath(ROAD);

/** The largest distance (px) between the timing and the stops' straight pieces, on a fine grid. */
function worst(timing, stops) {
  let most = 0;
  for (let i = 0; i <= 20000; i++) {
    const x = i / 20000;
    let k = 0;
    while (k + 2 < stops.t.length && stops.t[k + 1] <= x) k++;
    const f = (x - stops.t[k]) / (stops.t[k + 1] - stops.t[k]);
    const d = (stops.d[k] + f * (stops.d[k + 1] - stops.d[k])) * road.length;
    most = Math.max(most, Math.abs(d - timing.distanceAt(x * timing.duration)));
  }
  return most;
}

describe('progressStops', () => {
  it.each([
    ['keys', { kind: 'keys', speeds: ROAD.map((_, i) => 80 + 90 * (i % 3)) }],
    ['limits', { kind: 'limits', maxSpeed: 300, maxLateral: 700, maxAccel: 250, maxDecel: 500 }],
  ])('keeps %s within its tolerance with few stops, from (0, 0) to (1, 1)', (_, profile) => {
    const timing = createTiming(road, profile);
    for (const tolerance of [0.5, 0.1]) {
      const stops = progressStops(timing, road.length, tolerance);
      expect([stops.t[0], stops.d[0], stops.t.at(-1), stops.d.at(-1)]).toEqual([0, 0, 1, 1]);
      for (let i = 1; i < stops.t.length; i++) expect(stops.t[i]).toBeGreaterThan(stops.t[i - 1]);
      expect(worst(timing, stops)).toBeLessThanOrEqual(tolerance);
      expect(stops.t.length).toBeLessThan(400);
    }
  });

  it('needs only its 9 starting stops for a constant speed', () => {
    const stops = progressStops(createTiming(road, { kind: 'constant', speed: 100 }), road.length);
    expect(stops.t).toHaveLength(9);
  });
});
