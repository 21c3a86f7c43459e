import { B_SPLINE_MATRIX, cardinalMatrix, kochanekBartelsMatrix, segmentGeometry, STRIDE } from '../spline/index.js';
import { subscript } from '../render/drawGuides.js';
import { blendingWeights, drawBasis } from '../render/drawBasis.js';
import { createCurvePlots } from './curvePlots.js';
import { h } from './dom.js';

/** The lab's formula, in the same TeX-like notation as the translated strings: richText sets it. */
const FORMULA = 'P(u) = [u³ u² u 1] · M_C · [p_{k−1} p_k p_{k+1} p_{k+2}]ᵀ';
/** The B-spline's: the same product with its own matrix. */
const FORMULA_B = 'P(u) = [u³ u² u 1] · M_B · [p_{k−1} p_k p_{k+1} p_{k+2}]ᵀ';
/** Kochanek–Bartels': a matrix per segment, from the t, c, b at its two ends. */
const FORMULA_KB = 'P(u) = [u³ u² u 1] · M_{KB} · [p_{k−1} p_k p_{k+1} p_{k+2}]ᵀ';
/** U+2212: a hyphen-minus is a dash in running text and sets too short and too high in formulas. */
const MINUS = '\u2212';

/**
 * The lab's correspondence between the matrix form and the program, live: M_C with the current
 * s filled in, and for one segment the τ it used at each end (a point's own τ makes the matrix
 * cardinalMatrix(τ_k, τ_{k+1})), its geometry G, the coefficients M_C · G and the Horner
 * expression the code evaluates.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
export function createMatrixPanel(t) {
  const formula = h('p', { class: 'mono', 'data-matrix': 'formula' });
  const sLine = h('p', { class: 'mono', 'data-matrix': 's' });
  const matrix = h('table', { class: 'matrix', 'data-matrix': 'mc' });
  const segment = h('div', { 'data-matrix': 'segment' });
  const basis = createBasisPlot(t);
  const plots = createCurvePlots(t);
  const element = h('section', { class: 'matrix-panel' }, [
    h('h2', { text: t('section.matrix') }),
    formula,
    sLine,
    matrix,
    basis.element,
    segment,
    plots.element,
  ]);
  let lastKey = '';

  return {
    element,
    /**
     * @param {import('../state/store.js').State} state
     * @param {import('../state/derive.js').Derived} derived
     */
    update(state, derived) {
      plots.update(state, derived);
      const { tension } = state.doc;
      const { spline } = derived;
      const k = segmentShown(state, spline.segments);
      const [t0, t1] = k >= 0 ? segmentTensions(state.doc, spline, k) : [tension, tension];
      const coeffKey = k >= 0 ? Array.from(spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8)).join(',') : '';
      const { curve } = state.doc;
      // Where the pointer is on the segment shown: the blending functions mark it.
      const u = k >= 0 && state.hoverSegment === k ? state.hoverU : NaN;
      const kb = curve === 'kochanek-bartels' ? segmentKnots(state.doc, spline, k) : null;
      const key = `${curve}|${t0}|${t1}|${JSON.stringify(kb)}|${state.doc.alpha}|${k}|${coeffKey}|${u}`;
      if (key === lastKey) return;
      lastKey = key;
      const m = kb ? kochanekBartelsMatrix(kb[0], kb[1]) : curve === 'b-spline' ? B_SPLINE_MATRIX : cardinalMatrix(t0, t1);
      basis.show(curve === 'natural' ? null : m, u);
      if (kb) return showKochanekBartels(t, kb, m, { formula, sLine, matrix, segment }, state, spline, k);
      if (curve !== 'cardinal') return showFamily(t, curve, { formula, sLine, matrix, segment }, state, spline, k);
      formula.replaceChildren(...richText(FORMULA));
      matrix.hidden = false;

      const s =
        t0 === t1 ? t('matrix.s', { s: fmt((1 - t0) / 2) }) : t('matrix.sOwn', { s0: fmt((1 - t0) / 2), s1: fmt((1 - t1) / 2) });
      sLine.replaceChildren(...richText(s));
      matrix.replaceChildren(...matrixRows(cardinalMatrix(t0, t1)));
      if (k < 0) segment.replaceChildren(h('p', { class: 'hint', text: t('matrix.pick') }));
      else segment.replaceChildren(...segmentDetails(t, state, spline, k));
    },
  };
}

/** The plot's size, CSS px. */
const BASIS = Object.freeze({ width: 300, height: 130 });

