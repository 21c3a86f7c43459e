import { describe, expect, it } from 'vitest';
import { createDeriver } from '../../src/state/derive.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';
import { createAutomation } from '../../src/ui/automation.js';
import { carReport } from '../../src/ui/carReport.js';

/** window.cardinal over a store, with the car reported as the page reports it. */
function setup(
  points = [
    { x: 0, y: 0 },
    { x: 300, y: 0 },
    { x: 300, y: 200 },
  ],
) {
  let clock = 0;
  const store = createStore({ doc: makeDoc(points), now: () => clock });
  const deriver = createDeriver();
  const derived = () => deriver(store.getState());
  const cardinal = createAutomation({
    store,
    work: /** @type {any} */ ({ loadExample() {}, list: () => [], openRecent() {} }),
    links: { shareLink: () => '' },
    car: { drivable: () => true, report: () => carReport(store.getState().car, derived(), 0) },
    camera: /** @type {any} */ ({ current: () => ({ x: 0, y: 0, zoom: 1 }), toScreen: (p) => p, toWorld: (p) => p, fit() {} }),
  });
  return { cardinal, store, tick: (ms) => (clock += ms) };
}

describe('window.cardinal and the timing', () => {
  it('each setState is one undo step of its own, never merged with the one before', () => {
    const { cardinal } = setup();
    cardinal.setState({ car: { speed: 300 } });
    cardinal.setState({ car: { speed: 400 } });
    expect(cardinal.getState().car.speed).toBe(400);
    cardinal.undo();
    expect(cardinal.getState().car.speed).toBe(300);
    cardinal.undo();
    expect(cardinal.getState().car.timing).toEqual({ kind: 'constant', speed: 200 });
  });

  it('takes speeds for [x, y] points given with them, in one edit', () => {
    const { cardinal } = setup();
    cardinal.setState({
      points: [
        [0, 0],
        [100, 0],
      ],
      car: { timing: { kind: 'keys', speeds: [50, 60] } },
    });
    const s = cardinal.getState();
    expect(s.points).toEqual([
      { x: 0, y: 0, speed: 50 },
      { x: 100, y: 0, speed: 60 },
    ]);
    expect(s.car.timing).toEqual({ kind: 'keys', speeds: [50, 60] });
    cardinal.undo();
    expect(cardinal.getState().points).toHaveLength(3);
    expect(() =>
      cardinal.setState({
        points: [
          [0, 0],
          [100, 0],
        ],
        car: { timing: { speeds: [50] } },
      }),
    ).toThrow('car.timing.speeds must be a list of 2 speeds');
    expect(cardinal.getState().points).toHaveLength(3);
  });

  it('a timing beside the points changes what it names and keeps the rest, like car.timing', () => {
    const { cardinal } = setup();
    cardinal.setState({ car: { timing: { kind: 'eased', duration: 9 } } });
    cardinal.setState({ timing: { speed: 300 } });
    expect(cardinal.getState().timing).toEqual({ ...DEFAULT_TIMING, kind: 'eased', duration: 9, speed: 300 });
    expect(() => cardinal.setState({ timing: { duration: -1 } })).toThrow('timing.duration must be in [0.1, 600], got -1');
    expect(cardinal.getState().timing.duration).toBe(9);
  });

  it('getState() fed back to setState() under keys is the same work: inherited speeds stay inherited', () => {
    const { cardinal } = setup([
      { x: 0, y: 0 },
      { x: 300, y: 0, speed: 500 },
      { x: 300, y: 200 },
    ]);
    cardinal.setState({ car: { timing: { kind: 'keys', speed: 150 } } });
    const before = cardinal.getState();
    expect(before.car.timing.speeds).toEqual([150, 500, 150]);
    cardinal.setState(before);
    const after = cardinal.getState();
    expect(after.points).toEqual(before.points);
    expect(after.points[0]).not.toHaveProperty('speed');
    // so the timing's speed still reaches the points without their own
    cardinal.setState({ car: { speed: 250 } });
    expect(cardinal.getState().car.timing.speeds).toEqual([250, 500, 250]);
  });

  it('reports the car’s time in the pass and the pass’s duration', () => {
    const { cardinal, store } = setup([
      { x: 0, y: 0 },
      { x: 400, y: 0 },
    ]);
    cardinal.setState({ car: { fraction: 0.25 } });
    expect(cardinal.getState().car).toMatchObject({ time: 0.5, duration: 2, limit: null });
    store.actions.stepCar(Object.freeze({ ...store.getState().car, direction: -1 }));
    // on the way back the time runs from the end of the pass
    expect(cardinal.getState().car.time).toBeCloseTo(1.5, 12);
  });
});
