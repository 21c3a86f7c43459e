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
      expect(key.s[0] - 80).toBeCloseTo(p.x, 9);
      expect(key.s[1] - 80).toBeCloseTo(p.y, 9);
      expect(key.o).toEqual({ x: 0, y: 0 });
      expect(key.i).toEqual({ x: 1, y: 1 });
    }
    const spans = keys.slice(1).map((k, i) => Math.hypot(k.s[0] - keys[i].s[0], k.s[1] - keys[i].s[1]));
    expect(Math.max(...spans)).toBeLessThanOrEqual(40);
    // Each span's handles are a third of its chord's worth of tangent, pointing along the way.
    const first = keys[0];
    const tangent = Math.atan2(first.to[1], first.to[0]);
    expect(tangent).toBeCloseTo(path.pointAt(0).angle, 9);
    expect(keys.at(-1).t / json.fr).toBeCloseTo(path.length / 200, 9);
  });

  it('is a page that loads lottie-web from an address the user can change, and refuses a bad one', () => {
    const page = exportLottie({ doc: doc() }, { page: true, loop: 'once', url: './lottie.js' }).text;
    expect(page).toContain('<script src="./lottie.js"></script>');
    expect(page).toContain('loop: false');
    expect(() => exportLottie({ doc: doc() }, { page: true, url: 'javascript:alert(1)' })).toThrow('url must be');
    expect(exportLottie({ doc: doc() }).mime).toBe('application/json');
  });
});
