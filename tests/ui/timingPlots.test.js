import { describe, expect, it } from 'vitest';
import { createCar } from '../../src/car/carState.js';
import { createSpeedTrace } from '../../src/car/speedTrace.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';
import { createTimingPlots } from '../../src/ui/timingPlots.js';
import { THEME } from '../../src/render/theme.js';
import { fakeContext, named } from '../render/fakeContext.js';

/**
 * A plot canvas whose context records, and which can be clicked. The plot's base (axes,
 * profile) is drawn into a canvas of its own, made through ownerDocument: `base` records it.
 */
function fakeCanvas() {
  const ctx = fakeContext();
  const base = { ctx: fakeContext(), made: 0 };
  /** @type {Record<string, (e: object) => void>} */
  const handlers = {};
  const canvas = {
    ownerDocument: {
      createElement: () => {
        base.made++;
        return { width: 0, height: 0, getContext: () => base.ctx };
      },
    },
    clientWidth: 300,
    clientHeight: 150,
    width: 0,
    height: 0,
    hidden: false,
    getContext: () => ctx,
    getBoundingClientRect: () => ({ left: 10, top: 0, width: 300, height: 150 }),
    addEventListener: (name, fn) => (handlers[name] = fn),
    click: (x) => handlers.click({ clientX: 10 + x, clientY: 50 }),
  };
  return { canvas, ctx, base };
}

function setup(mode, timing = DEFAULT_TIMING) {
  const distance = fakeCanvas();
  const speed = fakeCanvas();
  const calls = [];
  const on = { scrub: (f) => calls.push(['scrub', f]), scrubTime: (t, f) => calls.push(['time', t, f]) };
  const plots = createTimingPlots(
    /** @type {any} */ ({ distance: distance.canvas, speed: speed.canvas }),
    /** @type {any} */ ({ devicePixelRatio: 1 }),
    on,
  );
  const doc = makeDoc(
    [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 400, y: 50 },
    ],
    { timing },
  );
  const state = { doc, view: DEFAULT_VIEW, selected: -1, hoverSegment: -1, car: createCar({ mode }) };
  const derived = createDeriver()(/** @type {any} */ (state));
  const trace = createSpeedTrace(8);
  let top = NaN;
  /**
   * Draws, and reads the top of the speed axis off its highest tick label (in the base, when
   * this frame drew it again; the axis shown otherwise).
   */
  const draw = (t = (/** @type {string} */ k) => k) => {
    for (const c of [speed.ctx, speed.base.ctx, distance.ctx, distance.base.ctx]) c.calls.length = 0;
    plots.draw(/** @type {any} */ (state), derived, trace, t);
    const labels = named(speed.base.ctx.calls, 'fillText')
      .map((c) => Number(c[1]))
      .filter(Number.isFinite);
    if (labels.length > 0) top = Math.max(...labels.slice(labels.findIndex((v, i) => i > 0 && v < labels[i - 1])));
    return top;
  };
  return { draw, trace, distance, speed, calls, derived, state };
}

describe('the timing plots', () => {
  it('by arc length: s(t) to the pass’s duration, and the speed axis above the set profile', () => {
    const { draw, distance, speed, derived } = setup('arc');
    const top = draw();
    expect(top).toBeGreaterThanOrEqual(220); // 200 px/s and a tenth
    expect(top).toBe(300); // whole ticks of 100 px/s
    expect(distance.canvas.hidden).toBe(false);
    // the profile is a line, the car a dot on each plot, drawn over a copy of the plot's base
    expect(named(speed.ctx.calls, 'arc')).toHaveLength(1);
    expect(named(distance.ctx.calls, 'arc')).toHaveLength(1);
    expect(named(distance.ctx.calls, 'drawImage')).toHaveLength(1);
    expect(named(distance.base.ctx.calls, 'arc')).toHaveLength(0);
    // the time axis: whole ticks from 0 to the first at or past the pass's duration
    const labels = named(distance.base.ctx.calls, 'fillText').map((c) => Number(c[1]));
    const times = labels.slice(
      0,
      labels.findIndex((v, i) => i > 0 && !(v > labels[i - 1])),
    );
    const { duration } = derived.timing();
    expect(times[0]).toBe(0);
    expect(times.at(-1)).toBeGreaterThanOrEqual(duration);
    expect(times.at(-2)).toBeLessThan(duration);
  });

  it('a click on s(t) puts the car at that time, on v(s) at that distance', () => {
    const { draw, distance, speed, calls, derived } = setup('arc', { ...DEFAULT_TIMING, kind: 'eased', duration: 4 });
    draw();
    // the inner box runs between the margins: 0–4 s across it (the axis is whole ticks 0–4)
    const { left, right } = THEME.plot.margin;
    distance.canvas.click(left + (300 - left - right) / 2);
    const [kind, time, fraction] = calls[0];
    expect(kind).toBe('time');
    expect(time).toBeCloseTo(2, 6);
    expect(fraction).toBeCloseTo(derived.timing().distanceAt(2) / derived.path.length, 9);
    speed.canvas.click(left);
    expect(calls[1]).toEqual(['scrub', 0]);
  });

  it("in the lab's mode there is no timing to show: no s(t), no profile, and the axis never jumps back down", () => {
    const { draw, trace, distance, speed } = setup('lab');
    const first = draw();
    expect(distance.canvas.hidden).toBe(true);
    // N = 2 samples a frame across the widest gap (a 20th of the 300 px chord) at 60 Hz: ~1 800 px/s
    expect(first).toBeGreaterThanOrEqual(1000);
    expect(named(speed.ctx.calls, 'arc')).toHaveLength(0);
    expect(named(speed.base.ctx.calls, 'arc')).toHaveLength(0);
    const tops = [];
    for (let i = 0; i < 40; i++) {
      trace.push(i / 40, i === 5 ? 9000 : 300 + (i % 3) * 100);
      tops.push(draw());
    }
    // The one fast frame raised the axis; when it left the 8-frame trace, the axis stayed.
    expect(tops.slice(5).every((t) => t === 10000)).toBe(true);
    expect(tops.slice(0, 5).every((t) => t === first)).toBe(true);
  });

  it('while the car drives, the axes are drawn once and only the car moves over them', () => {
    const { draw, distance, speed, state, trace } = setup('arc');
    draw();
    const car = state.car;
    for (let i = 1; i <= 5; i++) {
      state.car = { ...car, fraction: i / 10 };
      trace.push(i / 10, 200);
      draw();
      // nothing of the base is drawn again: no words, no profile
      expect(named(distance.base.ctx.calls, 'fillText')).toHaveLength(0);
      expect(named(speed.base.ctx.calls, 'stroke')).toHaveLength(0);
      // the marker moves: one dot each, over the base's copy; the traced speeds as squares
      expect(named(distance.ctx.calls, 'drawImage')).toHaveLength(1);
      expect(named(distance.ctx.calls, 'arc')).toHaveLength(1);
      expect(named(speed.ctx.calls, 'fillRect')).toHaveLength(i);
    }
    expect(distance.base.made).toBe(1);
    // another language changes what the base says: it is drawn again, in that language
    draw((k) => `zh:${k}`);
    const words = named(distance.base.ctx.calls, 'fillText').map((c) => String(c[1]));
    expect(words).toContain('zh:plot.axis.time');
  });
});
