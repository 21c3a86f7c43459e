import { carTime } from '../car/advance.js';
import { carPose } from '../car/carPose.js';
import { CAR_SETTING } from '../car/carState.js';
import { h, setText } from './dom.js';
import { createTimingPanel } from './timingPanel.js';

/**
 * @typedef {object} CarHandlers
 * @property {() => void} togglePlay
 * @property {() => void} reset
 * @property {(fraction: number) => void} scrub
 * @property {(time: number, fraction: number) => void} scrubTime
 * @property {(settings: Record<string, unknown>) => void} setCar
 * @property {(patch: Record<string, unknown>, merge?: boolean) => void} setTiming
 * @property {(index: number, speed: number | undefined, merge?: boolean) => void} setKnotSpeed
 */

/**
 * The car's controls: play / pause, reset, a scrubber with the readouts (time, distance, speed
 * and the limit that binds), the motion mode, the timing, what happens at the end, the size,
 * and the plots.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {CarHandlers} on
 */
export function createCarPanel(t, on) {
  const play = h('button', { type: 'button', 'data-action': 'play', class: 'primary' });
  play.addEventListener('click', on.togglePlay);
  const reset = h('button', { type: 'button', 'data-action': 'reset', text: t('car.reset') });
  reset.addEventListener('click', on.reset);

  // Ranges, steps and choices come from the settings table (carState.js).
  /** @param {'loop' | 'mode'} key */
  const choice = (key) => {
    const select = h(
      'select',
      { id: `car-${key}` },
      (CAR_SETTING[key].values ?? []).map((o) => h('option', { value: o, text: t(`car.${key}.${o}`) })),
    );
    select.addEventListener('change', () => on.setCar({ [key]: select.value }));
    return select;
  };
  const loop = choice('loop');
  const mode = choice('mode');
  const { min, max, step } = CAR_SETTING.size;
  const size = h('input', { id: 'car-size', type: 'range', min, max, step });
  size.addEventListener('input', () => on.setCar({ size: Number(size.value) }));
  const emptyHint = h('div', { class: 'hint', hidden: true, text: t('car.needsPath') });
  const sizeOut = h('output', { for: 'car-size', class: 'readout' });
  const progress = h('input', { id: 'car-progress', type: 'range', min: 0, max: 1, step: 0.001 });
  progress.addEventListener('input', () => on.scrub(Number(progress.value)));
  const readouts = createReadouts(t);
  const plots = {
    distance: h('canvas', { id: 'distance-plot', class: 'plot', role: 'img', 'aria-label': t('plot.distance.label') }),
    speed: h('canvas', { id: 'speed-plot', class: 'plot', role: 'img', 'aria-label': t('plot.speed.label') }),
  };
  const timing = createTimingPanel(t, on);

  const element = h('section', { class: 'car-panel' }, [
    h('h2', { text: t('section.car') }),
    h('div', { class: 'row' }, [play, reset]),
    emptyHint,
    h('p', { class: 'hint', text: t('car.hint') }),
    h('div', { class: 'field' }, [h('label', { for: 'car-progress', text: t('car.progress') }), progress, ...readouts.elements]),
    h('div', { class: 'field' }, [h('label', { for: 'car-mode', text: t(CAR_SETTING.mode.label) }), mode]),
    timing.element,
    h('div', { class: 'field' }, [h('label', { for: 'car-loop', text: t(CAR_SETTING.loop.label) }), loop]),
    h('div', { class: 'field' }, [h('label', { for: 'car-size' }, [t(CAR_SETTING.size.label), ' ', sizeOut]), size]),
    h('div', { class: 'field plots' }, [plots.distance, plots.speed, h('div', { class: 'hint', text: t('plot.hint') })]),
  ]);

  let readoutAt = -Infinity;
  return {
    element,
    plots,
    /**
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     * @param {number} actualSpeed px/s measured over the last frames
     */
    update(state, derived, actualSpeed) {
      const { car } = state;
      const pose = carPose(car, derived.path);
      const label = t(car.playing ? 'car.pause' : 'car.play');
      setText(play, label);
      if (play.getAttribute('aria-pressed') !== String(car.playing)) play.setAttribute('aria-pressed', String(car.playing));
      // A path without length has nowhere to drive: Play waits for one, and says so.
      // Written only when they change: this runs every frame, and a DOM write costs a layout.
      const drivable = pose.length > 0;
      if (play.disabled === drivable) {
        play.disabled = !drivable;
        emptyHint.hidden = drivable;
      }
      const lab = car.mode === 'lab';
      timing.update(state, lab);
      if (Number(size.value) !== car.size) size.value = String(car.size);
      setText(sizeOut, String(car.size));
      if (loop.value !== car.loop) loop.value = car.loop;
      if (mode.value !== car.mode) mode.value = car.mode;
      // While the car drives, the numbers change every frame, faster than anyone reads them, and
      // each change lays the page out again: they are written READOUT_HZ times a second.
      const now = performance.now();
      if (car.playing && now - readoutAt < 1000 / READOUT_HZ && now >= readoutAt) return;
      readoutAt = now;
      // The scrubber too: moving its thumb lays out and repaints the page (3 ms a frame, measured).
      if (document.activeElement !== progress) progress.value = String(car.fraction);
      readouts.update(derived, car, pose, actualSpeed, lab);
    },
  };
}

/** How often the readouts are written while the car drives, Hz (the performance issue: ≤ 10). */
const READOUT_HZ = 10;

/**
 * The readouts under the scrubber: distance / length and the measured speed; time in the pass /
 * its duration; and, under 'limits', which limit holds the speed here. Written only when they
 * change (this runs every frame while the car drives).
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
function createReadouts(t) {
  const where = h('output', { for: 'car-progress', class: 'readout', 'data-readout': 'car' });
  const time = h('output', { for: 'car-progress', class: 'readout', 'data-readout': 'car.time' });
  const limit = h('output', { for: 'car-progress', class: 'readout', 'data-readout': 'car.limit' });
  return {
    elements: [where, time, limit],
    /**
     * @param {import('../state/derive.js').Derived} derived @param {import('../car/carState.js').Car} car
     * @param {{ distance: number, length: number }} pose px @param {number} actualSpeed px/s @param {boolean} lab
     */
    update(derived, car, pose, actualSpeed, lab) {
      const [distance, length, speed] = [pose.distance, pose.length, actualSpeed].map((v) => v.toFixed(0));
      setText(where, t('car.readout', { distance, length, speed }));
      const timing = derived.timing();
      const tau = carTime(car, derived.path, timing);
      const elapsed = car.direction > 0 ? tau : timing.duration - tau;
      setText(time, lab ? '' : t('car.time', { time: elapsed.toFixed(2), duration: timing.duration.toFixed(2) }));
      if (time.hidden !== lab) time.hidden = lab;
      const holds = !lab && timing.limitAt && pose.length > 0 ? timing.limitAt(pose.distance) : '';
      const text = holds ? t('car.limit', { limit: t(`car.limit.${holds}`) }) : '';
      setText(limit, text);
      if (limit.hidden !== (text === '')) limit.hidden = text === '';
    },
  };
}
