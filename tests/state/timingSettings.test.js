import { describe, expect, it } from 'vitest';
import { TIMING_KINDS } from '../../src/motion/createTiming.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createStore, MERGE_WINDOW } from '../../src/state/store.js';
import {
  checkTiming,
  DEFAULT_TIMING,
  sameTiming,
  TIMING_SETTING,
  TIMING_SETTINGS,
  timingProfile,
} from '../../src/state/timingSettings.js';

const points = [
  { x: 0, y: 0 },
  { x: 300, y: 0, speed: 600 },
  { x: 300, y: 300 },
];

function setup() {
  let clock = 0;
  const store = createStore({ doc: makeDoc(points), now: () => clock });
  const changes = [];
  store.subscribe((_, change) => changes.push(change));
  return { store, a: store.actions, tick: (ms) => (clock += ms), changes, doc: () => store.getState().doc };
}

describe('the timing settings table', () => {
  it('has a row for every setting each kind of the core needs, and every kind as a choice', () => {
    expect(TIMING_SETTING.kind.values).toEqual(Object.keys(TIMING_KINDS));
    for (const [kind, { fields }] of Object.entries(TIMING_KINDS)) {
      for (const field of fields.filter((f) => f !== 'speeds')) expect(TIMING_SETTING[field]?.kinds, field).toContain(kind);
    }
    for (const row of TIMING_SETTINGS.filter((r) => r.type === 'number')) {
      expect(row.default, row.key).toBeGreaterThanOrEqual(/** @type {number} */ (row.min));
      expect(row.default, row.key).toBeLessThanOrEqual(/** @type {number} */ (row.max));
      expect(row.unit, row.key).toMatch(/^unit\./);
    }
    expect(DEFAULT_TIMING).toEqual({
      kind: 'constant',
      speed: 200,
      duration: 4,
      easing: 'ease-in-out',
      maxSpeed: 400,
      maxLateral: 800,
      maxAccel: 300,
      maxDecel: 600,
    });
  });

  it('checks a partial timing over a base, and keeps the easing as written', () => {
    const t = checkTiming({ kind: 'eased', easing: '  cubic-bezier(0.1, 0.7, 1, 0.1) ' });
    expect(t).toEqual({ ...DEFAULT_TIMING, kind: 'eased', easing: 'cubic-bezier(0.1, 0.7, 1, 0.1)' });
    expect(Object.isFrozen(t)).toBe(true);
    expect(checkTiming({ duration: 9 }, t)).toEqual({ ...t, duration: 9 });
    expect(sameTiming(t, { ...t })).toBe(true);
    expect(sameTiming(t, DEFAULT_TIMING)).toBe(false);
  });

  it('makes the profile the core takes: each kind its own fields, keys a speed per point', () => {
    const timing = { ...DEFAULT_TIMING, speed: 150 };
    expect(timingProfile(timing, points)).toEqual({ kind: 'constant', speed: 150 });
    expect(timingProfile({ ...timing, kind: 'eased' }, points)).toEqual({ kind: 'eased', duration: 4, easing: 'ease-in-out' });
    expect(timingProfile({ ...timing, kind: 'keys' }, points)).toEqual({ kind: 'keys', speeds: [150, 600, 150] });
    expect(timingProfile({ ...timing, kind: 'limits' }, points)).toEqual({
      kind: 'limits',
      maxSpeed: 400,
      maxLateral: 800,
      maxAccel: 300,
      maxDecel: 600,
    });
  });
});

describe('setTiming', () => {
  it('is one undoable edit of the work, validated; a refused one changes nothing', () => {
    const { a, doc, changes, store } = setup();
    const before = doc();
    a.setTiming({ kind: 'eased', duration: 2.5 });
    expect(doc().timing).toMatchObject({ kind: 'eased', duration: 2.5, speed: 200 });
    expect(changes).toEqual([{ kind: 'timing' }]);
    expect(() => a.setTiming({ duration: 0 })).toThrow('timing.duration must be in [0.1, 600], got 0');
    expect(() => a.setTiming({ easing: 'bounce' })).toThrow('easing: not an easing function: "bounce"');
    expect(doc().timing.duration).toBe(2.5);
    expect(a.undo()).toBe(true);
    expect(doc()).toBe(before);
    expect(store.canRedo()).toBe(true);
    a.redo();
    expect(doc().timing.kind).toBe('eased');
  });

  it('merges a slider drag into one step, and a change that changes nothing is no step', () => {
    const { a, doc, tick, store } = setup();
    for (const speed of [210, 220, 230]) {
      a.setTiming({ speed });
      tick(MERGE_WINDOW / 4);
    }
    a.setTiming({ speed: 230 });
    expect(doc().timing.speed).toBe(230);
    a.undo();
    expect(doc().timing.speed).toBe(200);
    expect(store.canUndo()).toBe(false);
  });

  it('gives every point its speed from a list, one per point, checked', () => {
    const { a, doc } = setup();
    a.setTiming({ kind: 'keys', speeds: [100, 200, 300] });
    expect(doc().points.map((p) => p.speed)).toEqual([100, 200, 300]);
    expect(doc().points[1]).toMatchObject({ x: 300, y: 0 });
    expect(() => a.setTiming({ speeds: [1, 2] })).toThrow(
      'timing.speeds must be a list of 3 speeds (one per point), got a list of 2',
    );
    expect(() => a.setTiming({ speeds: [100, 5, 100] })).toThrow('timing.speeds[1] must be in [10, 1000], got 5');
    a.undo();
    expect(doc().points[1].speed).toBe(600);
  });

  it('keeps the car where it is along the path, and lets it find its time again', () => {
    const { a, store } = setup();
    a.stepCar(Object.freeze({ ...store.getState().car, fraction: 0.4, time: 1.2 }));
    a.setTiming({ speed: 500 });
    // its time is kept as a hint, to be checked against the new timing (see advance.test.js)
    expect(store.getState().car).toMatchObject({ fraction: 0.4, time: 1.2, resync: true });
  });
});

describe('derived timing', () => {
  it('is made on first use, for the document it was derived from; a timing edit keeps the curve', () => {
    const derive = createDeriver();
    const doc = makeDoc(points);
    const state = { doc, view: DEFAULT_VIEW };
    const d = derive(/** @type {any} */ (state));
    expect(d.timing().duration).toBeCloseTo(d.path.length / 200, 12);
    expect(d.timing()).toBe(d.timing());
    const faster = makeDoc(doc.points, { timing: { ...DEFAULT_TIMING, speed: 400 } });
    const e = derive(/** @type {any} */ ({ ...state, doc: faster }), { kind: 'timing' });
    expect(e.path).toBe(d.path);
    expect(e.changed).toEqual([]);
    expect(e.timing().duration).toBeCloseTo(d.path.length / 400, 12);
    // A point's own speed is timing too: no segment changes, a new timing.
    const keyed = makeDoc(
      faster.points.map((p, i) => (i === 0 ? { ...p, speed: 50 } : p)),
      { timing: { ...faster.timing, kind: 'keys' } },
    );
    const f = derive(/** @type {any} */ ({ ...state, doc: keyed }), { kind: 'knot', index: 0, key: 'speed' });
    expect(f.path).toBe(d.path);
    expect(f.timing().speedAt(0)).toBeCloseTo(50, 12);
  });
});
