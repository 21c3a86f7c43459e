import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, realpathSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createTiming } from '../../src/motion/index.js';
import { createPath, sampleSpline } from '../../src/spline/index.js';

// The package as another project gets it: `npm pack` (prepack writes the declarations), the
// tarball installed into an empty project, the core imported from Node and type-checked by tsc.

const repo = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const tsc = join(repo, 'node_modules', 'typescript', 'bin', 'tsc');
const TIMEOUT = 120_000;
const POINTS = [
  { x: 60, y: 300 },
  { x: 200, y: 120 },
  { x: 360, y: 320 },
  { x: 520, y: 110 },
];
const SPEED = 200;
const GRAIN = 8;
/** What the tarball may hold: the manifest, the README, the two cores and their declarations. */
const PACKED = /^(package\.json|README\.md|LICENSE|src\/(spline|motion)\/|build\/types\/(spline|motion)\/)/;

// What npm run/npx put in the environment for their own package (this repository) stays out
// of the npm runs below, which are about other packages.
const env = Object.fromEntries(
  Object.entries(process.env).filter(([k]) => !/^npm_(lifecycle_|package_|command$|config_(call|local_prefix)$)/i.test(k)),
);

/** @param {string} cmd @param {string[]} args @param {string} cwd */
function run(cmd, args, cwd) {
  const r = spawnSync(cmd, args, { cwd, env, encoding: 'utf8', shell: process.platform === 'win32' && cmd === 'npm' });
  return { status: r.status, stdout: r.stdout ?? '', stderr: r.stderr ?? '', output: `${r.stdout}${r.stderr}${r.error ?? ''}` };
}

/** tsc on one file of the consumer, as a strict Node ESM project would check it. @param {string} file */
function typecheck(file) {
  const args = ['--noEmit', '--strict', '--module', 'nodenext', '--moduleResolution', 'nodenext'];
  return run(process.execPath, [tsc, ...args, '--target', 'es2022', '--lib', 'es2023', file], consumer);
}

const RUNTIME = `
import { createPath, sampleSpline } from 'cardinal-path-studio/spline';
import { createTiming } from 'cardinal-path-studio/motion';

const points = ${JSON.stringify(POINTS)};
const path = createPath(points);
const xy = sampleSpline(points, { grain: ${GRAIN} });
const timing = createTiming(path, { kind: 'constant', speed: ${SPEED} });
const deep = await import('cardinal-path-studio/src/ui/panel.js').then(() => 'imported', (e) => e.code);
console.log(JSON.stringify({
  resolved: [import.meta.resolve('cardinal-path-studio/spline'), import.meta.resolve('cardinal-path-studio/motion')],
  xy: Array.from(xy),
  length: path.length,
  mid: path.pointAt(path.length / 2),
  duration: timing.duration,
  halfway: timing.distanceAt(timing.duration / 2),
  deep,
}));
`;

const TYPED = `
import { createPath, sampleSpline } from 'cardinal-path-studio/spline';
import { createTiming, type Timing } from 'cardinal-path-studio/motion';

type Path = ReturnType<typeof createPath>;
const points: Array<{ x: number; y: number }> = ${JSON.stringify(POINTS)};
const path: Path = createPath(points, { tension: 0.5, ends: 'reflect' });
const xy: Float64Array = sampleSpline(points, { grain: ${GRAIN} });
const timing: Timing = createTiming(path, { kind: 'constant', speed: ${SPEED} });
const heading: number = path.pointAt(path.length / 2).angle;
// Were the declarations any, these would not be errors, and the unused expectations would be.
// @ts-expect-error a Path has no such field
path.noSuchField;
// @ts-expect-error grain is a number
sampleSpline(points, { grain: '8' });
// @ts-expect-error a constant timing's speed is a number
createTiming(path, { kind: 'constant', speed: '200' });
export const summary = { samples: xy.length / 2, heading, seconds: timing.duration };
`;

const WRONG = `
import { createPath } from 'cardinal-path-studio/spline';
export const path = createPath('not points');
`;

let root = '';
let consumer = '';
/** @type {{ filename: string, files: { path: string }[] }} */
let packed;

