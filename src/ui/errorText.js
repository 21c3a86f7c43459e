import { formatValue, isValueDescription } from '../state/userError.js';

/**
 * What went wrong, in the page's language: a UserError's code and parameters translated
 * (`error.<code>`), its values in the language's words. Anything else — a bug, not a refusal —
 * is said as unexpected, with its English detail.
 * @param {(key: string, vars?: Record<string, string | number>) => string} t
 * @param {unknown} err
 * @returns {string}
 */
export function errorText(t, err) {
  const e = /** @type {{ code?: unknown, params?: Record<string, unknown>, message?: unknown }} */ (err ?? {});
  if (typeof e.code === 'string') {
    const words = {
      nothing: t('value.nothing'),
      object: t('value.object'),
      list: (/** @type {number} */ n) => t('value.list', { n }),
    };
    /** @type {Record<string, string | number>} */
    const vars = {};
    for (const [name, v] of Object.entries(e.params ?? {})) {
      vars[name] = isValueDescription(v) ? formatValue(v, words) : /** @type {string | number} */ (v);
    }
    const key = `error.${e.code}`;
    const text = t(key, vars);
    if (text !== key) return text;
  }
  return t('error.unexpected', { detail: String(e.message ?? err) });
}