/**
 * The blending functions of the matrix shown, plotted over u, and at the hovered u the four
 * weights in numbers: what each of p_{k−1} … p_{k+2} contributes to P(u).
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 */
function createBasisPlot(t) {
  const canvas = /** @type {HTMLCanvasElement} */ (
    h('canvas', { class: 'basis-plot', 'data-matrix': 'basis', role: 'img', 'aria-label': t('matrix.basis') })
  );
  const weights = h('p', { class: 'mono', 'data-matrix': 'weights' });
  const element = h('div', {}, [h('p', { class: 'hint', text: t('matrix.basisHint') }), canvas, weights]);
  const names = ['pₖ₋₁', 'pₖ', 'pₖ₊₁', 'pₖ₊₂'];
  return {
    element,
    /** @param {ArrayLike<number> | null} m null: no matrix (the natural spline) @param {number} u NaN: none */
    show(m, u) {
      element.hidden = m === null;
      if (!m) return;
      const dpr = window.devicePixelRatio || 1;
      // Resized only when it must be: it redraws on every move of the pointer along the curve.
      if (canvas.width !== BASIS.width * dpr) canvas.width = BASIS.width * dpr;
      if (canvas.height !== BASIS.height * dpr) canvas.height = BASIS.height * dpr;
      const ctx = canvas.getContext('2d');
      if (ctx) {
        ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
        const text = { title: t('matrix.basisTitle'), x: '', y: 'bⱼ(u)', names };
        drawBasis(ctx, m, u, BASIS, text);
      }
      const w = blendingWeights(m, u);
      const line = u >= 0 ? `u = ${fmt(u)}: ${names.map((n, j) => `${n} ${fmt(w[j])}`).join(', ')}` : t('matrix.basisPick');
      weights.textContent = line;
    },
  };
}

/** A 4 × 4 matrix's rows, its numbers as the panel writes them. @param {ArrayLike<number>} m row-major */
function matrixRows(m) {
  return [0, 1, 2, 3].map((r) =>
    h(
      'tr',
      {},
      [0, 1, 2, 3].map((c) => h('td', { text: fmt(m[4 * r + c]) })),
    ),
  );
}

/**
 * The panel for the other families: the B-spline's product with M_B (no tension enters it), or
 * the natural spline's global solve in words; then the segment's coefficients and Horner lines.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t @param {string} curve
 * @param {{ formula: HTMLElement, sLine: HTMLElement, matrix: HTMLElement, segment: HTMLElement }} ui
 * @param {import('../state/store.js').State} state @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k the segment shown, −1 for none
 */
function showFamily(t, curve, { formula, sLine, matrix, segment }, state, spline, k) {
  const b = curve === 'b-spline';
  formula.replaceChildren(...richText(b ? FORMULA_B : t('matrix.naturalFormula')));
  sLine.replaceChildren(...richText(t(b ? 'matrix.bSpline' : 'matrix.natural')));
  matrix.hidden = !b;
  matrix.replaceChildren(...(b ? matrixRows(B_SPLINE_MATRIX) : []));
  if (k < 0) segment.replaceChildren(h('p', { class: 'hint', text: t('matrix.pick') }));
  else segment.replaceChildren(...segmentDetails(t, state, spline, k));
}

/**
 * The Kochanek–Bartels panel: M_{KB} of the segment shown (of the global t, c, b when none is),
 * the values at its two ends, then the segment's coefficients and Horner lines.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {[import('../spline/kochanekBartelsMatrix.js').KnotTcb, import('../spline/kochanekBartelsMatrix.js').KnotTcb]} ends
 * @param {ArrayLike<number>} m the matrix
 * @param {{ formula: HTMLElement, sLine: HTMLElement, matrix: HTMLElement, segment: HTMLElement }} ui
 * @param {import('../state/store.js').State} state @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k the segment shown, −1 for none
 */
function showKochanekBartels(t, ends, m, { formula, sLine, matrix, segment }, state, spline, k) {
  formula.replaceChildren(...richText(FORMULA_KB));
  const [e0, e1] = ends;
  const values = { t0: fmt(e0.t), c0: fmt(e0.c), b0: fmt(e0.b), t1: fmt(e1.t), c1: fmt(e1.c), b1: fmt(e1.b) };
  sLine.replaceChildren(...richText(`${t('matrix.kb')} ${t('matrix.kbEnds', values)}`));
  matrix.hidden = false;
  matrix.replaceChildren(...matrixRows(m));
  if (k < 0) segment.replaceChildren(h('p', { class: 'hint', text: t('matrix.pick') }));
  else segment.replaceChildren(...segmentDetails(t, state, spline, k));
}

/**
 * t, c and b at the two ends of segment k (each point's own, or the curve's), or the curve's
 * at both when no segment is shown.
 * @param {import('../state/document.js').Doc} doc @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k a valid segment index, or −1
 * @returns {[import('../spline/kochanekBartelsMatrix.js').KnotTcb, import('../spline/kochanekBartelsMatrix.js').KnotTcb]}
 */
