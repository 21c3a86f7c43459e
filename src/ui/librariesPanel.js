import { CODE_LIBRARIES } from '../export/exportCode.js';
import { h } from './dom.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * "Tension in other libraries": for the current curve, the number each library is given for our
 * τ (d3 takes τ itself; three.js and cardinal-spline-js take s = (1 − τ)/2, the matrix's s) and
 * whether it then draws this very curve, or what differs (the ends, α, a point's own τ). One row
 * a library of CODE_LIBRARIES, and the SVG path, which is always the curve itself.
 * @param {T} t
 * @param {(n: number) => string} number formats a value in the page's language
 */
export function createLibrariesPanel(t, number) {
  const body = h('tbody');
  const element = h('section', { class: 'libraries-panel' }, [
    h('h2', { text: t('section.libraries') }),
    h('table', { class: 'libraries', 'data-libraries': '' }, [
      h('thead', {}, [
        h(
          'tr',
          {},
          ['libraries.library', 'libraries.exact'].map((k) => h('th', { text: t(k) })),
        ),
      ]),
      body,
    ]),
    h('p', { class: 'hint', text: t('libraries.hint') }),
  ]);
  let lastKey = '';
  /** @type {unknown} */
  let lastDoc = null;
  return {
    element,
    /** @param {import('../state/store.js').State} state */
    update(state) {
      const { doc } = state;
      // Written every frame while the car drives: a document unchanged (it is never changed in
      // place) is the same table.
      if (doc === lastDoc) return;
      lastDoc = doc;
      const own = doc.points.map((p) => p.tension ?? '').join(',');
      const key = `${doc.tension}|${doc.alpha}|${doc.ends}|${doc.closed}|${doc.points.length >= 3}|${own}`;
      if (key === lastKey) return;
      lastKey = key;
      const rows = CODE_LIBRARIES.flatMap(({ name, library, make }) => {
        const code = make(doc);
        const verdict = code.exact
          ? t('libraries.yes')
          : t('libraries.no', { reasons: code.reasons.map((r) => t(r)).join('; ') });
        return libraryRows(name, library, code.call.replace('{s}', number(code.value)), verdict, code.exact);
      });
      rows.push(...libraryRows('svg', 'SVG / Canvas', 'path d, bezierCurveTo', t('libraries.bezier'), true));
      body.replaceChildren(...rows);
    },
  };
}

/**
 * A library's two rows: its name and whether it draws this curve, then its call across the table
 * (a call is too long for a column of the panel).
 * @param {string} name @param {string} library @param {string} call @param {string} verdict @param {boolean} exact
 */
function libraryRows(name, library, call, verdict, exact) {
  const kind = exact ? 'exact' : 'inexact';
  return [
    h('tr', { 'data-library': name, class: `name ${kind}` }, [h('td', { text: library }), h('td', { text: verdict })]),
    h('tr', { 'data-library': name, class: 'call' }, [h('td', { colspan: 2 }, [h('code', { class: 'call', text: call })])]),
  ];
}
