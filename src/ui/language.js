import { pickLanguage, translator } from './i18n.js';

/**
 * The page's language: `?lang=` first, then the saved choice, then the browser's. `t` always
 * speaks the current language, so a switch needs no new `t` handed round. A switch also moves a
 * `?lang=` in the address along with it: left behind, it would undo the choice on the next reload.
 * @param {Window} win
 * @param {string | null} saved the language saved with the work, if any
 */
export function createLanguage(win, saved) {
  let lang = pickLanguage(win.location.search, win.navigator.languages ?? [win.navigator.language], saved);
  let words = translator(lang);
  return {
    /** @returns {import('./i18n.js').Lang} */
    lang: () => lang,
    /** @param {string} key @param {Record<string, string | number>} [vars] */
    t: (key, vars) => words(key, vars),
    /** Switches between Chinese and English. */
    toggle() {
      lang = lang === 'zh' ? 'en' : 'zh';
      words = translator(lang);
      const url = new URL(win.location.href);
      if (url.searchParams.has('lang')) {
        url.searchParams.set('lang', lang);
        win.history.replaceState(win.history.state, '', url.href);
      }
    },
  };
}
