// npm run bench -- --compare <git-ref>: the spline core at <git-ref> against the working tree,
// in one run. The old src/ is extracted with `git archive` into a temporary folder and imported
// beside the new one; every case is timed old, new, old, new … (alternating, so that a noisy
// neighbour slows both), and the ratio new / old of the medians is printed with the spread of
// the old runs as the noise to read it against. A ratio above 1 means the new code is slower.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { time } from './time.mjs';

const ref = process.argv[process.argv.indexOf('--compare') + 1];
if (!ref || ref.startsWith('--')) throw new Error('usage: npm run bench -- --compare <git-ref>');
const ROUNDS = Number(process.env.BENCH_ROUNDS || 5);

const dir = mkdtempSync(join(tmpdir(), 'cps-bench-'));
const tar = execFileSync('git', ['archive', '--format=tar', ref, 'src'], { maxBuffer: 1 << 28 });
execFileSync('tar', ['-x', '-C', dir], { input: tar });
const before = await import(pathToFileURL(join(dir, 'src/spline/index.js')).href);
const now = await import('../src/spline/index.js');
rmSync(dir, { recursive: true, force: true });

/** Deterministic pseudo-random points on a 1000 × 1000 area. */
function makePoints(n) {
  let seed = 12345;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  return Array.from({ length: n }, (_, i) => ({ x: (i / n) * 1000 + rnd() * 5, y: rnd() * 1000 }));
}

/** A smooth random walk, as in spline.bench.mjs: steps of 10 units, turning by at most ±0.4 rad. */
function makeWalk(n) {
  let seed = 777;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  let a = 0;
  let x = 0;
  let y = 0;
  return Array.from({ length: n }, () => {
    a += (rnd() - 0.5) * 0.8;
    x += Math.cos(a) * 10;
    y += Math.sin(a) * 10;
    return { x, y };
  });
}

const small = makePoints(1000);
const large = makePoints(100000);
const walk = makeWalk(100000);
/** 20 000 distances spread over a path's length, in a scattered order. */
const scattered = (/** @type {number} */ length) =>
  Float64Array.from({ length: 20000 }, (_, i) => (((i * 7919) % 20000) / 20000) * length);
const out = new Float64Array(2 * (100000 * 20 + 1));

/** Each case gets the library and returns the function to time. */
const CASES = [
  ['sampleSpline 1 000 pts, grain 20, out', (lib) => () => lib.sampleSpline(small, { grain: 20 }, out)],
  ['sampleSpline 100 000 pts, grain 20, out', (lib) => () => lib.sampleSpline(large, { grain: 20 }, out)],
  ['sampleSpline 100 000 pts, centripetal', (lib) => () => lib.sampleSpline(large, { grain: 20, alpha: 0.5 }, out)],
  ['buildSpline 100 000 pts', (lib) => () => lib.buildSpline(large)],
  ['sampleSpline 100 000 pts, natural, out', (lib) => () => lib.sampleSpline(large, { curve: 'natural', grain: 20 }, out)],
  ['sampleSpline 100 000 pts, B-spline, out', (lib) => () => lib.sampleSpline(large, { curve: 'b-spline', grain: 20 }, out)],
  ['createPath 100 000 pts', (lib) => () => lib.createPath(large)],
  ['createPath 100 000 pts, random walk', (lib) => () => lib.createPath(walk)],
  [
    'pointAt × 20 000, steps of 3.3 px (a cursor where there is one), random walk',
    (lib) => {
      const path = lib.createPath(walk);
      const at = path.cursor ? path.cursor() : path.pointAt;
      const probe = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
      let d = 0;
      return () => {
        for (let i = 0; i < 20000; i++) at((d = (d + 3.3) % path.length), probe);
      };
    },
  ],
  [
    'pointAt × 20 000, random distances, 100 000 pts',
    (lib) => {
      const path = lib.createPath(large);
      const ds = scattered(path.length);
      const probe = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
      return () => {
        for (let i = 0; i < ds.length; i++) path.pointAt(ds[i], probe);
      };
    },
  ],
  [
    'drag: moveSplinePoint + updateSamples, 1 000 pts',
    (lib) => {
      const spline = lib.buildSpline(small, { grain: 20 });
      const samples = lib.sampleBuilt(spline);
      let i = 0;
      return () => {
        const k = i++ % 1000;
        lib.updateSamples(samples, spline, lib.moveSplinePoint(spline, k, small[k].x + 1, small[k].y));
      };
    },
  ],
];

const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
console.log(`spline core: working tree against ${ref}, ${ROUNDS} alternating rounds, medians`);
console.log('case | before µs | now µs | now / before | noise (spread of the before runs)');
for (const [name, make] of CASES) {
  const old = [];
  const cur = [];
  const oldFn = make(before);
  const curFn = make(now);
  for (let r = 0; r < ROUNDS; r++) {
    old.push(time(oldFn));
    cur.push(time(curFn));
  }
  const ratio = median(cur) / median(old);
  const noise = Math.max(...old) / Math.min(...old);
  const us = (s) => (s * 1e6).toFixed(1);
  console.log(`${name} | ${us(median(old))} | ${us(median(cur))} | ${ratio.toFixed(3)} | ±${((noise - 1) * 100).toFixed(1)} %`);
}
