import { validateCarSettings } from '../car/carState.js';
import { UserError, valueOf } from './userError.js';

/**
 * The car's actions. Its motion is not an edit of the work: none of these enter the undo history.
 * @param {() => import('./store.js').State} getState
 * @param {(patch: Partial<import('./store.js').State>, change: import('./store.js').Change) => void} set
 */
export function createCarActions(getState, set) {
  const actions = {
    /** Starts the car; at the end of a 'once' drive it starts again from the beginning. */
    play() {
      const { car: c } = getState();
      if (c.playing) return;
      // At the end of a 'once' drive (or placed there by distance) it starts over; paused in an
      // overshoot's wait at the end, it goes on.
      const placedAtEnd = c.time === null && (c.direction > 0 ? c.fraction >= 1 : c.fraction <= 0);
      const atEnd = c.loop === 'once' && (c.ended || placedAtEnd);
      set(
        {
          car: Object.freeze({
            ...c,
            playing: true,
            ended: false,
            ...(atEnd ? { fraction: c.direction > 0 ? 0 : 1, time: null } : {}),
          }),
        },
        { kind: 'car' },
      );
    },

    pause() {
      if (getState().car.playing) set({ car: Object.freeze({ ...getState().car, playing: false }) }, { kind: 'car' });
    },

    togglePlay() {
      if (getState().car.playing) actions.pause();
      else actions.play();
    },

    /** Back to the start, facing forward; keeps playing if it was. */
    resetCar() {
      set({ car: Object.freeze({ ...getState().car, fraction: 0, time: null, ended: false, direction: 1 }) }, { kind: 'car' });
    },

    /** @param {number} fraction ∈ [0, 1] of the path's length */
    scrubCar(fraction) {
      if (typeof fraction !== 'number' || !Number.isFinite(fraction))
        throw new UserError(
          'number.notNumber',
          { name: 'fraction', got: valueOf(fraction) },
          `fraction must be a finite number, got ${fraction}`,
        );
      set(
        { car: Object.freeze({ ...getState().car, fraction: Math.min(1, Math.max(0, fraction)), time: null, ended: false }) },
        { kind: 'car' },
      );
    },

    /**
     * Puts the car at a time of its pass (a click on the distance–time plot): at `fraction`, the
     * distance the timing gives there, with the time kept (a step easing stands still a while).
     * @param {number} time s ∈ [0, duration] @param {number} fraction ∈ [0, 1], where the timing puts it
     */
    scrubCarTime(time, fraction) {
      for (const [name, v] of /** @type {const} */ ([
        ['time', time],
        ['fraction', fraction],
      ])) {
        if (typeof v !== 'number' || !Number.isFinite(v))
          throw new UserError('number.notNumber', { name, got: valueOf(v) }, `${name} must be a finite number, got ${v}`);
      }
      const f = Math.min(1, Math.max(0, fraction));
      set(
        { car: Object.freeze({ ...getState().car, fraction: f, time: Math.max(0, time), resync: false, ended: false }) },
        { kind: 'car' },
      );
    },

    /** @param {Record<string, unknown>} settings size, loop, mode (CAR_SETTINGS); validated */
    setCar(settings) {
      const checked = validateCarSettings(settings);
      const c = getState().car;
      // Into or out of the lab's stepping, the car's time is found again from where it is.
      const time = checked.mode !== undefined && checked.mode !== c.mode ? null : c.time;
      set({ car: Object.freeze({ ...c, ...checked, time }) }, { kind: 'carSettings' });
    },

    /**
     * The car after a step of the motion loop (see car/advance.js).
     * @param {import('../car/carState.js').Car} car
     */
    stepCar(car) {
      if (car !== getState().car) set({ car }, { kind: 'car' });
    },
  };
  return actions;
}
