import { CAR_SETTING } from '../car/carState.js';
import { labSamplesPerFrame } from '../car/labStepping.js';
import { h } from './dom.js';

/**
 * @typedef {object} CarHandlers
 * @property {() => void} togglePlay
 * @property {() => void} reset
 * @property {(fraction: number) => void} scrub
 * @property {(settings: Record<string, unknown>) => void} setCar
 */

/**
 * The car's controls: play / pause, reset, what happens at the end, the motion mode, speed and
 * size sliders, a scrubber, readouts and the live speed plot.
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

  /** @param {'speed' | 'size'} key */
  const slider = (key) => {
    const { min, max, step } = CAR_SETTING[key];
    const input = h('input', { id: `car-${key}`, type: 'range', min, max, step });
    input.addEventListener('input', () => on.setCar({ [key]: Number(input.value) }));
    return input;
  };
  const speed = slider('speed');
  const size = slider('size');
  const speedOut = h('output', { for: 'car-speed', class: 'readout' });
  // The slider's meaning depends on the mode: px/s by arc length, N samples per frame in the lab's.
  const speedLabel = h('span', { 'data-speed-label': '' });
  const modeHint = h('div', { class: 'hint', hidden: true, text: t('car.speed.labHint') });
  const emptyHint = h('div', { class: 'hint', hidden: true, text: t('car.needsPath') });
  const sizeOut = h('output', { for: 'car-size', class: 'readout' });
  const progress = h('input', { id: 'car-progress', type: 'range', min: 0, max: 1, step: 0.001 });
  progress.addEventListener('input', () => on.scrub(Number(progress.value)));
  const readout = h('output', { for: 'car-progress', class: 'readout', 'data-readout': 'car' });
  const plot = h('canvas', { id: 'speed-plot', width: 300, height: 90, role: 'img', 'aria-label': t('car.plot') });

  const element = h('section', { class: 'car-panel' }, [
    h('h2', { text: t('section.car') }),
    h('div', { class: 'row' }, [play, reset]),
    emptyHint,
    h('p', { class: 'hint', text: t('car.hint') }),
    h('div', { class: 'field' }, [h('label', { for: 'car-speed' }, [speedLabel, ' ', speedOut]), speed, modeHint]),
    h('div', { class: 'field' }, [h('label', { for: 'car-progress', text: t('car.progress') }), progress, readout]),
    h('div', { class: 'field' }, [h('label', { for: 'car-loop', text: t(CAR_SETTING.loop.label) }), loop]),
    h('div', { class: 'field' }, [h('label', { for: 'car-mode', text: t(CAR_SETTING.mode.label) }), mode]),
    h('div', { class: 'field' }, [h('label', { for: 'car-size' }, [t(CAR_SETTING.size.label), ' ', sizeOut]), size]),
    h('div', { class: 'field' }, [plot]),
  ]);

  return {
    element,
    plot,
    /**
     * @param {import('../car/carState.js').Car} car
     * @param {{ distance: number, length: number }} pose
     * @param {number} actualSpeed px/s measured over the last frames
     */
    update(car, pose, actualSpeed) {
      const label = t(car.playing ? 'car.pause' : 'car.play');
      if (play.textContent !== label) play.textContent = label;
      play.setAttribute('aria-pressed', String(car.playing));
      // A path without length has nowhere to drive: Play waits for one, and says so.
      // Written only when they change: this runs every frame, and a DOM write costs a layout.
      const drivable = pose.length > 0;
      if (play.disabled === drivable) {
        play.disabled = !drivable;
        emptyHint.hidden = drivable;
      }
      const lab = car.mode === 'lab';
      const speedText = t(lab ? 'car.speed.lab' : 'car.speed');
      if (speedLabel.textContent !== speedText) speedLabel.textContent = speedText;
      if (modeHint.hidden === lab) modeHint.hidden = !lab;
      if (Number(speed.value) !== car.speed) speed.value = String(car.speed);
      if (Number(size.value) !== car.size) size.value = String(car.size);
      speedOut.textContent = lab ? String(labSamplesPerFrame(car.speed)) : String(car.speed);
      sizeOut.textContent = String(car.size);
      if (loop.value !== car.loop) loop.value = car.loop;
      if (mode.value !== car.mode) mode.value = car.mode;
      if (document.activeElement !== progress) progress.value = String(car.fraction);
      readout.textContent = t('car.readout', {
        distance: pose.distance.toFixed(0),
        length: pose.length.toFixed(0),
        speed: actualSpeed.toFixed(0),
      });
    },
  };
}