beforeAll(() => {
  root = realpathSync(mkdtempSync(join(tmpdir(), 'cps-pack-')));
  consumer = join(root, 'consumer');
  mkdirSync(consumer);
  const pack = run('npm', ['pack', '--json', '--pack-destination', root], repo);
  if (pack.status !== 0) throw new Error(`npm pack failed:\n${pack.output}`);
  [packed] = JSON.parse(pack.stdout);
  writeFileSync(join(consumer, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  const tarball = join(root, packed.filename);
  const install = run('npm', ['install', '--no-audit', '--no-fund', '--offline', tarball], consumer);
  if (install.status !== 0) throw new Error(`npm install of the tarball failed:\n${install.output}`);
}, TIMEOUT);

afterAll(() => {
  if (root) rmSync(root, { recursive: true, force: true });
});

describe('the packed package', () => {
  it('holds the two cores, their declarations and nothing of the editor', () => {
    const files = packed.files.map((f) => f.path.replaceAll('\\', '/'));
    for (const core of ['spline', 'motion']) {
      const sources = readdirSync(join(repo, 'src', core)).filter((f) => f.endsWith('.js'));
      expect(sources).toContain('index.js');
      for (const f of sources) {
        expect(files).toContain(`src/${core}/${f}`);
        expect(files).toContain(`build/types/${core}/${f.replace(/\.js$/, '.d.ts')}`);
      }
    }
    expect(files).toContain('package.json');
    for (const f of files) expect(f).toMatch(PACKED);
    for (const prefix of ['src/ui/', 'src/render/', 'src/state/', 'tests/', 'node_modules/', 'scripts/', 'docs/'])
      expect(files.filter((f) => f.startsWith(prefix))).toEqual([]);
  });

  it(
    'runs from Node: createPath, sampleSpline and createTiming give what they give in the repository',
    () => {
      writeFileSync(join(consumer, 'use.mjs'), RUNTIME);
      const r = run(process.execPath, ['use.mjs'], consumer);
      expect(r.status, r.output).toBe(0);
      const got = JSON.parse(r.stdout);
      const installed = pathToFileURL(join(consumer, 'node_modules', 'cardinal-path-studio')).href;
      expect(got.resolved).toEqual([`${installed}/src/spline/index.js`, `${installed}/src/motion/index.js`]);
      expect(got.deep).toBe('ERR_PACKAGE_PATH_NOT_EXPORTED');

      const path = createPath(POINTS);
      expect(got.xy).toEqual(Array.from(sampleSpline(POINTS, { grain: GRAIN })));
      expect(got.xy).toHaveLength(2 * (3 * GRAIN + 1));
      expect(got.xy.slice(0, 2)).toEqual([POINTS[0].x, POINTS[0].y]);
      expect(got.xy.slice(-2)).toEqual([POINTS[3].x, POINTS[3].y]);
      expect(got.length).toBeGreaterThan(0);
      expect(got.length).toBe(path.length);
      expect(got.mid).toEqual(path.pointAt(path.length / 2));
      expect(got.duration).toBe(path.length / SPEED);
      expect(got.duration).toBe(createTiming(path, { kind: 'constant', speed: SPEED }).duration);
      expect(got.halfway).toBeCloseTo(path.length / 2, 9);
    },
    TIMEOUT,
  );

  it(
    'type-checks a strict TypeScript consumer against the declarations, and rejects a wrong one',
    () => {
      writeFileSync(join(consumer, 'consumer.ts'), TYPED);
      const good = typecheck('consumer.ts');
      expect(good.status, good.output).toBe(0);

      writeFileSync(join(consumer, 'wrong.ts'), WRONG);
      const wrong = typecheck('wrong.ts');
      expect(wrong.status, wrong.output).not.toBe(0);
      // Rejected for the string given as points, not because the module or its types were not found.
      expect(wrong.output).toMatch(/wrong\.ts\(3,\d+\): error TS2345: Argument of type 'string'/);
      expect(wrong.output).not.toMatch(/TS2307|TS7016/);
    },
    TIMEOUT,
  );
});
