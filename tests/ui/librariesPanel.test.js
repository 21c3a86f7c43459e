// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { makeDoc } from '../../src/state/document.js';
import { createLibrariesPanel } from '../../src/ui/librariesPanel.js';
import { MESSAGES } from '../../src/ui/i18n.js';

const points = [
  { x: 0, y: 0 },
  { x: 100, y: 50 },
  { x: 200, y: 0 },
  { x: 300, y: 80 },
];
const t = (/** @type {string} */ key, /** @type {Record<string, string>} */ vars = {}) =>
  /** @type {Record<string, string>} */ (MESSAGES.en)[key].replace(/\{(\w+)\}/g, (_, k) => vars[k]);

function rows(doc) {
  const panel = createLibrariesPanel(t, String);
  panel.update(/** @type {any} */ ({ doc }));
  return Object.fromEntries(
    [...panel.element.querySelectorAll('tbody tr.name')].map((tr) => [
      tr.getAttribute('data-library'),
      {
        call: /** @type {Element} */ (tr.nextElementSibling).querySelector('code')?.textContent,
        verdict: tr.lastElementChild?.textContent,
      },
    ]),
  );
}

describe('tension in other libraries', () => {
  it("gives each library's number for τ: d3 τ itself, three.js and cardinal-spline-js s = (1 − τ)/2", () => {
    const r = rows(makeDoc(points, { tension: 0.2, closed: true }));
    expect(r.d3.call).toBe('curveCardinalClosed.tension(0.2)');
    expect(r.three.call).toBe("CatmullRomCurve3(points, true, 'catmullrom', 0.4)");
    expect(r['cardinal-spline-js'].call).toBe('getCurvePoints(points, 0.4, 20, true)');
    // Closed, uniform, one τ: all three draw this curve.
    for (const name of ['d3', 'three', 'cardinal-spline-js', 'svg']) expect(r[name].verdict).toMatch(/^Exactly/);
  });

  it('says what differs where a library cannot draw this curve, in the page’s words', () => {
    const open = rows(makeDoc(points, { ends: 'duplicate' }));
    expect(open.d3.verdict).toBe(`Not exactly: ${MESSAGES.en['libraries.why.d3OpenEnds']}`);
    expect(open.three.verdict).toBe(`Not exactly: ${MESSAGES.en['libraries.why.reflectedEnds']}`);
    expect(open['cardinal-spline-js'].verdict).toBe('Exactly');
    const own = rows(makeDoc([points[0], { ...points[1], tension: 0.9 }, ...points.slice(2)], { alpha: 0.5, closed: true }));
    expect(own.three.verdict).toBe(
      `Not exactly: ${MESSAGES.en['libraries.why.noTensionCentripetal']}; ${MESSAGES.en['libraries.why.oneTension']}`,
    );
  });

  it('has every reason it can give in both languages', () => {
    const keys = Object.keys(MESSAGES.en).filter((k) => k.startsWith('libraries.'));
    expect(keys.length).toBeGreaterThan(8);
    for (const k of keys) expect(MESSAGES.zh).toHaveProperty([k]);
  });
});
