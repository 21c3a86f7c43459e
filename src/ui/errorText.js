import { subscript } from '../render/drawGuides.js';
import { formatValue, isValueDescription, valueOf } from '../state/userError.js';

/** @typedef {(key: string, vars?: Record<string, string | number>) => string} T */

/**
 * What went wrong, in the page's language: a UserError's code and parameters translated
 * (`error.<code>`), its values in the language's words, an option's name by its label and its
 * allowed values by their names in the panel. Anything else — a bug, not a refusal — is said
 * as unexpected, with its English detail.
 * @param {T} t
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
    const params = e.params ?? {};
    // A point given by its index is named as the canvas and the panel name it: p₃.
    if (typeof params.point === 'number') vars.point = `p${subscript(params.point)}`;
    if (typeof params.name === 'string') vars.name = optionName(t, params.name, params.label);
    if (typeof params.values === 'string' && typeof params.name === 'string') {
      vars.values = valueNames(t, params.name, params.values.split('|'));
    }
    const key = `error.${e.code}`;
    const text = t(key, vars);
    if (text !== key) return closeHanGaps(text);
  }
  return t('error.unexpected', { detail: String(e.message ?? err) });
}

/**
 * An option by its label ('tension' → "Tension τ"), a point's own value as that point's
 * ('points[3].tension' → "the Tension τ of p₃", named as the canvas and the panel name it); without a label, the name as it is.
 * @param {T} t @param {string} name @param {unknown} label the row's i18n key, when the error has one
 */
function optionName(t, name, label) {
  const text = typeof label === 'string' ? t(label) : name;
  const own = /^points\[(\d+)\]\./.exec(name);
  return own ? t('error.pointField', { point: `p${subscript(Number(own[1]))}`, field: text }) : text;
}

/**
 * The allowed values by their names in the panel ("uniform (α = 0)"), as a list with "or".
 * @param {T} t @param {string} name @param {string[]} values
 */
function valueNames(t, name, values) {
  const key = name.replace(/^points\[\d+\]\./, '');
  const names = values.map((v) => {
    const text = t(`${key}.${v}`);
    return text === `${key}.${v}` ? formatValue(valueOf(v)) : text;
  });
  if (names.length <= 1) return names.join('');
  return t('list.or', { rest: names.slice(0, -1).join(t('list.separator')), last: names[names.length - 1] });
}

/**
 * No space between two Chinese characters: the templates space a value off ("得到的是 3",
 * "参数化 必须是"), which is right beside digits and Latin letters and wrong when the value is
 * itself a Chinese word ("得到的是 空值").
 * @param {string} text
 */
const closeHanGaps = (text) => text.replace(/(\p{Script=Han}) (?=\p{Script=Han})/gu, '$1');
