import { cardinalMatrix, segmentGeometry, STRIDE } from '../spline/index.js';
import { subscript } from '../render/drawGuides.js';
import { h } from './dom.js';

/**
 * The lab's correspondence between the matrix form and the program, live: M_C with the current
 * s filled in, and for one segment its geometry G, the coefficients M_C · G and the Horner
 * expression the code evaluates.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
export function createMatrixPanel(t) {
  const sLine = h('p', { class: 'mono', 'data-matrix': 's' });
  const matrix = h('table', { class: 'matrix', 'data-matrix': 'mc' });
  const segment = h('div', { 'data-matrix': 'segment' });
  const element = h('section', { class: 'matrix-panel' }, [
    h('h2', { text: t('section.matrix') }),
    h('p', { class: 'mono', text: 'P(u) = [u³ u² u 1] · M_C · [p_{k−1} p_k p_{k+1} p_{k+2}]ᵀ' }),
    sLine,
    matrix,
    segment,
  ]);
  let lastKey = '';

  return {
    element,
    /**
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     */
    update(state, derived) {
      const { tension } = state.doc;
      const { spline } = derived;
      const k =
        state.hoverSegment >= 0 ? state.hoverSegment : state.selected >= 0 ? Math.min(state.selected, spline.segments - 1) : -1;
      const coeffKey =
        k >= 0 && k < spline.segments ? Array.from(spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8)).join(',') : '';
      const key = `${tension}|${state.doc.alpha}|${k}|${coeffKey}`;
      if (key === lastKey) return;
      lastKey = key;

      const s = (1 - tension) / 2;
      sLine.textContent = t('matrix.s', { s: fmt(s) });
      const m = cardinalMatrix(tension);
      matrix.replaceChildren(
        ...[0, 1, 2, 3].map((r) =>
          h(
            'tr',
            {},
            [0, 1, 2, 3].map((c) => h('td', { text: fmt(m[4 * r + c]) })),
          ),
        ),
      );

      if (k < 0 || k >= spline.segments) {
        segment.replaceChildren(h('p', { class: 'hint', text: t('matrix.pick') }));
        return;
      }
      const g = new Float64Array(8);
      const phantom = segmentGeometry(spline.xy, k, spline.closed, spline.options.ends, g);
      const n = spline.n;
      const names = [-1, 0, 1, 2].map((j) => {
        let i = k + j;
        if (spline.closed) i = (i + n) % n;
        return `p${i < 0 ? '₋' + subscript(-i) : subscript(i)}`;
      });
      const gRows = [0, 1, 2, 3].map((j) => {
        const isPhantom = (j === 0 && phantom & 1) || (j === 3 && phantom & 8);
        return h('tr', {}, [
          h('th', { text: names[j] }),
          h('td', { text: `(${fmt(g[2 * j])}, ${fmt(g[2 * j + 1])})` }),
          h('td', { class: 'phantom', text: isPhantom ? t('matrix.phantom') : '' }),
        ]);
      });
      const c = spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8);
      const coeffRows = ['a', 'b', 'c', 'd'].map((name, i) =>
        h('tr', {}, [h('th', { text: name }), h('td', { text: fmt(c[i]) }), h('td', { text: fmt(c[4 + i]) })]),
      );
      const horner = (/** @type {string} */ axis, /** @type {number} */ o) =>
        `${axis}(u) = ((${fmt(c[o])}·u + ${fmt(c[o + 1])})·u + ${fmt(c[o + 2])})·u + ${fmt(c[o + 3])}`;
      const children = [
        h('h3', { text: t('matrix.segment', { k, k1: spline.closed ? (k + 1) % n : k + 1 }) }),
        h('p', { class: 'mono', text: t('matrix.geometry') }),
        h('table', { class: 'geometry' }, gRows),
        h('p', { class: 'mono', text: t('matrix.coefficients') }),
        h('table', { class: 'coefficients' }, [
          h('tr', {}, [h('th'), h('th', { text: 'x' }), h('th', { text: 'y' })]),
          ...coeffRows,
        ]),
        state.doc.alpha !== 0 ? h('p', { class: 'hint', text: t('matrix.nonuniform') }) : null,
        h('p', { class: 'mono', text: t('matrix.horner') }),
        h('p', { class: 'mono', 'data-matrix': 'horner-x', text: horner('x', 0) }),
        h('p', { class: 'mono', 'data-matrix': 'horner-y', text: horner('y', 4) }),
        h('p', { class: 'hint', text: t('matrix.source') }),
      ];
      segment.replaceChildren(...children.filter((c) => c !== null));
    },
  };
}

/** @param {number} v */
function fmt(v) {
  const r = Math.round(v * 1000) / 1000;
  return Object.is(r, -0) ? '0' : String(r);
}