function segmentKnots(doc, spline, k) {
  /** @param {number} i */
  const at = (i) => {
    const p = i >= 0 ? doc.points[i] : undefined;
    return { t: p?.tension ?? doc.tension, c: p?.continuity ?? doc.continuity, b: p?.bias ?? doc.bias };
  };
  return k < 0 ? [at(-1), at(-1)] : [at(k), at(spline.closed ? (k + 1) % spline.n : k + 1)];
}

/**
 * The τ the segment's matrix uses at its two ends: each point's own, or the global one.
 * @param {import('../state/document.js').Doc} doc
 * @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k a valid segment index
 * @returns {[number, number]}
 */
function segmentTensions(doc, spline, k) {
  const end = spline.closed ? (k + 1) % spline.n : k + 1;
  return [doc.points[k]?.tension ?? doc.tension, doc.points[end]?.tension ?? doc.tension];
}

/**
 * The segment the panel explains: the hovered one, else the one starting at the selected point.
 * @param {import('../state/store.js').State} state
 * @param {number} segments
 * @returns {number} segment index, or −1 for none
 */
function segmentShown(state, segments) {
  const k = state.hoverSegment >= 0 ? state.hoverSegment : state.selected >= 0 ? Math.min(state.selected, segments - 1) : -1;
  return k >= 0 && k < segments ? k : -1;
}

/**
 * G, the coefficients and the Horner lines of segment k.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('../state/store.js').State} state
 * @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k a valid segment index
 * @returns {HTMLElement[]}
 */
function segmentDetails(t, state, spline, k) {
  const { n } = spline;
  const { curve } = state.doc;
  const c = spline.coeffs.subarray(STRIDE * k, STRIDE * k + 8);
  const coeffRows = ['a', 'b', 'c', 'd'].map((name, i) =>
    h('tr', {}, [h('th', { text: name }), h('td', { text: fmt(c[i]) }), h('td', { text: fmt(c[4 + i]) })]),
  );
  const children = [
    h('h3', {
      text: t('matrix.segment', { k, from: `p${subscript(k)}`, to: `p${subscript(spline.closed ? (k + 1) % n : k + 1)}` }),
    }),
    // τ enters only the Cardinal (t, c, b: Kochanek–Bartels, in the line above the matrix); G only
    // the families with a matrix (the natural spline's is a solve).
    curve === 'cardinal' ? knotLine(t, state.doc, spline, k) : null,
    curve !== 'natural' ? h('p', { class: 'mono' }, richText(t('matrix.geometry'))) : null,
    curve !== 'natural' ? h('table', { class: 'geometry' }, geometryRows(t, spline, k)) : null,
    h('p', { class: 'mono' }, richText(t(curve === 'cardinal' ? 'matrix.coefficients' : `matrix.coefficients.${curve}`))),
    h('table', { class: 'coefficients' }, [h('tr', {}, [h('th'), h('th', { text: 'x' }), h('th', { text: 'y' })]), ...coeffRows]),
    state.doc.alpha !== 0 && curve === 'cardinal' ? h('p', { class: 'hint' }, richText(t('matrix.nonuniform'))) : null,
    h('p', { class: 'mono' }, richText(t('matrix.horner'))),
    h('p', { class: 'mono', 'data-matrix': 'horner-x', text: `x(u) = ${hornerText(c[0], c[1], c[2], c[3])}` }),
    h('p', { class: 'mono', 'data-matrix': 'horner-y', text: `y(u) = ${hornerText(c[4], c[5], c[6], c[7])}` }),
    h('p', { class: 'hint', text: t(curve === 'cardinal' ? 'matrix.source' : `matrix.source.${curve}`) }),
  ];
  return children.filter((e) => e !== null);
}

/**
 * Which τ the segment used at each end, and whose it is: the point's own, or the global one.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('../state/document.js').Doc} doc
 * @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k
 */
function knotLine(t, doc, spline, k) {
  const end = spline.closed ? (k + 1) % spline.n : k + 1;
  const [t0, t1] = segmentTensions(doc, spline, k);
  const whose = (/** @type {number} */ i) => t(doc.points[i]?.tension === undefined ? 'matrix.tauGlobal' : 'matrix.tauOwn');
  return h(
    'p',
    { class: 'mono', 'data-matrix': 'knots' },
    richText(
      t('matrix.knots', {
        from: `p${subscript(k)}`,
        to: `p${subscript(end)}`,
        t0: fmt(t0),
        t1: fmt(t1),
        w0: whose(k),
        w1: whose(end),
      }),
    ),
  );
}

/**
 * One row per entry of G = [p_{k−1}, p_k, p_{k+1}, p_{k+2}], naming the control point it is and
 * marking the phantom ends.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {import('../spline/buildSpline.js').Spline} spline
 * @param {number} k a valid segment index
 */
