// @vitest-environment jsdom
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cardinalMatrix, STRIDE } from '../../src/spline/index.js';
import { createDeriver } from '../../src/state/derive.js';
import { DEFAULT_VIEW, makeDoc } from '../../src/state/document.js';
import { translator } from '../../src/ui/i18n.js';
import { createMatrixPanel, fmt, hornerText, richText } from '../../src/ui/matrixPanel.js';

/** Reads a panel expression back as JavaScript: U+2212 → '-', '·' → '*'. */
function evaluate(expr, u) {
  const js = expr
    .replace(/^[xy]\(u\) = /, '')
    .replace(/\u2212/g, '-')
    .replace(/·/g, '*');
  expect(js).toMatch(/^[-+*() u\d.]+$/);
  return Function('u', `return ${js};`)(u);
}

const horner = (a, b, c, d, u) => ((a * u + b) * u + c) * u + d;
const US = [0, 0.25, 0.5, 1, -1.5, 3];

/** The markup of a node tree, for asserting on <sub> placement without innerHTML. */
function markup(node) {
  if (node.nodeType === 3) return node.textContent;
  const tag = node.tagName.toLowerCase();
  return `<${tag}>${Array.from(node.childNodes).map(markup).join('')}</${tag}>`;
}
const inner = (el) => Array.from(el.childNodes).map(markup).join('');

describe('hornerText', () => {
  it.each([
    [[-12.5, -241.534, 0, 100], '((−12.5·u − 241.534)·u)·u + 100'],
    [[1, 2, 3, 4], '((1·u + 2)·u + 3)·u + 4'],
    [[2, -3, -4.5, -6], '((2·u − 3)·u − 4.5)·u − 6'],
    [[0, 2, 3, 4], '(2·u + 3)·u + 4'],
    [[0, 0, -60, 30], '−60·u + 30'],
    [[0, 0, 0, -7], '−7'],
    [[3, 0, 2, 1], '((3·u)·u + 2)·u + 1'],
    [[-1, 0, 0, 0], '((−1·u)·u)·u'],
    [[0, 0, 0, 0], '0'],
    [[-0, 0.0001, -0.0004, 0], '0'],
    [[1.23456, -0.0005, 1e-12, 99.9996], '((1.235·u)·u)·u + 100'],
  ])('writes %j as %s', (coeffs, expected) => {
    expect(hornerText(...coeffs)).toBe(expected);
  });

  it('reads back as the Horner polynomial of the rounded coefficients, never with "+ -" or "+ 0"', () => {
    const coefficient = fc.oneof(
      fc.constant(0),
      fc.integer({ min: -1e6, max: 1e6 }).map((n) => n / 1000),
    );
    fc.assert(
      fc.property(fc.tuple(coefficient, coefficient, coefficient, coefficient), ([a, b, c, d]) => {
        const expr = hornerText(a, b, c, d);
        expect(expr).not.toMatch(/-|\+ −|\+ 0(?![.\d])|(^|[^\d.])0·u/);
        for (const u of US) expect(evaluate(expr, u)).toBeCloseTo(horner(a, b, c, d, u), 6);
      }),
    );
  });
});

describe('fmt', () => {
  it('rounds to 3 decimals, prints −0 as 0 and negatives with U+2212', () => {
    expect(fmt(-0.4)).toBe('−0.4');
    expect(fmt(-0)).toBe('0');
    expect(fmt(-0.0001)).toBe('0');
    expect(fmt(2.34567)).toBe('2.346');
    expect(fmt(-1234.5)).toBe('−1234.5');
  });
});

describe('richText', () => {
  const set = (text) => {
    const p = document.createElement('p');
    p.append(...richText(text));
    return p;
  };
  it('turns _{…}, _X and ^{…} into <sub> and <sup>, keeping the text readable', () => {
    const p = set('Geometry G = [p_{k−1}, p_k, p_{k+1}, p_{k+2}]');
    expect(inner(p)).toBe('Geometry G = [p<sub>k−1</sub>, p<sub>k</sub>, p<sub>k+1</sub>, p<sub>k+2</sub>]');
    expect(p.textContent).toBe('Geometry G = [pk−1, pk, pk+1, pk+2]');
    expect(inner(set('[a b c d]ᵀ = M_C · G'))).toBe('[a b c d]ᵀ = M<sub>C</sub> · G');
    expect(inner(set('e^{iπ} + x^2'))).toBe('e<sup>iπ</sup> + x<sup>2</sup>');
    expect(inner(set('p_{k_1}'))).toBe('p<sub>k<sub>1</sub></sub>');
  });
  it('leaves a _ or ^ with nothing to attach to, and text without scripts, as it is', () => {
    for (const text of ['a_', 'a_ b', 'p_{k', 'x_{}', 's = (1 − τ) / 2 = 0.4', '']) {
      const p = set(text);
      expect(p.children).toHaveLength(0);
      expect(p.textContent).toBe(text);
    }
  });
  it('never makes markup from the text', () => {
    const p = set('<b>x</b>_{<i>k</i>}');
    expect(p.querySelectorAll('b, i')).toHaveLength(0);
    expect(p.querySelector('sub')?.textContent).toBe('<i>k</i>');
  });
});

