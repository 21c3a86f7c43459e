// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { drawProfilePlot } from '../../src/render/drawProfilePlot.js';
import { THEME } from '../../src/render/theme.js';
import { createPath, curvatureComb, jointBreaks } from '../../src/spline/index.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { createCurvePlots, jointDistances } from '../../src/ui/curvePlots.js';
import { translator } from '../../src/ui/i18n.js';
import { fakeContext, named } from '../render/fakeContext.js';

const points = [
  { x: 40, y: 300 },
  { x: 160, y: 80 },
  { x: 300, y: 260 },
  { x: 420, y: 60 },
  { x: 560, y: 320 },
];

describe('the curve plots', () => {
  it('place each joint that is not G¹ at its arc length, and draw it as a red vertical there', () => {
    const path = createPath(points, { tension: 1 });
    const comb = curvatureComb(path, 4);
    const breaks = jointBreaks(path.spline);
    const at = jointDistances(comb, breaks);
    breaks.forEach((b, i) => expect(at[i]).toBeCloseTo(path.distanceAt(b.joint, 0), 9));
    const ctx = fakeContext();
    const size = { width: 300, height: 140 };
    drawProfilePlot(
      /** @type {any} */ (ctx),
      size,
      { xs: comb.s, ys: comb.kappa, perSegment: 5, breaks: at, least: 0.002 },
      {
        title: '',
        x: '',
        y: '',
      },
    );
    // The red pen's moves: one vertical per joint, in order, left to right inside the plot.
    const red = ctx.calls.findIndex((c) => c[0] === 'set strokeStyle' && c[1] === THEME.comb.joint);
    const moves = named(ctx.calls.slice(red), 'moveTo')
      .slice(0, at.length)
      .map((c) => c[1]);
    expect(moves).toHaveLength(3);
    const { left, right } = THEME.plot.margin;
    for (let i = 1; i < moves.length; i++) expect(moves[i]).toBeGreaterThan(moves[i - 1]);
    expect(moves[0]).toBeGreaterThan(left);
    expect(moves.at(-1)).toBeLessThan(size.width - right);
  });

  it('say which joints break and how, in one sentence a kind, and show each plot only with its overlay', () => {
    const plots = createCurvePlots(translator('en'));
    const derive = createDeriver();
    const show = (doc, view) => {
      const state = { doc, view: { ...DEFAULT_VIEW, ...view }, selected: -1, hoverSegment: -1 };
      plots.update(/** @type {any} */ (state), derive(/** @type {any} */ (state)));
    };
    show(makeDoc(points, { tension: 1 }), { showComb: true });
    const [comb, speed] = plots.element.children;
    expect([/** @type {HTMLElement} */ (comb).hidden, /** @type {HTMLElement} */ (speed).hidden]).toEqual([false, true]);
    const items = [...plots.element.querySelectorAll('[data-plot="joints"] li')].map((li) => li.textContent);
    expect(items).toHaveLength(1);
    expect(items[0]).toMatch(/^At p₁ \(\d+°\), p₂ \(\d+°\), p₃ \(\d+°\) the tangent vanishes/);
    show(
      makeDoc(
        points.map((p, i) => (i === 2 ? { ...p, continuity: -1 } : p)),
        { curve: 'kochanek-bartels' },
      ),
      { showComb: true, showParam: true },
    );
    const corner = [...plots.element.querySelectorAll('[data-plot="joints"] li')].map((li) => li.textContent);
    expect(corner).toEqual([expect.stringMatching(/^At p₂ \(\d+°\) the curve arrives and leaves in different directions/)]);
    expect(/** @type {HTMLElement} */ (speed).hidden).toBe(false);
  });
});
