import { describe, expect, it } from 'vitest';
import { drawAxes, plotScale, tickLabel } from '../../src/render/plotAxes.js';
import { THEME } from '../../src/render/theme.js';
import { fakeContext } from './fakeContext.js';

describe('plot axes', () => {
  it('label negative ticks with a minus sign, not a hyphen, and zero without a sign', () => {
    expect(tickLabel(-0.5, 0.5)).toBe('−0.5');
    expect(tickLabel(-2500, 500)).toBe('−2500');
    expect(tickLabel(-1e-17, 0.1)).toBe('0');
    expect(tickLabel(0.25, 0.05)).toBe('0.25');
  });

  it('write every tick of a range across zero', () => {
    const frame = { width: 300, height: 140 };
    const ctx = fakeContext();
    const scale = plotScale(frame, THEME.plot.margin, [0, 1], [-0.5, 1]);
    drawAxes(/** @type {any} */ (ctx), frame, scale, { title: 'b', x: 'u', y: 'w' }, THEME.plot);
    const words = ctx.calls.filter((c) => c[0] === 'fillText').map((c) => c[1]);
    expect(words).toContain('−0.5');
    expect(words).toContain('1');
    expect(words.some((w) => /-\d/.test(String(w)))).toBe(false);
  });
});
