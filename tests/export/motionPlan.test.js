import { describe, expect, it } from 'vitest';
import { checkMotionOptions, motionPlan } from '../../src/export/motionPlan.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';

const square = [
  { x: 0, y: 0 },
  { x: 200, y: 0 },
  { x: 200, y: 200 },
  { x: 0, y: 200 },
];
const eased = (easing) => makeDoc(square, { closed: true, timing: { ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing } });

describe('the motion plan', () => {
  it('says an easing that stays on the path as itself, its Bézier for the libraries', () => {
    expect(motionPlan(eased('ease-in'))).toMatchObject({ easing: 'ease-in', bezier: [0.42, 0, 1, 1], stops: 0 });
    expect(motionPlan(eased('steps(4, jump-none)'))).toMatchObject({ easing: 'steps(4, jump-none)', bezier: null });
    expect(motionPlan(eased('linear(0, 0.8 30%, 1)'))).toMatchObject({ easing: 'linear(0, 0.8 30%, 1)', stops: 0 });
  });

  it.each([
    'cubic-bezier(0.5, -0.4, 0.4, 1)',
    'cubic-bezier(0.3, 0.2, 0.4, 1.5)',
    'linear(0, 1.2 60%, 1)',
    'linear(0, -0.1, 1)',
    'linear(0, 50% 1.5, 1)',
  ])('gives an easing that overshoots (%s) as its clamped progress: linear() stops, no Bézier', (easing) => {
    const plan = motionPlan(eased(easing));
    expect(plan.bezier).toBeNull();
    expect(plan.easing).toMatch(/^linear\(0 0%, .* 1 100%\)$/);
    expect(plan.stops).toBeGreaterThan(3);
    const { d } = plan.progress();
    expect(Math.min(...d)).toBe(0);
    expect(Math.max(...d)).toBe(1);
  });

  it('refuses a selector with a line or paragraph separator, which would end a comment in JavaScript', () => {
    for (const selector of ['.car\u2028globalThis.x = 1//', '.car\u2029x', '.car\nx', '.car\u0000']) {
      expect(() => checkMotionOptions({ selector })).toThrow('selector must be a CSS selector');
    }
    expect(checkMotionOptions({ selector: ' #hero .car ' })).toEqual({ size: 48, selector: '#hero .car' });
  });

  it('refuses a page or responsive that is not true or false, naming it', () => {
    expect(() => checkMotionOptions({ responsive: 'yes' })).toThrow('responsive must be true or false, got "yes"');
    expect(() => checkMotionOptions({ page: 1 })).toThrow('page must be true or false, got 1');
    expect(checkMotionOptions({ page: false, responsive: true })).toEqual({ size: 48, selector: '.car' });
  });
});
