// npm run bench: sampling throughput of the spline core against other implementations,
// measured in one run and printed as ratios to the Horner ceiling of that same run.
// Every figure is the median of several timed repetitions after a warm-up.
// npm run bench -- --compare <git-ref>: the same core at another commit against this one instead
// (bench/compare.mjs), as ratios.
import os from 'node:os';

import { buildSpline, createPath, naturalCoefficients, resolveOptions, sampleSpline } from '../src/spline/index.js';
import { time } from './time.mjs';
import { benchTiming } from './timing.bench.mjs';
import { benchAccuracy } from './accuracy.mjs';
import { cardinalSplineJs, d3Flattened, hornerCeiling, labPort, threeGetPoints, toVectors } from './competitors.mjs';

if (process.argv.includes('--compare')) {
  await import('./compare.mjs');
  process.exit(0);
}

const TENSION = 0.5;
const SIZES = (process.env.BENCH_SIZES || '10,1000,100000').split(',').map(Number);
const GRAINS = [20, 100];

/** Deterministic pseudo-random points on a 1000 × 1000 area. */
function makePoints(n) {
  let seed = 12345;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  return Array.from({ length: n }, (_, i) => ({ x: (i / n) * 1000 + rnd() * 5, y: rnd() * 1000 }));
}

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
console.log(
  `Cardinal Path Studio benchmark — Node ${process.version}, ${os.cpus().length} × ${cpu}, ${Math.round(os.totalmem() / 2 ** 30)} GiB`,
);
console.log('M samples/s (median), and × the Horner ceiling measured in this run\n');

const rows = [];
for (const n of SIZES) {
  const pts = makePoints(n);
  const pairs = pts.map((p) => [p.x, p.y]);
  const flat = pts.flatMap((p) => [p.x, p.y]);
  const vectors = toVectors(pts);
  for (const grain of GRAINS) {
    const samples = (n - 1) * grain + 1;
    const out = new Float64Array(2 * samples);
    const { coeffs, segments } = buildSpline(pts, { tension: TENSION });
    const rate = (sec) => samples / sec / 1e6;
    const ceiling = rate(time(() => hornerCeiling(coeffs, segments, grain, out)));
    const entries = [
      ['sampleSpline (out)', rate(time(() => sampleSpline(pts, { tension: TENSION, grain }, out)))],
      ['sampleSpline (alloc)', rate(time(() => sampleSpline(pts, { tension: TENSION, grain })))],
      ['cardinal-spline-js', rate(time(() => cardinalSplineJs(flat, TENSION, grain)))],
      ['d3-shape + flatten', rate(time(() => d3Flattened(pts, TENSION, grain, out)))],
      ['three.js getPoints', rate(time(() => threeGetPoints(vectors, TENSION, grain)))],
      ['lab port', rate(time(() => labPort(pairs, grain, TENSION)))],
    ];
    rows.push({ n, grain, ceiling, entries });
    const cells = entries.map(([name, r]) => `${name} ${r.toFixed(1)} (${(r / ceiling).toFixed(2)}×)`);
    console.log(`N=${n} grain=${grain}: ceiling ${ceiling.toFixed(1)} | ${cells.join(' | ')}`);
  }
}

console.log('\nRatios of sampleSpline (out) to the others, same run:');
for (const { n, grain, entries } of rows) {
  const ours = entries[0][1];
  const vs = entries.slice(2).map(([name, r]) => `${(ours / r).toFixed(1)}× ${name}`);
  console.log(`N=${n} grain=${grain}: ${vs.join(', ')}`);
}

