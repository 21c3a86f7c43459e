import { MAX_DT } from './carState.js';

/**
 * The thin requestAnimationFrame loop around the pure step. Its clock and frame scheduler are
 * parameters, so tests step frames deterministically. Starting twice does not run two loops
 * (play pressed twice must not double the speed); the first frame after a start or a resume
 * has dt = 0, and every dt is clamped to MAX_DT.
 * @param {object} deps
 * @param {(callback: (time: number) => void) => number} deps.requestFrame e.g. requestAnimationFrame
 * @param {(id: number) => void} deps.cancelFrame
 * @param {(dt: number) => void} deps.onFrame called with seconds since the previous frame
 */
export function createLoop({ requestFrame, cancelFrame, onFrame }) {
  let id = 0;
  let last = /** @type {number | null} */ (null);
  let running = false;

  /** @param {number} time ms, the rAF timestamp */
  function tick(time) {
    id = 0;
    if (!running) return;
    const dt = last === null ? 0 : Math.min(Math.max((time - last) / 1000, 0), MAX_DT);
    last = time;
    id = requestFrame(tick);
    onFrame(dt);
  }

  return {
    start() {
      if (running) return;
      running = true;
      last = null;
      id = requestFrame(tick);
    },
    stop() {
      running = false;
      last = null;
      if (id) cancelFrame(id);
      id = 0;
    },
    get running() {
      return running;
    },
  };
}
