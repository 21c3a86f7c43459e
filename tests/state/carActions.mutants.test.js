// Tests added after mutation testing (npm run mutate): the car's actions through the store:
// restarting a finished 'once' drive in either direction, scrubbing within [0, 1], and which
// calls change nothing. None of them is an edit of the work.
import { describe, expect, it } from 'vitest';
import { createCar } from '../../src/car/carState.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { valueOf } from '../../src/state/userError.js';

/** @param {Record<string, unknown>} car */
function setup(car = {}) {
  const store = createStore({ doc: makeDoc([]), car: Object.freeze({ ...createCar(), ...car }) });
  /** @type {any[]} */
  const changes = [];
  store.subscribe((_, c) => changes.push(c));
  return { store, a: store.actions, changes, car: () => store.getState().car };
}

describe('play', () => {
  it('restarts a finished once-drive from its start, forwards from 0 and backwards from 1', () => {
    const forward = setup({ loop: 'once', fraction: 1, direction: 1 });
    forward.a.play();
    expect(forward.car()).toMatchObject({ playing: true, fraction: 0 });
    const backward = setup({ loop: 'once', fraction: 0, direction: -1 });
    backward.a.play();
    expect(backward.car()).toMatchObject({ playing: true, fraction: 1 });
  });

  it('starts over after a drive that ended, and goes on from an overshoot’s wait at the end', () => {
    const ended = setup({ loop: 'once', fraction: 0.9999999, time: 4, ended: true, direction: 1 });
    ended.a.play();
    expect(ended.car()).toMatchObject({ playing: true, fraction: 0, time: null, ended: false });
    // Paused at 2 s of a 4 s pass whose easing overshoots: at the end of the path, not of the pass.
    const waiting = setup({ loop: 'once', fraction: 1, time: 2, ended: false, direction: 1 });
    waiting.a.play();
    expect(waiting.car()).toMatchObject({ playing: true, fraction: 1, time: 2 });
  });

  it('goes on from where the car is when the drive is not finished, or loops', () => {
    for (const car of [
      { loop: 'once', fraction: 0.4, direction: 1 },
      { loop: 'once', fraction: 1, direction: -1 },
      { loop: 'once', fraction: 0, direction: 1 },
      { loop: 'loop', fraction: 1, direction: 1 },
      { loop: 'pingpong', fraction: 0, direction: -1 },
    ]) {
      const s = setup(car);
      s.a.play();
      expect(s.car()).toMatchObject({ playing: true, fraction: car.fraction });
    }
  });

  it('changes nothing when already playing; pause nothing when paused', () => {
    const s = setup({ playing: true, fraction: 0.3 });
    s.a.play();
    expect(s.changes).toEqual([]);
    s.a.pause();
    s.a.pause();
    expect(s.changes).toEqual([{ kind: 'car' }]);
    s.a.togglePlay();
    expect(s.car().playing).toBe(true);
    s.a.togglePlay();
    expect(s.car().playing).toBe(false);
    expect(s.store.canUndo()).toBe(false);
  });
});

describe('scrubCar, resetCar, setCar, stepCar', () => {
  it('scrubs within [0, 1] and refuses a non-finite fraction', () => {
    const s = setup();
    s.a.scrubCar(1.5);
    expect(s.car().fraction).toBe(1);
    s.a.scrubCar(-2);
    expect(s.car().fraction).toBe(0);
    s.a.scrubCar(0.25);
    expect(s.car().fraction).toBe(0.25);
    for (const bad of [NaN, Infinity, '0.5']) {
      expect(() => s.a.scrubCar(/** @type {any} */ (bad))).toThrow(
        expect.objectContaining({ code: 'number.notNumber', params: { name: 'fraction', got: valueOf(bad) } }),
      );
    }
  });

  it('resets to the start facing forward, keeping it playing', () => {
    const s = setup({ playing: true, fraction: 0.7, direction: -1 });
    s.a.resetCar();
    expect(s.car()).toMatchObject({ playing: true, fraction: 0, direction: 1 });
  });

  it('takes settings as a carSettings change, and a step only when the car is another', () => {
    const s = setup();
    s.a.setCar({ size: 60 });
    expect(s.car().size).toBe(60);
    s.a.stepCar(s.car());
    const moved = Object.freeze({ ...s.car(), fraction: 0.5 });
    s.a.stepCar(moved);
    expect(s.car()).toBe(moved);
    expect(s.changes).toEqual([{ kind: 'carSettings' }, { kind: 'car' }]);
  });
});
