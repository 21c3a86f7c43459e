// The timing model's part of npm run bench: createTiming on a 100 000-point path for each profile,
// and distanceAt queries per second, random and sequential (the car's frame-by-frame pattern).
import { createTiming } from '../src/motion/createTiming.js';
import { time } from './time.mjs';

/**
 * @param {import('../src/spline/createPath.js').Path} path a long path (the random walk)
 * @param {number} n its number of points
 */
export function benchTiming(path, n) {
  const profiles = [
    { kind: 'constant', speed: 200 },
    { kind: 'eased', duration: 60, easing: 'ease-in-out' },
    { kind: 'keys', speeds: Float64Array.from({ length: n }, (_, i) => 100 + (i % 7) * 40) },
    { kind: 'limits', maxSpeed: 300, maxLateral: 900, maxAccel: 400, maxDecel: 600 },
  ];
  console.log(`\ncreateTiming on a ${n}-point path (${path.length.toFixed(0)} px), median; distanceAt queries per second:`);
  for (const profile of profiles) {
    const buildMs = time(() => createTiming(path, profile)) * 1000;
    const timing = createTiming(path, profile);
    const queries = 200000;
    const random = Float64Array.from({ length: queries }, (_, i) => (((i * 7919) % queries) / queries) * timing.duration);
    const sequential = Float64Array.from({ length: queries }, (_, i) => (i / queries) * timing.duration);
    let sink = 0;
    const rate = (/** @type {Float64Array} */ ts) =>
      queries /
      time(() => {
        for (let i = 0; i < queries; i++) sink += timing.distanceAt(ts[i]);
      }) /
      1e6;
    const r = rate(random);
    const s = rate(sequential);
    if (Number.isNaN(sink)) throw new Error('NaN distance');
    console.log(
      `  ${profile.kind.padEnd(8)} build ${buildMs.toFixed(2).padStart(8)} ms | distanceAt random ${r.toFixed(1).padStart(6)} M/s, sequential ${s.toFixed(1).padStart(6)} M/s`,
    );
  }
}
