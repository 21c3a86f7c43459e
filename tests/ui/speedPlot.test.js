import { describe, expect, it } from 'vitest';
import { createCar } from '../../src/car/carState.js';
import { createSpeedTrace } from '../../src/car/speedTrace.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createSpeedPlot } from '../../src/ui/speedPlot.js';
import { fakeContext, named } from '../render/fakeContext.js';

/** A plot canvas whose context records; `axis()` reads the top of the axis off the label. */
function setup(mode) {
  const ctx = fakeContext();
  const plot = { clientWidth: 300, clientHeight: 90, width: 0, height: 0, getContext: () => ctx };
  const speedPlot = createSpeedPlot(/** @type {any} */ (plot), /** @type {any} */ ({ devicePixelRatio: 1 }));
  const doc = makeDoc([
    { x: 0, y: 0 },
    { x: 100, y: 0 },
    { x: 400, y: 50 },
  ]);
  const state = { doc, view: DEFAULT_VIEW, selected: -1, hoverSegment: -1, car: createCar({ mode, speed: 200 }) };
  const derived = createDeriver()(/** @type {any} */ (state));
  const trace = createSpeedTrace(8);
  const draw = () => {
    ctx.calls.length = 0;
    speedPlot.draw(/** @type {any} */ (state), derived, trace, 'speed');
    const label = String(named(ctx.calls, 'fillText').at(-1)?.[1]);
    return Number(/– (\d+) px\/s/.exec(label)?.[1]);
  };
  return { draw, trace, ctx, state };
}

describe('the speed plot', () => {
  it('by arc length: the axis is twice the set speed, with its dashed line', () => {
    const { draw, trace, ctx } = setup('arc');
    trace.push(0.1, 200);
    expect(draw()).toBe(500);
    expect(named(ctx.calls, 'setLineDash').length).toBeGreaterThan(0);
  });

  it("in the lab's mode the axis never jumps back down as the trace moves on, and there is no set-speed line", () => {
    const { draw, trace, ctx } = setup('lab');
    const first = draw();
    // N = 2 samples a frame across the widest gap (a 20th of the 300 px chord) at 60 Hz: ~1 800 px/s
    expect(first).toBeGreaterThanOrEqual(1000);
    expect(named(ctx.calls, 'setLineDash')).toHaveLength(0);
    const tops = [];
    for (let i = 0; i < 40; i++) {
      trace.push(i / 40, i === 5 ? 9000 : 300 + (i % 3) * 100);
      tops.push(draw());
    }
    // The one fast frame raised the axis; when it left the 8-frame trace, the axis stayed.
    expect(tops.slice(5).every((t) => t === 10000)).toBe(true);
    expect(tops.slice(0, 5).every((t) => t === first)).toBe(true);
  });
});
