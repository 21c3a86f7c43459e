/**
 * An error a user may be shown. It carries a code and language-neutral parameters, which the
 * interface translates (`error.<code>` in src/ui/i18n.js); its `message` stays English, for
 * developers, the console and `window.cardinal`. Values the user gave are kept as
 * descriptions (see valueOf), never as raw objects, so a message never holds markup or a
 * megabyte of data.
 */
export class UserError extends Error {
  /**
   * @param {string} code e.g. 'coord.notFinite'
   * @param {Record<string, string | number | ValueDescription>} params e.g. { where: 'points[3].y', got: valueOf('abc') }
   * @param {string} message the English sentence
   */
  constructor(code, params, message) {
    super(message);
    this.name = 'UserError';
    this.code = code;
    this.params = Object.freeze({ ...params });
  }
}

/** @typedef {{ kind: 'text', text: string } | { kind: 'list', n: number } | { kind: 'object' } | { kind: 'nothing' }} ValueDescription */

/** Longest piece of a user's value quoted in a message, in characters. */
const QUOTE_MAX = 40;

/**
 * A value as a message can say it, in any language: a number or a short quoted text as
 * itself, a list by its length, an object or nothing by kind.
 * @param {unknown} v
 * @returns {ValueDescription}
 */
export function valueOf(v) {
  if (v === undefined) return { kind: 'nothing' };
  if (typeof v === 'number') return { kind: 'text', text: String(v) };
  if (Array.isArray(v)) return { kind: 'list', n: v.length };
  if (v !== null && typeof v === 'object') return { kind: 'object' };
  const s = JSON.stringify(v) ?? String(v);
  return { kind: 'text', text: s.length > QUOTE_MAX ? s.slice(0, QUOTE_MAX) + '…' : s };
}

/** @typedef {{ nothing: string, object: string, list: (n: number) => string }} ValueWords */

/** @type {ValueWords} */
const ENGLISH = Object.freeze({ nothing: 'nothing', object: 'an object', list: (n) => `a list of ${n}` });

/**
 * The one formatter of values in messages.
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
 * A value as English text for a message (the core's own messages are English).
 * @param {unknown} v
 */
export const show = (v) => formatValue(valueOf(v));
