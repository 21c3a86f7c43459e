import { advance } from '../car/advance.js';
import { createLoop } from '../car/createLoop.js';
import { createSpeedTrace } from '../car/speedTrace.js';

/**
 * Drives the car while it plays: one pure step (advance) per animation frame, paused while the
 * page is hidden, and the car's actual speed on screen traced for the plot.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {Window} deps.win
 * @param {Document} deps.page the DOM document (its visibility)
 * @param {() => void} deps.afterStep called after every step, to draw it in the same frame
 */
export function createCarMotion({ store, derived, win, page, afterStep }) {
  const trace = createSpeedTrace(600);
  let actualSpeed = 0;
  let lastMode = store.getState().car.mode;
  let lastDoc = store.getState().doc;

  const loop = createLoop({
    requestFrame: (cb) => win.requestAnimationFrame(cb),
    cancelFrame: (id) => win.cancelAnimationFrame(id),
    onFrame(dt) {
      const state = store.getState();
      const d = derived();
      const next = advance(state.car, dt, d.path, { grain: state.doc.grain, timing: d.timing(), speed: state.doc.timing.speed });
      // Arc length covered since the last frame over the time it took; wraps, turns and the
      // last partial step of a 'once' drive are not a speed.
      const moved = Math.abs(next.fraction - state.car.fraction) * d.path.length;
      if (dt > 0 && next.playing && next.direction === state.car.direction && moved < d.path.length / 2) {
        actualSpeed = moved / dt;
        trace.push(next.fraction, actualSpeed);
      }
      store.actions.stepCar(next);
      afterStep();
    },
  });

  store.subscribe((state, change) => {
    // Speeds measured on another path, under another timing or another mode are not this
    // drive's: the plot would show the old profile's dots (and keep its axis) over the new line.
    if (state.doc !== lastDoc || state.car.mode !== lastMode) {
      trace.clear();
      lastDoc = state.doc;
      lastMode = state.car.mode;
    }
    if (change.kind !== 'car' && change.kind !== 'carSettings') return;
    if (state.car.playing && page.visibilityState !== 'hidden') loop.start();
    else if (!state.car.playing) loop.stop();
    if (change.kind === 'carSettings' || !state.car.playing) actualSpeed = 0;
  });
  page.addEventListener('visibilitychange', () => {
    if (page.visibilityState === 'hidden') loop.stop();
    else if (store.getState().car.playing) loop.start();
  });

  return {
    trace,
    /** px/s measured over the last frame, 0 while stopped */
    actualSpeed: () => (store.getState().car.playing ? actualSpeed : 0),
  };
}
