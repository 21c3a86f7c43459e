import { drawThumbnail } from '../render/drawThumbnail.js';
import { h } from './dom.js';

/** Thumbnail size in CSS px (style.css's .thumb says the same: the CSP allows no inline style). */
const THUMB = Object.freeze({ width: 64, height: 40 });

/**
 * The "Recent work" section: the works that something replaced, newest first, each with its
 * date, point count and a thumbnail; a click reopens one (an undoable edit).
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {(index: number) => void} open
 * @param {string} lang for the dates
 */
export function createRecentPanel(t, open, lang) {
  const list = h('ul', { class: 'recent', 'data-recent': '' });
  const empty = h('p', { class: 'hint', text: t('recent.empty') });
  const element = h('section', { class: 'recent-panel' }, [h('h2', { text: t('section.recent') }), empty, list]);
  const format = recentDateFormat(lang);

  return {
    element,
    /** @param {import('../state/recent.js').RecentEntry[]} entries newest first */
    update(entries) {
      // The list is rebuilt: a focused entry hands the focus to the one now in its place.
      const focused = Array.from(list.querySelectorAll('button')).indexOf(
        /** @type {HTMLButtonElement} */ (document.activeElement),
      );
      empty.hidden = entries.length > 0;
      list.replaceChildren(
        ...entries.map((entry, i) => {
          const dpr = globalThis.devicePixelRatio || 1;
          const canvas = h('canvas', {
            width: THUMB.width * dpr,
            height: THUMB.height * dpr,
            'aria-hidden': 'true',
            class: 'thumb',
          });
          const ctx = canvas.getContext('2d');
          if (ctx) {
            ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
            drawThumbnail(ctx, entry.doc, THUMB.width, THUMB.height);
          }
          const n = entry.doc.points.length;
          const button = h('button', { type: 'button', class: 'recent-item' }, [
            canvas,
            h('span', {}, [
              h('span', { class: 'recent-count', text: t(n === 1 ? 'recent.point' : 'recent.points', { n }) }),
              h('span', { class: 'recent-date', text: format.format(entry.savedAt) }),
              h('span', { class: 'recent-reason', text: t(`recent.reason.${entry.reason}`) }),
            ]),
          ]);
          button.addEventListener('click', () => open(i));
          return h('li', {}, [button]);
        }),
      );
      if (focused >= 0)
        /** @type {HTMLElement | undefined} */ (list.querySelectorAll('button')[Math.min(focused, entries.length - 1)])?.focus();
    },
  };
}

/**
 * How Recent says when a work was replaced, in the page's language (the list and the message
 * that reopening one shows use the same words).
 * @param {string} lang 'en' | 'zh'
 */
export function recentDateFormat(lang) {
  return new Intl.DateTimeFormat(lang === 'zh' ? 'zh-CN' : 'en', { dateStyle: 'medium', timeStyle: 'short' });
}
