import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { createCarMotion } from '../../src/ui/carMotion.js';
import { liveDerived } from '../../src/ui/liveDerived.js';

const points = [
  { x: 0, y: 0 },
  { x: 300, y: 100 },
  { x: 600, y: 0 },
  { x: 900, y: 100 },
];

/** A window whose animation frames run when the test says, 1/60 s apart. */
function fakeWindow() {
  /** @type {Map<number, (t: number) => void>} */
  const frames = new Map();
  let id = 0;
  let now = 0;
  return {
    requestAnimationFrame: (/** @type {(t: number) => void} */ cb) => (frames.set(++id, cb), id),
    cancelAnimationFrame: (/** @type {number} */ n) => frames.delete(n),
    /** @param {number} count */
    run(count) {
      for (let i = 0; i < count; i++) {
        now += 1000 / 60;
        const due = [...frames.values()];
        frames.clear();
        for (const cb of due) cb(now);
      }
    },
  };
}

describe('the car’s motion', () => {
  it('traces the speed it drives at, and forgets it when the timing or the path changes', () => {
    const store = createStore({ doc: makeDoc(points) });
    const win = fakeWindow();
    const page = /** @type {any} */ ({ visibilityState: 'visible', addEventListener() {} });
    const motion = createCarMotion({ store, derived: liveDerived(store), win: /** @type {any} */ (win), page, afterStep() {} });
    const speeds = () => {
      /** @type {number[]} */
      const out = [];
      motion.trace.forEach((_, v) => out.push(v));
      return out;
    };
    store.actions.setCar({ loop: 'loop' });
    store.actions.play();
    win.run(20);
    expect(speeds().length).toBeGreaterThan(10);
    for (const v of speeds()) expect(v).toBeCloseTo(200, 6);
    // A new speed: the dots of the old one go, and the new drive's are all at the new speed.
    store.actions.setTiming({ speed: 400 }, false);
    expect(speeds()).toEqual([]);
    win.run(20);
    expect(speeds().length).toBeGreaterThan(10);
    expect(speeds().length).toBeLessThanOrEqual(20);
    for (const v of speeds()) expect(v).toBeCloseTo(400, 6);
    // A moved point makes a new path (and a new timing on it): the trace starts over at once,
    // before the next frame, so that nothing drawn in between shows the old speeds.
    store.actions.movePoint(1, 300, 160);
    expect(speeds()).toEqual([]);
    win.run(3);
    expect(speeds().length).toBe(3);
    // A view setting is no new drive: the trace stays.
    store.actions.setView({ ...store.getState().view, showGrid: true });
    expect(speeds().length).toBe(3);
    // Another mode chosen while stopped: the old mode's dots go at once, not at the next Play.
    store.actions.pause();
    store.actions.setCar({ mode: 'lab' });
    expect(speeds()).toEqual([]);
  });
});
