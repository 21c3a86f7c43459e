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

/** @typedef {import('../spline/showValue.js').ValueDescription} ValueDescription */

// The one value formatter lives with the core, whose own messages use it too.
export { formatValue, isValueDescription, valueOf, showValue as show } from '../spline/showValue.js';
