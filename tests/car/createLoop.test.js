import { describe, expect, it } from 'vitest';
import { MAX_DT } from '../../src/car/carState.js';
import { createLoop } from '../../src/car/createLoop.js';

/** A fake requestAnimationFrame: frames run only when the test says so. */
function fakeFrames() {
  let queue = new Map();
  let next = 1;
  return {
    requestFrame: (cb) => (queue.set(next, cb), next++),
    cancelFrame: (id) => queue.delete(id),
    /** @param {number} time ms */
    run(time) {
      const callbacks = [...queue.values()];
      queue = new Map();
      for (const cb of callbacks) cb(time);
    },
    get pending() {
      return queue.size;
    },
  };
}

describe('createLoop', () => {
  it('passes the timestamp delta in seconds, 0 on the first frame', () => {
    const frames = fakeFrames();
    const dts = [];
    const loop = createLoop({ ...frames, onFrame: (dt) => dts.push(dt) });
    loop.start();
    frames.run(1000);
    frames.run(1016);
    frames.run(1050);
    expect(dts).toEqual([0, 0.016, 0.034]);
  });

  it('clamps a long gap to MAX_DT', () => {
    const frames = fakeFrames();
    const dts = [];
    const loop = createLoop({ ...frames, onFrame: (dt) => dts.push(dt) });
    loop.start();
    frames.run(0);
    frames.run(5000);
    expect(dts).toEqual([0, MAX_DT]);
  });

  it('runs one loop however often start is called', () => {
    const frames = fakeFrames();
    let calls = 0;
    const loop = createLoop({ ...frames, onFrame: () => calls++ });
    loop.start();
    loop.start();
    expect(frames.pending).toBe(1);
    frames.run(0);
    loop.start();
    frames.run(16);
    expect(calls).toBe(2);
  });

  it('stops, and restarts with dt = 0 so a pause does not make the car jump', () => {
    const frames = fakeFrames();
    const dts = [];
    const loop = createLoop({ ...frames, onFrame: (dt) => dts.push(dt) });
    loop.start();
    frames.run(0);
    loop.stop();
    expect(frames.pending).toBe(0);
    loop.start();
    frames.run(60000);
    frames.run(60016);
    expect(dts).toEqual([0, 0, 0.016]);
  });
});
