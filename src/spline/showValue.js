/**
 * The one formatter of values in messages, for the core's English messages and the app's
 * translated ones alike. A value is first reduced to a description that any language can say
 * (valueOf), then said in words (formatValue): a number or a short quoted text as itself, a
 * list by its length, an object or nothing by kind. So a message never holds markup or a
 * megabyte of data.
 */

/** @typedef {{ kind: 'text', text: string } | { kind: 'list', n: number } | { kind: 'object' } | { kind: 'nothing' }} ValueDescription */

/** Longest piece of a user's value quoted in a message, in characters. */
const QUOTE_MAX = 40;

/**
 * @param {unknown} v any value
 * @returns {ValueDescription}
 */
export function valueOf(v) {
  if (v === undefined) return { kind: 'nothing' };
  if (typeof v === 'number') return { kind: 'text', text: String(v) };
  if (typeof v === 'bigint') return { kind: 'text', text: `${v}n` };
  if (Array.isArray(v)) return { kind: 'list', n: v.length };
  if (v !== null && typeof v === 'object') return { kind: 'object' };
  const s = JSON.stringify(v) ?? String(v);
  return { kind: 'text', text: s.length > QUOTE_MAX ? s.slice(0, QUOTE_MAX) + '…' : s };
}

/** @typedef {{ nothing: string, object: string, list: (n: number) => string }} ValueWords */

/** @type {ValueWords} */
const ENGLISH = Object.freeze({ nothing: 'nothing', object: 'an object', list: (n) => `a list of ${n}` });

/**
 * @param {ValueDescription} d @param {ValueWords} [words] the language's words (English by default)
 * @returns {string}
 */
export function formatValue(d, words = ENGLISH) {
  if (d.kind === 'text') return d.text;
  if (d.kind === 'list') return words.list(d.n);
  return d.kind === 'object' ? words.object : words.nothing;
}

/** @param {unknown} v @returns {v is ValueDescription} */
export function isValueDescription(v) {
  return v !== null && typeof v === 'object' && typeof (/** @type {{kind?: unknown}} */ (v).kind) === 'string';
}

/**
 * A value as English text for a message.
 * @param {unknown} v
 * @returns {string}
 */
export const showValue = (v) => formatValue(valueOf(v));