// The curve families at grain 20, as ratios to the same run's Horner ceiling: Kochanek–Bartels
// with c and b set (its general code; with c = b = 0 it is the Cardinal's), the B-spline, and
// the natural spline, whose sampling includes its O(n) solve; then that solve alone.
console.log('\nThe families, grain 20 (M samples/s, × the ceiling):');
const FAMILIES = [
  ['cardinal', { tension: TENSION }],
  ['kochanek-bartels', { curve: 'kochanek-bartels', tension: TENSION, continuity: 0.3, bias: -0.2 }],
  ['b-spline', { curve: 'b-spline' }],
  ['natural', { curve: 'natural' }],
];
for (const n of SIZES.filter((size) => size >= 1000)) {
  const pts = makePoints(n);
  const samples = (n - 1) * 20 + 1;
  const out = new Float64Array(2 * samples);
  const { coeffs, segments } = buildSpline(pts, { tension: TENSION });
  const rate = (sec) => samples / sec / 1e6;
  const ceiling = rate(time(() => hornerCeiling(coeffs, segments, 20, out)));
  const cells = FAMILIES.map(([name, options]) => {
    const r = rate(time(() => sampleSpline(pts, { ...options, grain: 20 }, out)));
    return `${name} ${r.toFixed(1)} (${(r / ceiling).toFixed(2)}×)`;
  });
  console.log(`N=${n}: ceiling ${ceiling.toFixed(1)} | ${cells.join(' | ')}`);
}
{
  const n = Math.max(...SIZES);
  const xy = Float64Array.from(makePoints(n).flatMap((p) => [p.x, p.y]));
  const options = resolveOptions({ curve: 'natural' });
  const coeffs = new Float64Array(8 * n);
  const open = time(() => naturalCoefficients(xy, options, coeffs)) * 1e3;
  const closed = time(() => naturalCoefficients(xy, resolveOptions({ curve: 'natural', closed: true }), coeffs)) * 1e3;
  console.log(
    `natural spline, the whole solve and its coefficients at N=${n}: ${open.toFixed(1)} ms open, ${closed.toFixed(1)} ms closed (median)`,
  );
}

// createPath build time and pointAt throughput at the largest size, on two kinds of path:
// a smooth random walk (what a drawn or recorded path looks like) and the uniform random
// points above, where nearly every segment has a cusp or a loop for the quadrature to resolve.
const bigN = Math.max(...SIZES);
const walk = makeWalk(bigN);
for (const [label, pts] of [
  ['random walk', walk],
  ['uniform random', makePoints(bigN)],
]) {
  const buildMs = time(() => createPath(pts)) * 1000;
  const path = createPath(pts);
  const queries = 200000;
  const ds = Float64Array.from({ length: queries }, (_, i) => (((i * 7919) % queries) / queries) * path.length);
  const probe = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  const querySec = time(() => {
    for (let i = 0; i < queries; i++) path.pointAt(ds[i], probe);
  });
  // The car's kind of queries: each a little further on (a 60 Hz car at 200 px/s moves 3.3 px).
  const cursor = path.cursor();
  const steps = Float64Array.from({ length: queries }, (_, i) => (i * 3.3) % path.length);
  const cursorSec = time(() => {
    for (let i = 0; i < queries; i++) cursor(steps[i], probe);
  });
  let refined = 0;
  for (const r of path.refined) refined += r;
  console.log(
    `\ncreatePath, ${bigN} points, ${label}: ${buildMs.toFixed(1)} ms (median); ` +
      `pointAt ${(queries / querySec / 1e6).toFixed(2)} M queries/s (random), ` +
      `${(queries / cursorSec / 1e6).toFixed(2)} M/s through a cursor (steps of 3.3 px); ` +
      `${((100 * refined) / path.refined.length).toFixed(1)} % of quarter-segments are near a cusp (the product rule)`,
  );
}

/** A smooth random walk: steps of 10 units, the heading turning by at most ±0.4 rad a step. */
function makeWalk(n) {
  let seed = 777;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  let a = 0,
    x = 0,
    y = 0;
  return Array.from({ length: n }, () => {
    a += (rnd() - 0.5) * 0.8;
    x += Math.cos(a) * 10;
    y += Math.sin(a) * 10;
    return { x, y };
  });
}

benchTiming(createPath(walk), bigN);
benchAccuracy(makeWalk);

// Bytes per sample: the output buffer (Float64 x, y) and the heap growth of one allocating call.
const big = makePoints(bigN);
const bytesOut = 2 * Float64Array.BYTES_PER_ELEMENT;
let heapDelta = NaN;
if (typeof globalThis.gc === 'function') {
  globalThis.gc();
  const before = process.memoryUsage().heapUsed + process.memoryUsage().arrayBuffers;
  const keep = sampleSpline(big, { grain: 20 });
  globalThis.gc(); // count what stays, not the garbage of the call
  const after = process.memoryUsage().heapUsed + process.memoryUsage().arrayBuffers;
  heapDelta = (after - before) / (keep.length / 2);
}
console.log(
  `\nbytes per sample: ${bytesOut} in the output buffer${Number.isNaN(heapDelta) ? '' : `, ${heapDelta.toFixed(1)} retained per allocating call (N=${bigN}, grain 20)`}`,
);
