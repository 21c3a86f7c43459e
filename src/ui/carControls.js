import { carReport } from './carReport.js';

/**
 * What the car's controls do (the car panel's handlers, Space, `cardinal.play()`), and the rule
 * that a car never plays on a path without length, nor drives off by itself when one appears.
 * @param {object} deps
 * @param {import('../state/store.js').Store} deps.store
 * @param {() => import('../state/derive.js').Derived} deps.derived
 * @param {Pick<ReturnType<typeof import('./carMotion.js').createCarMotion>, 'trace' | 'actualSpeed'>} deps.motion
 * @param {(fn: () => void) => void} deps.guarded runs an edit that may be refused
 */
export function createCarControls({ store, derived, motion, guarded }) {
  const { actions } = store;
  /** Whether the path has a length to drive: Play waits for one. */
  const drivable = () => derived().path.length > 0;
  store.subscribe((state, change) => {
    if (change.kind === 'doc' && state.car.playing && !drivable()) actions.pause();
  });
  return {
    drivable,
    /** The car as `cardinal.getState()` reports it. */
    report: () => carReport(store.getState().car, derived(), motion.actualSpeed()),
    togglePlay() {
      if (store.getState().car.playing || drivable()) actions.togglePlay();
    },
    reset() {
      motion.trace.clear();
      actions.resetCar();
    },
    /** @param {number} fraction ∈ [0, 1] of the path's length */
    scrub: (fraction) => actions.scrubCar(fraction),
    /** @param {Record<string, unknown>} settings */
    setCar: (settings) => guarded(() => actions.setCar(settings)),
    /** @param {Record<string, unknown>} patch timing settings (TIMING_SETTINGS) @param {boolean} [merge] */
    setTiming: (patch, merge) => guarded(() => actions.setTiming(patch, merge)),
    /**
     * @param {number} index @param {number | undefined} speed px/s, or undefined for the timing's
     * @param {boolean} [merge] false: a step of its own (a typed value), not merged with a drag
     */
    setKnotSpeed: (index, speed, merge = true) =>
      guarded(() => actions.setPointOption(index, 'speed', speed, merge ? undefined : null)),
    /** @param {number} time s into the pass @param {number} fraction where the timing puts the car then */
    scrubTime: (time, fraction) => actions.scrubCarTime(time, fraction),
  };
}