const points = [
  { x: 10, y: 300 },
  { x: 110, y: 40 },
  { x: 260, y: 40 },
  { x: 300, y: 200 },
  { x: 420, y: 200 },
];

function panelFor(state, lang = 'en') {
  const panel = createMatrixPanel(translator(lang));
  const full = { doc: makeDoc(points), view: DEFAULT_VIEW, selected: 1, hoverSegment: -1, ...state };
  const derived = createDeriver()(full);
  panel.update(full, derived);
  const q = (sel) => /** @type {HTMLElement} */ (panel.element.querySelector(sel));
  return { panel, derived, q };
}

describe('createMatrixPanel', () => {
  it('shows the τ each end of the segment used, and the matrix built from them', () => {
    const own = points.map((p, i) => (i === 2 ? { ...p, tension: 0.8 } : p));
    const { q, derived } = panelFor({ doc: makeDoc(own, { tension: 0.2 }), selected: 1 });
    expect(q('[data-matrix=knots]').textContent).toBe('τ at p₁ = 0.2 (the global τ), at p₂ = 0.8 (its own)');
    const shown = Array.from(q('[data-matrix=mc]').querySelectorAll('td'), (td) => td.textContent);
    expect(shown).toEqual(cardinalMatrix(0.2, 0.8).map(fmt));
    expect(q('[data-matrix=s]').textContent).toContain('0.4');
    expect(q('[data-matrix=s]').textContent).toContain('0.1');
    // The matrix shown is the one the coefficients came from: M · G is the segment.
    const c = derived.spline.coeffs.subarray(STRIDE, STRIDE + 8);
    const m = cardinalMatrix(0.2, 0.8);
    const g = [own[0], own[1], own[2], own[3]];
    expect(c[0]).toBeCloseTo(m[0] * g[0].x + m[1] * g[1].x + m[2] * g[2].x + m[3] * g[3].x, 9);
    const plain = panelFor({ doc: makeDoc(points, { tension: 0.2 }), selected: 3 });
    expect(plain.q('[data-matrix=s]').textContent).toBe('s = (1 − τ) / 2 = 0.4');
  });

  it('sets the header formula with real <sub> elements', () => {
    const { q } = panelFor({});
    const formula = q('[data-matrix=formula]');
    expect(Array.from(formula.querySelectorAll('sub'), (s) => s.textContent)).toEqual(['C', 'k−1', 'k', 'k+1', 'k+2']);
    expect(inner(formula)).toBe(
      'P(u) = [u³ u² u 1] · M<sub>C</sub> · [p<sub>k−1</sub> p<sub>k</sub> p<sub>k+1</sub> p<sub>k+2</sub>]ᵀ',
    );
  });

  it.each(['en', 'zh'])('sets the translated G and M_C · G lines with <sub> (%s)', (lang) => {
    const { panel } = panelFor({ doc: makeDoc(points, { alpha: 0.5 }) }, lang);
    const text = panel.element.textContent ?? '';
    expect(text).not.toMatch(/[_^]/);
    const subs = Array.from(panel.element.querySelectorAll('[data-matrix=segment] sub'), (s) => s.textContent);
    // G's four entries, M_C in [a b c d]ᵀ = M_C · G, and M_C in the α ≠ 0 hint
    expect(subs).toEqual(['k−1', 'k', 'k+1', 'k+2', 'C', 'C']);
  });

  it('writes numbers with U+2212 and Horner lines that read back as the segment polynomial', () => {
    const { derived, q } = panelFor({ doc: makeDoc(points, { tension: 0.2 }) });
    expect(q('[data-matrix=mc] td').textContent).toBe('−0.4');
    expect(q('[data-matrix=segment]').textContent).not.toMatch(/-/);
    const c = derived.spline.coeffs.subarray(STRIDE, STRIDE + 8);
    for (const [axis, o] of [
      ['x', 0],
      ['y', 4],
    ]) {
      const text = q(`[data-matrix=horner-${axis}]`).textContent ?? '';
      expect(text.startsWith(`${axis}(u) = `)).toBe(true);
      expect(text).not.toMatch(/\+ [-−]|\+ 0(?![.\d])/);
      for (const u of US) expect(evaluate(text, u)).toBeCloseTo(horner(c[o], c[o + 1], c[o + 2], c[o + 3], u), 2);
    }
  });

  it('leaves out the zero terms of a straight, evenly spaced segment', () => {
    const line = [0, 1, 2, 3].map((i) => ({ x: 60 * i, y: 50 }));
    const { q } = panelFor({ doc: makeDoc(line, { tension: 0 }), selected: 1 });
    expect(q('[data-matrix=horner-x]').textContent).toBe('x(u) = 60·u + 60');
    expect(q('[data-matrix=horner-y]').textContent).toBe('y(u) = 50');
  });

  it('asks for a segment when none is hovered or selected', () => {
    const { q } = panelFor({ selected: -1 });
    expect(q('[data-matrix=segment]').textContent).toBe(translator('en')('matrix.pick'));
    expect(q('[data-matrix=horner-x]')).toBeNull();
  });
});
