import { describe, expect, it } from 'vitest';
import { exportLottie } from '../../src/export/exportLottie.js';
import { createTiming } from '../../src/motion/createTiming.js';
import { createPath, splineToBezier } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING, timingProfile } from '../../src/state/timingSettings.js';

const POINTS = [
  { x: 60, y: 300 },
  { x: 220, y: 110 },
  { x: 380, y: 320 },
  { x: 560, y: 120 },
];
const doc = (timing = DEFAULT_TIMING, closed = false) => makeDoc(POINTS, { closed, timing });
const lottie = (d, options = {}) => JSON.parse(exportLottie({ doc: d }, { loop: 'loop', ...options }).text);

describe('the Lottie export', () => {
  it('is a composition whose pass is a whole number of frames near 60 fps', () => {
    const d = doc({ ...DEFAULT_TIMING, speed: 170 });
    const { duration } = createTiming(createPath(d.points, d), timingProfile(d.timing, d.points));
    const json = lottie(d);
    expect(json.op).toBe(Math.ceil(duration * 60));
    expect(json.op / json.fr).toBeCloseTo(duration, 12);
    expect(json.fr).toBeGreaterThanOrEqual(60);
    expect(json.fr).toBeLessThan(60 * (1 + 1 / json.op));
    // Once holds the end for the frame a player stops on; ping-pong is both passes.
    expect(lottie(d, { loop: 'once' }).op).toBe(json.op + 1);
    expect(lottie(d, { loop: 'pingpong' }).op).toBe(2 * json.op);
    expect(json.layers.map((l) => [l.ln, l.ao])).toEqual([
      ['follower', 1],
      ['road', 0],
    ]);
  });

  it("draws the road with the curve's exact Bézier handles, shifted into the composition", () => {
    for (const closed of [false, true]) {
      const json = lottie(doc(DEFAULT_TIMING, closed));
      const shape = json.layers[1].shapes[0].it[0].ks.k;
      const bez = splineToBezier(POINTS, { closed });
      const [dx, dy] = [shape.v[0][0] - POINTS[0].x, shape.v[0][1] - POINTS[0].y];
      expect([dx, dy]).toEqual([80, 80]);
      expect(shape.c).toBe(closed);
      expect(shape.v).toHaveLength(4);
      for (let k = 0; k < bez.length / 8; k++) {
        const next = (k + 1) % shape.v.length;
        expect(shape.v[k][0] + shape.o[k][0] - dx).toBeCloseTo(bez[8 * k + 2], 9);
        expect(shape.v[k][1] + shape.o[k][1] - dy).toBeCloseTo(bez[8 * k + 3], 9);
        expect(shape.v[next][0] + shape.i[next][0] - dx).toBeCloseTo(bez[8 * k + 4], 9);
        expect(shape.v[next][1] + shape.i[next][1] - dy).toBeCloseTo(bez[8 * k + 5], 9);
      }
    }
  });

  it('keys the position at the control points with the segment handles, and in time as the app moves', () => {
    const d = doc({ ...DEFAULT_TIMING, speed: 200 });
    const path = createPath(d.points, d);
    const json = lottie(d);
    const keys = json.layers[0].ks.p.k;
    // Constant speed: spans of at most 40 px, evenly in time, the whole segment's Bézier split.
    for (const key of keys.slice(0, -1)) {
      const distance = (key.t / json.fr) * 200;
      const p = path.pointAt(distance);
      // To 1e-4 px, as the file writes them.
      expect(key.s[0] - 80).toBeCloseTo(p.x, 3);
      expect(key.s[1] - 80).toBeCloseTo(p.y, 3);
      expect(key.o).toEqual({ x: 0, y: 0 });
      expect(key.i).toEqual({ x: 1, y: 1 });
    }
    const spans = keys.slice(1).map((k, i) => Math.hypot(k.s[0] - keys[i].s[0], k.s[1] - keys[i].s[1]));
    expect(Math.max(...spans)).toBeLessThanOrEqual(40);
    // Each span's handles are a third of its chord's worth of tangent, pointing along the way.
    const first = keys[0];
    const tangent = Math.atan2(first.to[1], first.to[0]);
    expect(tangent).toBeCloseTo(path.pointAt(0).angle, 4);
    expect(keys.at(-1).t / json.fr).toBeCloseTo(path.length / 200, 9);
  });

  it('is a page that loads lottie-web from an address the user can change, and refuses a bad one', () => {
    const page = exportLottie({ doc: doc() }, { page: true, loop: 'once', url: './lottie.js' }).text;
    expect(page).toContain('<script src="./lottie.js"></script>');
    expect(page).toContain('loop: false');
    expect(() => exportLottie({ doc: doc() }, { page: true, url: 'javascript:alert(1)' })).toThrow('url must be');
    expect(exportLottie({ doc: doc() }).mime).toBe('application/json');
  });

  it('puts a key where the path turns back in x or y, so no span doubles back (lottie-web straightens such a span)', () => {
    const line = makeDoc(
      [
        { x: 0, y: 0 },
        { x: 1000, y: 0 },
        { x: 500, y: 0 },
        { x: 1500, y: 0 },
      ],
      { timing: DEFAULT_TIMING },
    );
    const json = lottie(line);
    const path = createPath(line.points, line);
    let far = 0;
    for (let i = 0; i <= 20000; i++) far = Math.max(far, path.pointAt((path.length * i) / 20000).x);
    const keys = json.layers[0].ks.p.k.map((k) => k.s[0] - 80);
    expect(far).toBeGreaterThan(1000);
    expect(Math.min(...keys.map((x) => Math.abs(x - far)))).toBeLessThan(1e-3);
  });

  it('holds a car that cannot move where it stands, with nothing undefined, and draws no road of no segments', () => {
    for (const points of [
      [{ x: 60, y: 70 }],
      [
        { x: 60, y: 70 },
        { x: 60, y: 70 },
      ],
    ]) {
      const text = exportLottie({ doc: makeDoc(points) }, { loop: 'loop' }).text;
      expect(text).not.toMatch(/null|NaN/);
      const json = JSON.parse(text);
      expect(json.layers[0].ks.p).toEqual({ a: 0, k: [140, 150] });
      expect(json.layers.map((l) => l.ln)).toEqual(points.length === 1 ? ['follower'] : ['follower', 'road']);
    }
  });

  it('holds the whole curve and the car in the composition, which a player clips to', () => {
    const wide = makeDoc(
      [
        { x: 0, y: 0 },
        { x: 1000, y: 0 },
        { x: 1000, y: 10 },
        { x: 0, y: 10 },
      ],
      { closed: true, tension: 0 },
    );
    const json = lottie(wide, { size: 200 });
    const path = createPath(wide.points, wide);
    const off = json.layers[1].shapes[0].it[0].ks.k.v[0][0] - 0;
    for (let i = 0; i <= 2000; i++) {
      const p = path.pointAt((path.length * i) / 2000);
      // The car's half-diagonal round every point of the curve.
      expect(p.x + off - 112).toBeGreaterThanOrEqual(0);
      expect(p.x + off + 112).toBeLessThanOrEqual(json.w);
    }
  });

  it('faces the car by auto-orient where it moves, and keys the heading where it waits between steps', () => {
    const moving = lottie(doc({ ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing: 'ease-in-out' }));
    expect(moving.layers[0].ao).toBe(1);
    expect(moving.layers[0].ks.r).toEqual({ a: 0, k: 0 });
    const stepped = lottie(doc({ ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing: 'steps(4, jump-end)' }));
    expect(stepped.layers[0].ao).toBe(0);
    expect(stepped.layers[0].ks.r.a).toBe(1);
    // Where the progress turns back the car still faces along the path: keyed, never more than
    // the step from one key to the next, which it goes through linearly.
    const back = lottie(doc({ ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing: 'linear(0, 0.8, 0.3, 1)' }));
    expect(back.layers[0].ao).toBe(0);
    const r = back.layers[0].ks.r.k;
    expect(r.length).toBeGreaterThan(20);
    for (let i = 1; i < r.length; i++) expect(Math.abs(r[i].s[0] - r[i - 1].s[0])).toBeLessThanOrEqual(2.0001);
  });
});