function geometryRows(t, spline, k) {
  const g = new Float64Array(8);
  const phantom = segmentGeometry(spline.xy, k, spline.closed, spline.options.ends, g);
  const n = spline.n;
  return [-1, 0, 1, 2].map((offset, j) => {
    let i = k + offset;
    if (spline.closed) i = (i + n) % n;
    const name = `p${i < 0 ? '₋' + subscript(-i) : subscript(i)}`;
    const isPhantom = (j === 0 && phantom & 1) || (j === 3 && phantom & 8);
    return h('tr', {}, [
      h('th', { text: name }),
      h('td', { text: `(${fmt(g[2 * j])}, ${fmt(g[2 * j + 1])})` }),
      h('td', { class: 'phantom', text: isPhantom ? t('matrix.phantom') : '' }),
    ]);
  });
}

/**
 * Sets the TeX-like scripts of a formula as elements: `_{…}` and `_X` (one character) become
 * <sub>, `^{…}` and `^X` become <sup>; the rest stays text. Everything goes in as text nodes,
 * never as markup, so a translation cannot inject anything. Nested scripts work (`p_{k_1}`).
 * A `_` or `^` with nothing to attach to (end of text, a space, an unclosed brace) stays as it is.
 * @param {string} text e.g. 'G = [p_{k−1}, p_k]'
 * @returns {Node[]} text nodes and <sub>/<sup> elements, in reading order
 */
export function richText(text) {
  /** @type {Node[]} */
  const nodes = [];
  let plain = '';
  let i = 0;
  while (i < text.length) {
    const tag = text[i] === '_' ? 'sub' : text[i] === '^' ? 'sup' : null;
    const script = tag ? scriptAt(text, i + 1) : null;
    if (!tag || !script) {
      plain += text[i];
      i += 1;
      continue;
    }
    if (plain) nodes.push(document.createTextNode(plain));
    plain = '';
    nodes.push(h(tag, {}, richText(script.body)));
    i = script.end;
  }
  if (plain) nodes.push(document.createTextNode(plain));
  return nodes;
}

/**
 * The script that starts at text[i]: a braced group, or one character (a whole code point, so a
 * subscript can be any letter); null when there is none.
 * @param {string} text
 * @param {number} i
 * @returns {{ body: string, end: number } | null} end is the index just past the script
 */
function scriptAt(text, i) {
  if (text[i] === '{') {
    let depth = 0;
    for (let j = i; j < text.length; j++) {
      if (text[j] === '{') depth++;
      else if (text[j] === '}' && --depth === 0) return j > i + 1 ? { body: text.slice(i + 1, j), end: j + 1 } : null;
    }
    return null;
  }
  const cp = text.codePointAt(i);
  if (cp === undefined) return null;
  const ch = String.fromCodePoint(cp);
  return /[\s{}]/.test(ch) ? null : { body: ch, end: i + ch.length };
}

/**
 * The Horner form ((a·u + b)·u + c)·u + d of one coordinate, written as mathematics: a binary
 * minus "− 241.534" instead of "+ -241.534", and terms that round to 0 left out. Every ·u that
 * remains is one Horner step, wrapped in parentheses as in the template, so the text still reads
 * in the order writeSamples() evaluates it; a leading run of zero coefficients collapses.
 * @param {number} a coefficient of u³ (CSS px)
 * @param {number} b coefficient of u²
 * @param {number} c coefficient of u
 * @param {number} d the value at u = 0
 * @returns {string} e.g. (−12.5, −241.534, 0, 100) → "((−12.5·u − 241.534)·u)·u + 100";
 *   (0, 2, 3, 4) → "(2·u + 3)·u + 4"; all zero → "0"
 */
export function hornerText(a, b, c, d) {
  let expr = ''; // '' while the value so far is 0: 0·u is left out
  let bare = true; // expr is one number, which needs no parentheses before ·u
  [a, b, c, d].forEach((v, step) => {
    if (expr && step > 0) {
      expr = bare ? `${expr}·u` : `(${expr})·u`;
      bare = false;
    }
    const r = round3(v);
    if (r === 0) return;
    if (!expr) {
      expr = number(r);
      bare = true;
    } else {
      expr += r < 0 ? ` ${MINUS} ${number(-r)}` : ` + ${number(r)}`;
      bare = false;
    }
  });
  return expr || '0';
}

/**
 * A number as the panel shows it: rounded to 3 decimals, −0 as 0, negatives with U+2212.
 * @param {number} v
 * @returns {string} e.g. −0.4 → "−0.4", −0.0001 → "0"
 */
export function fmt(v) {
  return number(round3(v));
}

/** @param {number} v @returns {number} v to 3 decimals, with −0 made 0 (so it prints as "0") */
function round3(v) {
  const r = Math.round(v * 1000) / 1000;
  return r === 0 ? 0 : r;
}

/** @param {number} r an already rounded number */
function number(r) {
  return String(r).replace('-', MINUS);
}
